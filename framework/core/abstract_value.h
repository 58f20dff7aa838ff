#pragma once

#include <memory>
#include <string>
#include <typeinfo>
#include <utility>

namespace caper {

/// Demangled C++ type name, for error messages (e.g. "Eigen::Matrix<double, -1, 1, 0, -1, 1>").
std::string NiceTypeName(const std::type_info& info);

template <typename T>
class Value;

/// A type-erased, copyable value: what abstract ports, abstract state and abstract parameters hold.
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  AbstractValue(const AbstractValue&) = delete;
  AbstractValue& operator=(const AbstractValue&) = delete;

  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  /// Copies `other`'s value into this one. Throws std::logic_error if the types differ.
  virtual void SetFrom(const AbstractValue& other) = 0;
  virtual const std::type_info& type_info() const = 0;
  std::string type_name() const { return NiceTypeName(type_info()); }

  /// The held value. Throws std::logic_error naming both types if this does not hold a T.
  template <typename T>
  const T& get_value() const {
    return Downcast<T>().value();
  }
  template <typename T>
  T& get_mutable_value() {
    return const_cast<Value<T>&>(Downcast<T>()).mutable_value();
  }
  template <typename T>
  void set_value(const T& v) {
    get_mutable_value<T>() = v;
  }

  template <typename T>
  static std::unique_ptr<AbstractValue> Make(T value = T{}) {
    return std::make_unique<Value<T>>(std::move(value));
  }

 protected:
  AbstractValue() = default;
  [[noreturn]] void ThrowTypeMismatch(const std::type_info& requested) const;

 private:
  template <typename T>
  const Value<T>& Downcast() const {
    if (type_info() != typeid(T)) ThrowTypeMismatch(typeid(T));
    return static_cast<const Value<T>&>(*this);
  }
};

template <typename T>
class Value final : public AbstractValue {
 public:
  Value() = default;
  explicit Value(T value) : value_(std::move(value)) {}

  const T& value() const { return value_; }
  T& mutable_value() { return value_; }

  std::unique_ptr<AbstractValue> Clone() const override {
    return std::make_unique<Value<T>>(value_);
  }
  void SetFrom(const AbstractValue& other) override { value_ = other.get_value<T>(); }
  const std::type_info& type_info() const override { return typeid(T); }

 private:
  T value_{};
};

}  // namespace caper
