#pragma once

#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace caper::opt {

/// Exact derivatives of a small vector function y = f(x) (x ∈ R^kIn, y ∈ R^kOut) written once as a
/// template on the scalar type, by Eigen's forward-mode AutoDiff:
///
///   struct Dynamics {
///     template <class T>
///     void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 2, 1>& y) const;
///   };
///
/// The functor may also take a leading `int knot` (the knot it is applied at, for per-knot data):
///   template <class T> void operator()(int knot, const Eigen::Matrix<T, 4, 1>& x,
///                                      Eigen::Matrix<T, 2, 1>& y) const;
///
/// First derivatives use AutoDiffScalar<Matrix<double, kIn, 1>>; the Hessian of λᵀf uses the same
/// scalar nested once (forward over forward). With kIn and kOut known at compile time every
/// scalar lives on the stack and nothing allocates; with Eigen::Dynamic sizes each scalar carries
/// a heap vector (correct, but slow: use fixed sizes in solver hot paths). The nested scalar has
/// kIn² doubles, so keep kIn small (up to ~20) when asking for Hessians.
template <class Functor, int kIn, int kOut>
class AutoDiffFunction {
 public:
  using Input = Eigen::Matrix<double, kIn, 1>;
  using Output = Eigen::Matrix<double, kOut, 1>;
  using Jacobian = Eigen::Matrix<double, kOut, kIn>;
  using Hessian = Eigen::Matrix<double, kIn, kIn>;
  using Scalar1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, kIn, 1>>;
  using Scalar2 = Eigen::AutoDiffScalar<Eigen::Matrix<Scalar1, kIn, 1>>;

  /// Sizes must match kIn and kOut when those are fixed. Throws std::invalid_argument otherwise.
  explicit AutoDiffFunction(Functor functor, int input_size = kIn, int output_size = kOut)
      : functor_(std::move(functor)), input_size_(input_size), output_size_(output_size) {
    if (input_size < 0 || output_size < 0 || (kIn != Eigen::Dynamic && input_size != kIn) ||
        (kOut != Eigen::Dynamic && output_size != kOut)) {
      throw std::invalid_argument("AutoDiffFunction: sizes " + std::to_string(input_size) + " -> " +
                                  std::to_string(output_size) +
                                  " do not match the compile-time sizes");
    }
  }

  int input_size() const { return input_size_; }
  int output_size() const { return output_size_; }
  const Functor& functor() const { return functor_; }

  /// y = f(x) in double.
  void Value(int knot, const Input& x, Output& y) const {
    y.resize(output_size_);
    Call(knot, x, y);
  }

  /// y = f(x) and jacobian = ∂f/∂x (kOut × kIn).
  void ValueAndJacobian(int knot, const Input& x, Output& y, Jacobian& jacobian) const {
    Eigen::Matrix<Scalar1, kIn, 1> ax(input_size_);
    for (int i = 0; i < input_size_; ++i) ax[i] = Scalar1(x[i], input_size_, i);
    Eigen::Matrix<Scalar1, kOut, 1> ay(output_size_);
    Call(knot, ax, ay);
    y.resize(output_size_);
    jacobian.resize(output_size_, input_size_);
    for (int r = 0; r < output_size_; ++r) {
      y[r] = ay[r].value();
      // An output that does not depend on x has an empty derivative vector.
      if (ay[r].derivatives().size() == 0) {
        jacobian.row(r).setZero();
      } else {
        jacobian.row(r) = ay[r].derivatives().transpose();
      }
    }
  }

  /// hessian = Σ_r λ_r ∇²f_r(x) (kIn × kIn, symmetric).
  void LagrangianHessian(int knot, const Input& x, const Output& lambda, Hessian& hessian) const {
    const int n = input_size_;
    Eigen::Matrix<Scalar2, kIn, 1> ax(n);
    const Eigen::Matrix<double, kIn, 1> zero = Eigen::Matrix<double, kIn, 1>::Zero(n);
    for (int i = 0; i < n; ++i) {
      ax[i].value() = Scalar1(x[i], n, i);
      ax[i].derivatives().resize(n);
      for (int j = 0; j < n; ++j) ax[i].derivatives()[j] = Scalar1(i == j ? 1.0 : 0.0, zero);
    }
    Eigen::Matrix<Scalar2, kOut, 1> ay(output_size_);
    Call(knot, ax, ay);
    hessian.resize(n, n);
    hessian.setZero();
    for (int r = 0; r < output_size_; ++r) {
      if (lambda[r] == 0.0 || ay[r].derivatives().size() == 0) continue;
      for (int i = 0; i < n; ++i) {
        const auto& second = ay[r].derivatives()[i].derivatives();
        if (second.size() == 0) continue;
        hessian.row(i) += lambda[r] * second.transpose();
      }
    }
  }

 private:
  template <class T>
  void Call(int knot, const Eigen::Matrix<T, kIn, 1>& x, Eigen::Matrix<T, kOut, 1>& y) const {
    if constexpr (requires { functor_(knot, x, y); }) {
      functor_(knot, x, y);
    } else {
      functor_(x, y);
    }
  }

  Functor functor_;
  int input_size_;
  int output_size_;
};

}  // namespace caper::opt
