#pragma once

#include <Eigen/Core>
#include <string>

#include "framework/core/abstract_value.h"
#include "framework/core/port_base.h"

namespace caper {

class Context;

/// An output port of a System. Its value is computed lazily from a Context and cached there until
/// one of the quantities it was declared to depend on changes.
class OutputPort final : public PortBase {
 public:
  OutputPort(const System* system, int index, std::string name, PortDataType data_type, int size,
             const std::type_info& value_type)
      : PortBase("output", system, index, std::move(name), data_type, size, value_type) {}

  const AbstractValue& EvalAbstract(const Context& context) const;
  template <typename T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const Eigen::VectorXd& EvalVector(const Context& context) const;
};

}  // namespace caper
