#pragma once

#include <string>
#include <utility>

#include "framework/core/leaf_system.h"

namespace caper {

/// Outputs a constant value of any type T, held as an abstract parameter (so it can be replaced
/// per context). The abstract twin of ConstantVectorSource: a plan computed earlier (a cached
/// SRB or full-body plan, or one chosen by hand) stands in for the planner block that would
/// compute it, on a port of the same name.
///
/// Ports: output named `output_name` (abstract T). Depends on the parameter only.
template <typename T>
class ConstantValueSource final : public LeafSystem {
 public:
  ConstantValueSource(T value, std::string output_name) {
    DeclareAbstractParameter(value);
    DeclareAbstractOutputPort<T>(
        std::move(output_name), value,
        [this](const Context& context, T* out) { *out = GetValue(context); },
        {DependencyTicket::Parameters()});
  }

  const T& GetValue(const Context& context) const {
    ValidateContext(context);
    return context.as_leaf().get_abstract_parameter<T>(0);
  }
  void SetValue(Context* context, T value) const {
    ValidateContext(*context);
    context->as_leaf().get_mutable_abstract_parameter<T>(0) = std::move(value);
  }
};

}  // namespace caper
