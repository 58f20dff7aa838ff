#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/cost_term.h"

namespace caper::opt {

/// f(x_local) = Σ_k φ(k, x_local[knot_inputs.col(k)]) with a scalar per-knot function φ written
/// as an AutoDiffFunction functor with one output (Eigen::Matrix<T, 1, 1>). knot_inputs follows
/// KnotConstraintSet's convention (kIn × K local indices, at most once per knot). The gradient
/// and, with exact_hessian, the per-knot lower-triangle Hessians come from AutoDiff; a functor
/// that knows its gradient in closed form gives it as a const `ValueAndJacobian(int knot, const
/// Input&, Output&, Jacobian&)` in double (AutoDiffFunction's types), called instead.
template <class Functor, int kIn>
class KnotCostTerm final : public CostTerm {
 public:
  using Function = AutoDiffFunction<Functor, kIn, 1>;
  static constexpr bool kAnalyticGradient =
      requires(const Functor& f, typename Function::Input x, typename Function::Output y,
               typename Function::Jacobian jacobian) {
    f.ValueAndJacobian(0, x, y, jacobian);
  };

  /// Throws std::invalid_argument on a negative index or an index twice in one knot.
  KnotCostTerm(std::string name, std::vector<std::string> variable_sets,
               Eigen::MatrixXi knot_inputs, Functor functor, bool exact_hessian = true)
      : CostTerm(std::move(name), std::move(variable_sets)),
        function_(std::move(functor), static_cast<int>(knot_inputs.rows()), 1),
        knot_inputs_(std::move(knot_inputs)),
        exact_hessian_(exact_hessian) {
    const int n = function_.input_size();
    for (int k = 0; k < num_knots(); ++k) {
      for (int i = 0; i < n; ++i) {
        bool repeated = false;
        for (int j = 0; j < i; ++j) repeated |= knot_inputs_(i, k) == knot_inputs_(j, k);
        if (knot_inputs_(i, k) < 0 || repeated) {
          throw std::invalid_argument("cost term '" + this->name() + "': knot " +
                                      std::to_string(k) + " has invalid or repeated index " +
                                      std::to_string(knot_inputs_(i, k)));
        }
      }
    }
    input_.resize(n);
    jacobian_.resize(1, n);
    hessian_.resize(n, n);
    lambda_.setOnes();
  }

  int num_knots() const { return static_cast<int>(knot_inputs_.cols()); }

  double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local) const override {
    double total = 0.0;
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      function_.Value(k, input_, output_);
      total += output_[0];
    }
    return total;
  }

  void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> gradient) const override {
    gradient.setZero();
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      if constexpr (kAnalyticGradient) {
        function_.functor().ValueAndJacobian(k, input_, output_, jacobian_);
      } else {
        function_.ValueAndJacobian(k, input_, output_, jacobian_);
      }
      for (int i = 0; i < function_.input_size(); ++i) {
        gradient[knot_inputs_(i, k)] += jacobian_(0, i);
      }
    }
  }

  bool HasHessian() const override { return exact_hessian_; }

  SparsityPattern HessianPattern() const override {
    if (!exact_hessian_) return {};
    const int n = function_.input_size();
    SparsityPattern pattern;
    for (int k = 0; k < num_knots(); ++k) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j) pattern.push_back({knot_inputs_(i, k), knot_inputs_(j, k)});
      }
    }
    return pattern;
  }

  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local, double scale,
                       Eigen::Ref<Eigen::VectorXd> values) const override {
    if (!exact_hessian_) CostTerm::EvaluateHessian(x_local, scale, values);
    const int n = function_.input_size();
    Eigen::Index v = 0;
    lambda_[0] = scale;
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      function_.LagrangianHessian(k, input_, lambda_, hessian_);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j) values[v++] = hessian_(i, j);
      }
    }
  }

 private:
  void Gather(const Eigen::Ref<const Eigen::VectorXd>& x_local, int knot) const {
    for (int i = 0; i < function_.input_size(); ++i) input_[i] = x_local[knot_inputs_(i, knot)];
  }

  Function function_;
  Eigen::MatrixXi knot_inputs_;
  bool exact_hessian_;
  mutable typename Function::Input input_;
  mutable typename Function::Output output_;
  mutable typename Function::Output lambda_;
  mutable typename Function::Jacobian jacobian_;
  mutable typename Function::Hessian hessian_;
};

}  // namespace caper::opt
