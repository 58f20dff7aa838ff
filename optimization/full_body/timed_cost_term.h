#pragma once

#include <memory>

#include "optimization/full_body/evaluation_timer.h"
#include "optimization/nlp/cost_term.h"

namespace caper::opt {

/// A cost term that forwards to another and adds the wall time of its evaluations to a shared
/// EvaluationTimer (values to value_s, gradients to derivative_s, Hessians to hessian_s), as
/// TimedConstraintSet does for the constraints; name and variable sets are the inner term's.
class TimedCostTerm final : public CostTerm {
 public:
  /// Throws std::invalid_argument if inner or timer is null.
  TimedCostTerm(std::unique_ptr<CostTerm> inner, std::shared_ptr<EvaluationTimer> timer);

  const CostTerm& inner() const { return *inner_; }

  double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local) const override;
  void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> gradient) const override;
  bool HasHessian() const override { return inner_->HasHessian(); }
  SparsityPattern HessianPattern() const override { return inner_->HessianPattern(); }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local, double scale,
                       Eigen::Ref<Eigen::VectorXd> values) const override;

 private:
  std::unique_ptr<CostTerm> inner_;
  std::shared_ptr<EvaluationTimer> timer_;
};

}  // namespace caper::opt
