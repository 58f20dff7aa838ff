#pragma once

#include <chrono>

namespace caper::opt {

/// Wall time spent in a transcription's block evaluations (filled by TimedConstraintSet and
/// TimedCostTerm): values vs first derivatives vs the exact Hessians (FullBodyOptions::
/// exact_hessian), and how often each ran.
struct EvaluationTimer {
  double value_s = 0.0;       // constraint values and cost values
  double derivative_s = 0.0;  // constraint Jacobians and cost gradients
  double hessian_s = 0.0;     // constraint Hessians (λᵀ∇²g)
  int value_calls = 0;
  int derivative_calls = 0;
  int hessian_calls = 0;
};

/// Seconds of wall time since `start`, what the timed blocks add to an EvaluationTimer.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace caper::opt
