#pragma once

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "optimization/nlp/autodiff_function.h"
#include "optimization/nlp/constraint_set.h"

namespace caper::opt {

/// KnotConstraintSet for functors whose second derivatives all involve a few of their inputs.
///
/// The SRB defects are low-order polynomials: the rotation step R_k Exp(θ) is affine in (R_k,
/// R_{k+1}) for fixed θ, the translation defect affine in everything but T_i, and so on. The
/// functor lists those few inputs as `kHessianInputs` (every ∂²f/∂x_a∂x_b with neither a nor b
/// among them is zero) and the inputs that enter only as an added linear term as
/// `kLinearInputs` (no second derivative at all). The Hessian of λᵀf then has rows only at
/// kHessianInputs; they come from forward-over-forward AutoDiff with the outer pass over those
/// K inputs alone and the inner one over the n − L inputs that are not linear (at most n·K
/// derivative pairs instead of n², for RotationStep 63 instead of 441), and the pattern lists
/// only those rows minus the linear columns (RotationStep: 33 entries per knot instead of 231),
/// which also keeps MUMPS's factor small. A wrong declaration shows up as a
/// mismatch in the derivative checker (the tests run it on every block).
/// Values and Jacobians are AutoDiffFunction's. Rows of knot k are [k·kOut, (k+1)·kOut).
template <class Functor>
class PartialHessianKnotSet final : public ConstraintSet {
 public:
  static constexpr int kIn = Functor::kInputSize;
  static constexpr int kOut = Functor::kOutputSize;
  static constexpr int kK = static_cast<int>(Functor::kHessianInputs.size());
  static constexpr int kN = kIn - static_cast<int>(Functor::kLinearInputs.size());  // not linear
  using Function = AutoDiffFunction<Functor, kIn, kOut>;
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, kN, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, kK, 1>>;

  /// knot_inputs is kIn × K (see KnotConstraintSet). Throws std::invalid_argument on a wrong row
  /// count or a negative index.
  PartialHessianKnotSet(std::string name, std::vector<std::string> variable_sets,
                        Eigen::MatrixXi knot_inputs, Functor functor, bool exact_hessian = true)
      : ConstraintSet(name, kOut * static_cast<int>(knot_inputs.cols()), std::move(variable_sets)),
        function_(std::move(functor)),
        knot_inputs_(std::move(knot_inputs)),
        exact_hessian_(exact_hessian) {
    if (knot_inputs_.rows() != kIn || (knot_inputs_.size() > 0 && knot_inputs_.minCoeff() < 0)) {
      throw std::invalid_argument("constraint set '" + this->name() + "': bad knot inputs");
    }
    std::array<char, kIn> kind{};  // 0 other, 1 Hessian input, 2 linear
    for (int a : Functor::kHessianInputs) kind[a] = 1;
    for (int a : Functor::kLinearInputs) kind[a] = 2;
    // The inner pass's direction of each input that is not linear.
    int next = 0;
    for (int b = 0; b < kIn; ++b) inner_[b] = kind[b] == 2 ? -1 : next++;
    if (next != kN) {
      throw std::invalid_argument("constraint set '" + this->name() +
                                  "': an input listed twice in kLinearInputs");
    }
    // Entries per knot: (a, b) for Hessian inputs a (position s) and b either a Hessian input
    // at position <= s or an input that is neither.
    for (int s = 0; s < kK; ++s) {
      for (int t = 0; t <= s; ++t) entries_.push_back({s, Functor::kHessianInputs[t]});
      for (int b = 0; b < kIn; ++b) {
        if (kind[b] == 0) entries_.push_back({s, b});
      }
    }
  }

  int num_knots() const { return static_cast<int>(knot_inputs_.cols()); }

