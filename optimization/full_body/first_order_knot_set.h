#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// KnotConstraintSet's first-order twin (same knot_inputs convention: column k lists the x_local
/// entries knot k reads, in the functor's argument order): values and exact Jacobians by
/// AutoDiff, no Hessian. For functors whose input is too large for the nested AutoDiff Hessian
/// (the full-body blocks read 18 to 54 variables; with exact Hessians they use
/// PartialHessianKnotSet instead). An affine functor (the friction polygon, the voltage band) is
/// declared so: its Hessian is exactly zero (HasHessian, with an empty pattern), which lets a
/// program with it have an exact Hessian; the derivative checker verifies the claim.
/// A functor that knows its Jacobian in closed form gives it as a const
/// `ValueAndJacobian(int knot, const Input&, Output&, Jacobian&)` in double (the types of
/// AutoDiffFunction), which is then called instead of AutoDiff.
template <class Functor>
class FirstOrderKnotSet final : public ConstraintSet {
 public:
  static constexpr int kIn = Functor::kInputSize;
  static constexpr int kOut = Functor::kOutputSize;
  using Function = AutoDiffFunction<Functor, kIn, kOut>;
  static constexpr bool kAnalyticJacobian =
      requires(const Functor& f, typename Function::Input x, typename Function::Output y,
               typename Function::Jacobian jacobian) {
    f.ValueAndJacobian(0, x, y, jacobian);
  };

  /// Throws std::invalid_argument if knot_inputs does not have kIn rows.
  FirstOrderKnotSet(std::string name, std::vector<std::string> variable_sets,
                    Eigen::MatrixXi knot_inputs, Functor functor, bool affine = false)
      : ConstraintSet(name, kOut * static_cast<int>(knot_inputs.cols()), std::move(variable_sets)),
        function_(std::move(functor)),
        knot_inputs_(std::move(knot_inputs)),
        affine_(affine) {
    if (knot_inputs_.rows() != kIn) {
      throw std::invalid_argument("constraint set '" + this->name() + "': knot inputs need " +
                                  std::to_string(kIn) + " rows");
    }
  }

  int num_knots() const { return static_cast<int>(knot_inputs_.cols()); }

  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                Eigen::Ref<Eigen::VectorXd> g) const override {
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      function_.Value(k, input_, output_);
      g.template segment<kOut>(k * kOut) = output_;
    }
  }

  SparsityPattern JacobianPattern() const override {
    SparsityPattern pattern;
    pattern.reserve(static_cast<size_t>(num_knots()) * kIn * kOut);
    for (int k = 0; k < num_knots(); ++k) {
      for (int r = 0; r < kOut; ++r) {
        for (int c = 0; c < kIn; ++c) pattern.push_back({k * kOut + r, knot_inputs_(c, k)});
      }
    }
    return pattern;
  }

  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                        Eigen::Ref<Eigen::VectorXd> values) const override {
    Eigen::Index v = 0;
    for (int k = 0; k < num_knots(); ++k) {
      Gather(x_local, k);
      if constexpr (kAnalyticJacobian) {
        function_.functor().ValueAndJacobian(k, input_, output_, *jacobian_);
      } else {
        function_.ValueAndJacobian(k, input_, output_, *jacobian_);
      }
      for (int r = 0; r < kOut; ++r) {
        for (int c = 0; c < kIn; ++c) values[v++] = (*jacobian_)(r, c);
      }
    }
  }

  /// An affine functor's Hessian: zero, no entries.
  bool HasHessian() const override { return affine_; }
  SparsityPattern HessianPattern() const override { return {}; }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override {
    if (!affine_) ConstraintSet::EvaluateHessian(x_local, lambda, values);
  }

 private:
  void Gather(const Eigen::Ref<const Eigen::VectorXd>& x_local, int knot) const {
    for (int i = 0; i < kIn; ++i) input_[i] = x_local[knot_inputs_(i, knot)];
  }

  Function function_;
  Eigen::MatrixXi knot_inputs_;
  bool affine_;
  mutable typename Function::Input input_;
  mutable typename Function::Output output_;
  std::unique_ptr<typename Function::Jacobian> jacobian_ =
      std::make_unique<typename Function::Jacobian>();
};

template <class Functor>
std::unique_ptr<FirstOrderKnotSet<Functor>> MakeFirstOrderKnotSet(
    std::string name, std::vector<std::string> variable_sets, Eigen::MatrixXi knot_inputs,
    Functor functor, bool affine = false) {
  return std::make_unique<FirstOrderKnotSet<Functor>>(std::move(name), std::move(variable_sets),
                                                      std::move(knot_inputs), std::move(functor),
                                                      affine);
}

}  // namespace caper::opt
