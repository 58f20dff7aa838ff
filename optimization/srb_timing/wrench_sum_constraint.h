#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// The total force and its moment about the world origin on the SRB over one interval, as
/// auxiliary variables (scaled forces, see srb_dynamics_functions.h):
///   F - Σ_s f^s = 0,   A - Σ_s p_f^s × f^s = 0      (6 rows per interval),
/// over the stance feet s of the interval's phase. Linear and bilinear, so the derivatives are
/// written by hand: ∂(-p×f)/∂f = -hat(p), ∂(-p×f)/∂p = hat(f), and the Hessian of -λᵀ(p×f) has
/// the cross block ∂²/∂p_i∂f_j = hat(λ)_ij. Variable indices are local to the block (the
/// transcription gives it every variable set, so they are also global).
class WrenchSumConstraint final : public ConstraintSet {
 public:
  struct Foot {
    int force = 0;     // first index of f^s
    int position = 0;  // first index of p_f^s
  };
  struct Interval {
    int total_force = 0;   // first index of F
    int total_moment = 0;  // first index of A
    std::vector<Foot> feet;
  };

  /// Throws std::invalid_argument (from ConstraintSet) on a bad name.
  WrenchSumConstraint(std::string name, std::vector<std::string> variable_sets,
                      std::vector<Interval> intervals);

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  SparsityPattern JacobianPattern() const override;
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> values) const override;
  bool HasHessian() const override { return true; }
  SparsityPattern HessianPattern() const override;
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  std::vector<Interval> intervals_;
};

}  // namespace caper::opt
