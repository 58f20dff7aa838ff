#include "optimization/nlp/cost_term.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace caper::opt {

CostTerm::CostTerm(std::string name, std::vector<std::string> variable_sets)
    : name_(std::move(name)), variable_sets_(std::move(variable_sets)) {
  if (name_.empty()) throw std::invalid_argument("cost term: empty name");
  for (size_t i = 0; i < variable_sets_.size(); ++i) {
    if (std::find(variable_sets_.begin() + i + 1, variable_sets_.end(), variable_sets_[i]) !=
        variable_sets_.end()) {
      throw std::invalid_argument("cost term '" + name_ + "': variable set '" + variable_sets_[i] +
                                  "' is listed twice");
    }
  }
}

void CostTerm::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>&, double,
                               Eigen::Ref<Eigen::VectorXd>) const {
  throw std::logic_error("cost term '" + name_ + "' provides no Hessian");
}

}  // namespace caper::opt
