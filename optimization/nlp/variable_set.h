#pragma once

#include <string>

#include <Eigen/Core>

namespace caper::opt {

/// A named block of decision variables with box bounds and an initial guess.
///
/// Bounds may be infinite (±std::numeric_limits<double>::infinity()); lower == upper fixes a
/// variable. The initial guess need not lie inside the bounds (solvers project it).
class VariableSet {
 public:
  /// `size` free variables (bounds ±inf) starting at zero.
  /// Throws std::invalid_argument if the name is empty or size < 0.
  VariableSet(std::string name, int size);

  /// Throws std::invalid_argument if the sizes differ, a bound is NaN, lower > upper anywhere or
  /// an initial value is not finite; the message names the set and the index.
  VariableSet(std::string name, Eigen::VectorXd lower, Eigen::VectorXd upper,
              Eigen::VectorXd initial);

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& initial() const { return initial_; }
  /// Typical magnitude of each variable (default 1). A solver that supports it works with
  /// x / scale, so that the variables it compares (its step sizes, its quasi-Newton model) are
  /// O(1); the solution does not depend on it, the path to it does.
  const Eigen::VectorXd& scale() const { return scale_; }

  /// Same checks as the constructor.
  void SetBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// Bounds of one variable. Throws std::invalid_argument on a bad index or lower > upper.
  void SetBounds(int index, double lower, double upper);
  /// Throws std::invalid_argument on a size mismatch or a non-finite value.
  void SetInitial(const Eigen::VectorXd& initial);
  /// Every variable's typical magnitude. Throws std::invalid_argument, naming the set, unless
  /// scale is finite and > 0.
  void SetScale(double scale);
  /// One variable's. Throws std::invalid_argument on a bad index or scale.
  void SetScale(int index, double scale);

 private:
  void Validate() const;
  void CheckIndex(int index) const;

  std::string name_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  Eigen::VectorXd initial_;
  Eigen::VectorXd scale_;
};

}  // namespace caper::opt
