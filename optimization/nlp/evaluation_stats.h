#pragma once

namespace caper::opt {

/// Wall time and calls of a Program's evaluations since its last Build(): with Ipopt, what a
/// solve spends outside its linear algebra. Each figure is the wall time of whole calls, so
/// blocks evaluated on several threads count once.
struct EvaluationStats {
  double value_s = 0.0;       // EvaluateCost and EvaluateConstraints
  double derivative_s = 0.0;  // EvaluateCostGradient and EvaluateJacobian
  double hessian_s = 0.0;     // EvaluateHessian (λᵀ∇²g + obj_factor·∇²f)
  int value_calls = 0;
  int derivative_calls = 0;
  int hessian_calls = 0;
};

}  // namespace caper::opt
