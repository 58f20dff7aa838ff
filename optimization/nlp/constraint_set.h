#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/sparsity.h"

namespace caper::opt {

/// A named block of constraints  lower <= g(x_local) <= upper  with exact first derivatives.
///
/// Conventions:
/// - x_local is the concatenation, in the order given to the constructor, of the variable sets
///   this block reads (named; the Program resolves the names).
/// - The Jacobian ∂g/∂x_local is sparse. JacobianPattern() is called once when the Program is
///   built; EvaluateJacobian() then writes the values in exactly that order, every time.
/// - Optionally the block provides the Hessian of λᵀg (λ its own multipliers): HessianPattern()
///   lists each unordered pair {i, j} of local variables at most once (which of (i, j) or (j, i)
///   does not matter: the Program stores the lower triangle of the global matrix), and
///   EvaluateHessian() writes Σ_r λ_r ∂²g_r/∂x_i∂x_j in that order.
/// Evaluation methods are const and must not allocate in hot use (keep buffers as members).
class ConstraintSet {
 public:
  /// Bounds start as equality to zero. Throws std::invalid_argument on an empty name, a negative
  /// size or a variable set named twice.
  ConstraintSet(std::string name, int size, std::vector<std::string> variable_sets);
  virtual ~ConstraintSet() = default;
  ConstraintSet(const ConstraintSet&) = delete;
  ConstraintSet& operator=(const ConstraintSet&) = delete;

  const std::string& name() const { return name_; }
  int size() const { return static_cast<int>(lower_.size()); }
  const std::vector<std::string>& variable_sets() const { return variable_sets_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Throws std::invalid_argument on a size mismatch, NaN or lower > upper (naming the row).
  void SetBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

  /// g(x_local), written into g (size()).
  virtual void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> g) const = 0;
  /// Rows in [0, size()), columns in [0, x_local size).
  virtual SparsityPattern JacobianPattern() const = 0;
  /// Values of ∂g/∂x_local in JacobianPattern() order.
  virtual void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                Eigen::Ref<Eigen::VectorXd> values) const = 0;

  /// Whether EvaluateHessian is implemented (default: no, the solver then approximates).
  virtual bool HasHessian() const { return false; }
  virtual SparsityPattern HessianPattern() const { return {}; }
  /// Values of Σ_r λ_r ∇²g_r in HessianPattern() order. Default: throws std::logic_error.
  virtual void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                               const Eigen::Ref<const Eigen::VectorXd>& lambda,
                               Eigen::Ref<Eigen::VectorXd> values) const;

 private:
  std::string name_;
  std::vector<std::string> variable_sets_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

}  // namespace caper::opt
