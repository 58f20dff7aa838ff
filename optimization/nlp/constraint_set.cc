#include "optimization/nlp/constraint_set.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace caper::opt {

ConstraintSet::ConstraintSet(std::string name, int size, std::vector<std::string> variable_sets)
    : name_(std::move(name)), variable_sets_(std::move(variable_sets)) {
  if (name_.empty()) throw std::invalid_argument("constraint set: empty name");
  if (size < 0) {
    throw std::invalid_argument("constraint set '" + name_ + "': size " + std::to_string(size) +
                                " is negative");
  }
  for (size_t i = 0; i < variable_sets_.size(); ++i) {
    if (std::find(variable_sets_.begin() + i + 1, variable_sets_.end(), variable_sets_[i]) !=
        variable_sets_.end()) {
      throw std::invalid_argument("constraint set '" + name_ + "': variable set '" +
                                  variable_sets_[i] + "' is listed twice");
    }
  }
  lower_ = Eigen::VectorXd::Zero(size);
  upper_ = Eigen::VectorXd::Zero(size);
}

void ConstraintSet::SetBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != size() || upper.size() != size()) {
    throw std::invalid_argument(
        "constraint set '" + name_ + "': bounds have sizes " + std::to_string(lower.size()) +
        " and " + std::to_string(upper.size()) + ", expected " + std::to_string(size()));
  }
  for (int i = 0; i < size(); ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]) || lower[i] > upper[i]) {
      throw std::invalid_argument("constraint set '" + name_ + "': bounds of row " +
                                  std::to_string(i) + " are invalid (lower " +
                                  std::to_string(lower[i]) + ", upper " + std::to_string(upper[i]) +
                                  ")");
    }
  }
  lower_ = lower;
  upper_ = upper;
}

void ConstraintSet::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&,
                                    const Eigen::Ref<const Eigen::VectorXd>&,
                                    Eigen::Ref<Eigen::VectorXd>) const {
  throw std::logic_error("constraint set '" + name_ + "' provides no Hessian");
}

}  // namespace caper::opt