  void SetKnotBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    SetBounds(lower.replicate(num_knots(), 1), upper.replicate(num_knots(), 1));
  }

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
      function_.ValueAndJacobian(k, input_, output_, jacobian_);
      for (int r = 0; r < kOut; ++r) {
        for (int c = 0; c < kIn; ++c) values[v++] = jacobian_(r, c);
      }
    }
  }

  bool HasHessian() const override { return exact_hessian_; }

  SparsityPattern HessianPattern() const override {
    if (!exact_hessian_) return {};
    SparsityPattern pattern;
    pattern.reserve(static_cast<size_t>(num_knots()) * entries_.size());
    for (int k = 0; k < num_knots(); ++k) {
      for (const auto& [s, b] : entries_) {
        pattern.push_back({knot_inputs_(Functor::kHessianInputs[s], k), knot_inputs_(b, k)});
      }
    }
    return pattern;
  }

  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x_local,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values) const override {
    if (!exact_hessian_) ConstraintSet::EvaluateHessian(x_local, lambda, values);
    const Eigen::Matrix<double, kN, 1> zero = Eigen::Matrix<double, kN, 1>::Zero();
    const int per_knot = static_cast<int>(entries_.size());
    for (int k = 0; k < num_knots(); ++k) {
      Eigen::Ref<Eigen::VectorXd> out = values.segment(k * per_knot, per_knot);
      const auto l = lambda.template segment<kOut>(k * kOut);
      if (l.isZero(0.0)) {
        out.setZero();
        continue;
      }
      Gather(x_local, k);
      Eigen::Matrix<Outer, kIn, 1> ax;
      for (int i = 0; i < kIn; ++i) {
        ax[i].value() = inner_[i] >= 0 ? Inner(input_[i], kN, inner_[i]) : Inner(input_[i], zero);
        ax[i].derivatives().setConstant(Inner(0.0, zero));
      }
      for (int s = 0; s < kK; ++s) {
        ax[Functor::kHessianInputs[s]].derivatives()[s] = Inner(1.0, zero);
      }
      Eigen::Matrix<Outer, kOut, 1> ay;
      Call(k, ax, ay);
      rows_.setZero();  // rows_(s, inner_[b]) = Σ_r λ_r ∂²f_r / ∂x_{a_s} ∂x_b
      for (int r = 0; r < kOut; ++r) {
        if (l[r] == 0.0 || ay[r].derivatives().size() == 0) continue;
        for (int s = 0; s < kK; ++s) {
          const auto& second = ay[r].derivatives()[s].derivatives();
          if (second.size() != 0) rows_.row(s) += l[r] * second.transpose();
        }
      }
      for (int e = 0; e < per_knot; ++e) {
        out[e] = rows_(entries_[e].first, inner_[entries_[e].second]);
      }
    }
  }

 private:
  template <class T>
  void Call(int knot, const Eigen::Matrix<T, kIn, 1>& x, Eigen::Matrix<T, kOut, 1>& y) const {
    if constexpr (requires { function_.functor()(knot, x, y); }) {
      function_.functor()(knot, x, y);
    } else {
      function_.functor()(x, y);
    }
  }

  void Gather(const Eigen::Ref<const Eigen::VectorXd>& x_local, int knot) const {
    for (int i = 0; i < kIn; ++i) input_[i] = x_local[knot_inputs_(i, knot)];
  }

  Function function_;
  Eigen::MatrixXi knot_inputs_;
  bool exact_hessian_;
  std::vector<std::pair<int, int>> entries_;  // (Hessian-input position, local input)
  std::array<int, kIn> inner_{};              // inner direction of each input, -1 if linear
  mutable Eigen::Matrix<double, kIn, 1> input_;
  mutable Eigen::Matrix<double, kOut, 1> output_;
  mutable Eigen::Matrix<double, kOut, kIn> jacobian_;
  mutable Eigen::Matrix<double, kK, kN> rows_;
};

template <class Functor>
auto MakePartialHessianKnotSet(std::string name, std::vector<std::string> variable_sets,
                               Eigen::MatrixXi knot_inputs, Functor functor,
                               bool exact_hessian = true) {
  return std::make_unique<PartialHessianKnotSet<Functor>>(std::move(name), std::move(variable_sets),
                                                          std::move(knot_inputs),
                                                          std::move(functor), exact_hessian);
}

}  // namespace caper::opt
