#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <type_traits>

#include "framework/core/abstract_value.h"
#include "framework/core/port_base.h"

namespace caper {

class Context;
class FixedInputPortValue;

/// An input port of a System. The value is pulled on demand: from the output port it is connected
/// to in a Diagram, or from a value fixed in the Context. Evaluating an input that is neither
/// throws std::logic_error naming the port.
class InputPort final : public PortBase {
 public:
  InputPort(const System* system, int index, std::string name, PortDataType data_type, int size,
            const std::type_info& value_type)
      : PortBase("input", system, index, std::move(name), data_type, size, value_type) {}

  const AbstractValue& EvalAbstract(const Context& context) const;
  template <typename T>
  const T& Eval(const Context& context) const {
    return EvalAbstract(context).get_value<T>();
  }
  const Eigen::VectorXd& EvalVector(const Context& context) const;
  bool HasValue(const Context& context) const;

  /// Fixes this port's value in `context` (which must belong to this port's system). Throws if the
  /// size or type does not match, or if the port is connected inside a diagram.
  FixedInputPortValue& FixValue(Context* context, const AbstractValue& value) const;
  FixedInputPortValue& FixValue(Context* context, const Eigen::VectorXd& value) const;
  template <typename T>
  requires(!std::is_base_of_v<AbstractValue, T> && !std::is_base_of_v<Eigen::MatrixBase<T>, T>)
      FixedInputPortValue& FixValue(Context* context, const T& value) const {
    const Value<T> wrapped(value);
    return FixValue(context, static_cast<const AbstractValue&>(wrapped));
  }
};

}  // namespace caper
