#include "optimization/full_body/timed_cost_term.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace caper::opt {
namespace {

const CostTerm& NonNull(const std::unique_ptr<CostTerm>& inner) {
  if (!inner) throw std::invalid_argument("TimedCostTerm: null cost term");
  return *inner;
}

}  // namespace

TimedCostTerm::TimedCostTerm(std::unique_ptr<CostTerm> inner,
                             std::shared_ptr<EvaluationTimer> timer)
    : CostTerm(NonNull(inner).name(), inner->variable_sets()),
      inner_(std::move(inner)),
      timer_(std::move(timer)) {
  if (!timer_) throw std::invalid_argument("TimedCostTerm: null timer");
}

double TimedCostTerm::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local) const {
  const auto start = std::chrono::steady_clock::now();
  const double value = inner_->Evaluate(x_local);
  timer_->value_s += SecondsSince(start);
  ++timer_->value_calls;
  return value;
}

void TimedCostTerm::EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                     Eigen::Ref<Eigen::VectorXd> gradient) const {
  const auto start = std::chrono::steady_clock::now();
  inner_->EvaluateGradient(x_local, gradient);
  timer_->derivative_s += SecondsSince(start);
  ++timer_->derivative_calls;
}

void TimedCostTerm::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local, double scale,
                                    Eigen::Ref<Eigen::VectorXd> values) const {
  const auto start = std::chrono::steady_clock::now();
  inner_->EvaluateHessian(x_local, scale, values);
  timer_->hessian_s += SecondsSince(start);
  ++timer_->hessian_calls;
}

}  // namespace caper::opt
