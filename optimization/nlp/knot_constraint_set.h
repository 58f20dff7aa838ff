#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// The same small function applied at many knots: rows [k·kOut, (k+1)·kOut) of this block are
/// f(k, x_local[knot_inputs.col(k)]), for k = 0 .. knot_inputs.cols()-1.
///
/// knot_inputs is kIn × K: column k lists, in the functor's argument order, which entries of
/// x_local (the concatenation of `variable_sets`) knot k reads; an index may appear in many knots
/// but at most once per knot. Each knot contributes a dense kOut × kIn Jacobian block (row-major
/// in the value array) and, with exact_hessian, the lower triangle of its kIn × kIn Hessian of
/// λ_kᵀf. Derivatives come from AutoDiffFunction (see there for the functor's signature).
/// Bounds start at zero (equality); SetKnotBounds sets the same bounds at every knot.
template <class Functor, int kIn, int kOut>
class KnotConstraintSet final : public ConstraintSet {
 public:
  using Function = AutoDiffFunction<Functor, kIn, kOut>;

  /// Throws std::invalid_argument if knot_inputs has the wrong number of rows, a negative
  /// index, or an index twice in one knot (the message names the set and the knot).
  KnotConstraintSet(std::string name, std::vector<std::string> variable_sets,
                    Eigen::MatrixXi knot_inputs, Functor functor, bool exact_hessian = true,
                    int output_size = kOut)
      : ConstraintSet(name, output_size * static_cast<int>(knot_inputs.cols()),
                      std::move(variable_sets)),
        function_(std::move(functor), static_cast<int>(knot_inputs.rows()), output_size),
        knot_inputs_(std::move(knot_inputs)),
        exact_hessian_(exact_hessian) {
    const int n = function_.input_size();
    for (int k = 0; k < num_knots(); ++k) {
      for (int i = 0; i < n; ++i) {
        if (knot_inputs_(i, k) < 0) {
          throw std::invalid_argument("constraint set '" + this->name() + "': knot " +
                                      std::to_string(k) + " reads negative index " +
                                      std::to_string(knot_inputs_(i, k)));
        }
        for (int j = 0; j < i; ++j) {
          if (knot_inputs_(i, k) == knot_inputs_(j, k)) {
            throw std::invalid_argument("constraint set '" + this->name() + "': knot " +
                                        std::to_string(k) + " reads index " +
                                        std::to_string(knot_inputs_(i, k)) + " twice");
          }
        }
      }
    }
    input_.resize(n);
    output_.resize(output_size);
    lambda_.resize(output_size);
    jacobian_.resize(output_size, n);
    hessian_.resize(n, n);
  }

  int num_knots() const { return static_cast<int>(knot_inputs_.cols()); }
  const Eigen::MatrixXi& knot_inputs() const { return knot_inputs_; }
  const Function& function() const { return function_; }

  /// The same bounds at every knot (each of size kOut).
  void SetKnotBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    const int m = function_.output_size();
    if (lower.size() != m || upper.size() != m) {
      throw std::invalid_argument("constraint set '" + name() + "': knot bounds have sizes " +
                                  std::to_string(lower.size()) + " and " +
                                  std::to_string(upper.size()) + ", expected " + std::to_string(m));
    }
    SetBounds(lower.replicate(num_knots(), 1), upper.replicate(num_knots(), 1));
  }

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                Eigen::Ref<Eigen::VectorXd> g) const override {
    const int m = function_.output_size();
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      function_.Value(k, input_, output_);
      g.segment(k * m, m) = output_;
    }
  }

  SparsityPattern JacobianPattern() const override {
    const int n = function_.input_size();
    const int m = function_.output_size();
    SparsityPattern pattern;
    pattern.reserve(static_cast<size_t>(num_knots()) * n * m);
    for (int k = 0; k < num_knots(); ++k) {
      for (int r = 0; r < m; ++r) {
        for (int c = 0; c < n; ++c) pattern.push_back({k * m + r, knot_inputs_(c, k)});
      }
    }
    return pattern;
  }

  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> values) const override {
    const int n = function_.input_size();
    const int m = function_.output_size();
    Eigen::Index v = 0;
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      function_.ValueAndJacobian(k, input_, output_, jacobian_);
      for (int r = 0; r < m; ++r) {
        for (int c = 0; c < n; ++c) values[v++] = jacobian_(r, c);
      }
    }
  }

  bool HasHessian() const override { return exact_hessian_; }

  SparsityPattern HessianPattern() const override {
    if (!exact_hessian_) return {};
    const int n = function_.input_size();
    SparsityPattern pattern;
    pattern.reserve(static_cast<size_t>(num_knots()) * n * (n + 1) / 2);
    for (int k = 0; k < num_knots(); ++k) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j) pattern.push_back({knot_inputs_(i, k), knot_inputs_(j, k)});
      }
    }
    return pattern;
  }

  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override {
    if (!exact_hessian_) ConstraintSet::EvaluateHessian(x_local, lambda, values);
    const int n = function_.input_size();
    const int m = function_.output_size();
    Eigen::Index v = 0;
    for (int k = 0; k < num_knots(); ++k) {
      lambda_ = lambda.segment(k * m, m);
      if (lambda_.isZero(0.0)) {
        for (int i = 0; i < n * (n + 1) / 2; ++i) values[v++] = 0.0;
        continue;
      }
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
  // Scratch for one knot (fixed-size when kIn, kOut are): evaluations do not allocate.
  mutable typename Function::Input input_;
  mutable typename Function::Output output_;
  mutable typename Function::Output lambda_;
  mutable typename Function::Jacobian jacobian_;
  mutable typename Function::Hessian hessian_;
};

/// Deduces the sizes from the functor's static members kInputSize and kOutputSize.
template <class Functor>
auto MakeKnotConstraintSet(std::string name, std::vector<std::string> variable_sets,
                           Eigen::MatrixXi knot_inputs, Functor functor,
                           bool exact_hessian = true) {
  return std::make_unique<KnotConstraintSet<Functor, Functor::kInputSize, Functor::kOutputSize>>(
      std::move(name), std::move(variable_sets), std::move(knot_inputs), std::move(functor),
      exact_hessian);
}

}  // namespace caper::opt
