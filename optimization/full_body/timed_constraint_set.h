#pragma once

#include <memory>

#include "optimization/full_body/evaluation_timer.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// A constraint set that forwards to another and adds the wall time of its evaluations to a
/// shared EvaluationTimer (name, size, variable sets and bounds are the inner set's; so is the
/// Hessian, when the inner set has one).
class TimedConstraintSet final : public ConstraintSet {
 public:
  /// Throws std::invalid_argument if inner or timer is null.
  TimedConstraintSet(std::unique_ptr<ConstraintSet> inner, std::shared_ptr<EvaluationTimer> timer);

  const ConstraintSet& inner() const { return *inner_; }

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                Eigen::Ref<Eigen::VectorXd> g) const override;
  SparsityPattern JacobianPattern() const override { return inner_->JacobianPattern(); }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> values) const override;
  bool HasHessian() const override { return inner_->HasHessian(); }
  SparsityPattern HessianPattern() const override { return inner_->HessianPattern(); }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  std::unique_ptr<ConstraintSet> inner_;
  std::shared_ptr<EvaluationTimer> timer_;
};

}  // namespace caper::opt
