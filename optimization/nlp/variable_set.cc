#include "optimization/nlp/variable_set.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "optimization/nlp/infinity.h"

namespace caper::opt {

VariableSet::VariableSet(std::string name, int size) : name_(std::move(name)) {
  if (size < 0) {
    throw std::invalid_argument("variable set '" + name_ + "': size " + std::to_string(size) +
                                " is negative");
  }
  lower_ = Eigen::VectorXd::Constant(size, -kInf);
  upper_ = Eigen::VectorXd::Constant(size, kInf);
  initial_ = Eigen::VectorXd::Zero(size);
  scale_ = Eigen::VectorXd::Ones(size);
  Validate();
}

VariableSet::VariableSet(std::string name, Eigen::VectorXd lower, Eigen::VectorXd upper,
                         Eigen::VectorXd initial)
    : name_(std::move(name)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      initial_(std::move(initial)),
      scale_(Eigen::VectorXd::Ones(lower_.size())) {
  Validate();
}

void VariableSet::SetBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  Eigen::VectorXd old_lower = std::move(lower_);
  Eigen::VectorXd old_upper = std::move(upper_);
  lower_ = lower;
  upper_ = upper;
  try {
    Validate();
  } catch (...) {
    lower_ = std::move(old_lower);
    upper_ = std::move(old_upper);
    throw;
  }
}

void VariableSet::SetBounds(int index, double lower, double upper) {
  CheckIndex(index);
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    throw std::invalid_argument("variable set '" + name_ + "': bounds of variable " +
                                std::to_string(index) + " are invalid (lower " +
                                std::to_string(lower) + ", upper " + std::to_string(upper) + ")");
  }
  lower_[index] = lower;
  upper_[index] = upper;
}

void VariableSet::SetInitial(const Eigen::VectorXd& initial) {
  if (initial.size() != size()) {
    throw std::invalid_argument("variable set '" + name_ + "': initial guess has size " +
                                std::to_string(initial.size()) + ", expected " +
                                std::to_string(size()));
  }
  for (int i = 0; i < size(); ++i) {
    if (!std::isfinite(initial[i])) {
      throw std::invalid_argument("variable set '" + name_ + "': initial value " +
                                  std::to_string(i) + " is not finite");
    }
  }
  initial_ = initial;
}

void VariableSet::SetScale(double scale) {
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw std::invalid_argument("variable set '" + name_ + "': scale " + std::to_string(scale) +
                                " is not a positive finite number");
  }
  scale_.setConstant(scale);
}

void VariableSet::SetScale(int index, double scale) {
  CheckIndex(index);
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw std::invalid_argument("variable set '" + name_ + "': scale " + std::to_string(scale) +
                                " of variable " + std::to_string(index) +
                                " is not a positive finite number");
  }
  scale_[index] = scale;
}

void VariableSet::CheckIndex(int index) const {
  if (index < 0 || index >= size()) {
    throw std::invalid_argument("variable set '" + name_ + "': index " + std::to_string(index) +
                                " out of range [0, " + std::to_string(size()) + ")");
  }
}

void VariableSet::Validate() const {
  if (name_.empty()) throw std::invalid_argument("variable set: empty name");
  if (upper_.size() != lower_.size() || initial_.size() != lower_.size()) {
    throw std::invalid_argument("variable set '" + name_ + "': lower, upper and initial sizes (" +
                                std::to_string(lower_.size()) + ", " +
                                std::to_string(upper_.size()) + ", " +
                                std::to_string(initial_.size()) + ") differ");
  }
  for (int i = 0; i < size(); ++i) {
    if (std::isnan(lower_[i]) || std::isnan(upper_[i]) || lower_[i] > upper_[i]) {
      throw std::invalid_argument("variable set '" + name_ + "': bounds of variable " +
                                  std::to_string(i) + " are invalid (lower " +
                                  std::to_string(lower_[i]) + ", upper " +
                                  std::to_string(upper_[i]) + ")");
    }
    if (!std::isfinite(initial_[i])) {
      throw std::invalid_argument("variable set '" + name_ + "': initial value " +
                                  std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace caper::opt
