#include "optimization/full_body/timed_constraint_set.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace caper::opt {
namespace {

const ConstraintSet& NonNull(const std::unique_ptr<ConstraintSet>& inner) {
  if (!inner) throw std::invalid_argument("TimedConstraintSet: null constraint set");
  return *inner;
}

}  // namespace

TimedConstraintSet::TimedConstraintSet(std::unique_ptr<ConstraintSet> inner,
                                       std::shared_ptr<EvaluationTimer> timer)
    : ConstraintSet(NonNull(inner).name(), inner->size(), inner->variable_sets()),
      inner_(std::move(inner)),
      timer_(std::move(timer)) {
  if (!timer_) throw std::invalid_argument("TimedConstraintSet: null timer");
  SetBounds(inner_->lower(), inner_->upper());
}

void TimedConstraintSet::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                  Eigen::Ref<Eigen::VectorXd> g) const {
  const auto start = std::chrono::steady_clock::now();
  inner_->Evaluate(x_local, g);
  timer_->value_s += SecondsSince(start);
  ++timer_->value_calls;
}

void TimedConstraintSet::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                          Eigen::Ref<Eigen::VectorXd> values) const {
  const auto start = std::chrono::steady_clock::now();
  inner_->EvaluateJacobian(x_local, values);
  timer_->derivative_s += SecondsSince(start);
  ++timer_->derivative_calls;
}

void TimedConstraintSet::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                         const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                         Eigen::Ref<Eigen::VectorXd> values) const {
  const auto start = std::chrono::steady_clock::now();
  inner_->EvaluateHessian(x_local, lambda, values);
  timer_->hessian_s += SecondsSince(start);
  ++timer_->hessian_calls;
}

}  // namespace caper::opt
