#pragma once

#include <string>
#include <typeinfo>

namespace caper {

class System;

enum class PortDataType { kVector, kAbstract };

/// What input and output ports share: the owning system, an index, a name unique among the
/// system's ports of that direction, and the data they carry (a vector of a fixed size, or an
/// abstract value of one C++ type).
class PortBase {
 public:
  virtual ~PortBase() = default;
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;

  const System& get_system() const { return *system_; }
  int get_index() const { return index_; }
  const std::string& get_name() const { return name_; }
  PortDataType get_data_type() const { return data_type_; }
  bool is_vector() const { return data_type_ == PortDataType::kVector; }
  /// The vector size (vector ports only; -1 for abstract ports).
  int size() const { return size_; }
  /// The C++ type carried: Eigen::VectorXd for vector ports.
  const std::type_info& value_type() const { return *value_type_; }

  /// E.g. "output port 'y' of system 'plant'".
  std::string GetFullDescription() const;
  /// E.g. "vector of size 3" or "abstract of type caper::Plan".
  std::string GetDataDescription() const;

 protected:
  PortBase(const char* direction, const System* system, int index, std::string name,
           PortDataType data_type, int size, const std::type_info& value_type)
      : direction_(direction),
        system_(system),
        index_(index),
        name_(std::move(name)),
        data_type_(data_type),
        size_(size),
        value_type_(&value_type) {}

 private:
  const char* direction_;
  const System* system_;
  int index_;
  std::string name_;
  PortDataType data_type_;
  int size_;
  const std::type_info* value_type_;
};

}  // namespace caper
