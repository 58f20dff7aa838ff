#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/sparsity.h"

namespace caper::opt {

/// A named term of the objective, f(x_local), with its exact gradient.
///
/// x_local is the concatenation of the named variable sets, as for ConstraintSet. The gradient
/// is dense in x_local. The optional Hessian follows ConstraintSet's conventions: each unordered
/// pair of local variables at most once; EvaluateHessian writes scale·∇²f in pattern order.
class CostTerm {
 public:
  /// Throws std::invalid_argument on an empty name or a variable set named twice.
  CostTerm(std::string name, std::vector<std::string> variable_sets);
  virtual ~CostTerm() = default;
  CostTerm(const CostTerm&) = delete;
  CostTerm& operator=(const CostTerm&) = delete;

  const std::string& name() const { return name_; }
  const std::vector<std::string>& variable_sets() const { return variable_sets_; }

  virtual double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local) const = 0;
  /// ∇f in x_local coordinates, written (not added) into gradient.
  virtual void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                                Eigen::Ref<Eigen::VectorXd> gradient) const = 0;

  virtual bool HasHessian() const { return false; }
  virtual SparsityPattern HessianPattern() const { return {}; }
  /// Default: throws std::logic_error.
  virtual void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local, double scale,
                               Eigen::Ref<Eigen::VectorXd> values) const;

 private:
  std::string name_;
  std::vector<std::string> variable_sets_;
};

}  // namespace caper::opt
