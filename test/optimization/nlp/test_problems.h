#pragma once

// Small NLPs with known optima, shared by the NLP tests.

#include <memory>

#include <Eigen/Core>

#include "optimization/nlp/constraint_set.h"
#include "optimization/nlp/cost_term.h"
#include "optimization/nlp/infinity.h"
#include "optimization/nlp/knot_constraint_set.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/program.h"

namespace caper::opt::testing {

// Hock-Schittkowski 71: min x0 x3 (x0 + x1 + x2) + x2
//   s.t. x0 x1 x2 x3 >= 25, Σ xi² = 40, 1 <= x <= 5; start (1, 5, 5, 1).
inline constexpr double kHs071Objective = 17.0140173;
inline Eigen::Vector4d Hs071Solution() { return {1.0, 4.74299963, 3.82114998, 1.37940829}; }

// Hand-written derivatives. `wrong_jacobian` corrupts one entry, for the checker's test.
class Hs071Constraints final : public ConstraintSet {
 public:
  explicit Hs071Constraints(bool wrong_jacobian = false)
      : ConstraintSet("hs071_constraints", 2, {"x"}), wrong_(wrong_jacobian) {
    SetBounds(Eigen::Vector2d(25.0, 40.0), Eigen::Vector2d(kInf, 40.0));
  }
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x.squaredNorm();
  }
  SparsityPattern JacobianPattern() const override {
    SparsityPattern p;
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 4; ++c) p.push_back({r, c});
    }
    return p;
  }
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> v) const override {
    v[0] = x[1] * x[2] * x[3];
    v[1] = x[0] * x[2] * x[3];
    v[2] = x[0] * x[1] * x[3];
    v[3] = x[0] * x[1] * x[2];
    for (int c = 0; c < 4; ++c) v[4 + c] = 2.0 * x[c];
    if (wrong_) v[5] *= 1.01;
  }
  bool HasHessian() const override { return true; }
  SparsityPattern HessianPattern() const override {
    SparsityPattern p;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c <= r; ++c) p.push_back({r, c});
    }
    return p;
  }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> v) const override {
    int k = 0;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c <= r; ++c) {
        double product = 1.0;  // ∂²(x0x1x2x3)/∂xr∂xc: product of the other two
        for (int i = 0; i < 4; ++i) {
          if (i != r && i != c) product *= x[i];
        }
        v[k++] = (r == c ? 0.0 : lambda[0] * product) + (r == c ? 2.0 * lambda[1] : 0.0);
      }
    }
  }

 private:
  bool wrong_;
};

class Hs071Cost final : public CostTerm {
 public:
  Hs071Cost() : CostTerm("hs071_cost", {"x"}) {}
  double Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x) const override {
    return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
  void EvaluateGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
    g[1] = x[0] * x[3];
    g[2] = x[0] * x[3] + 1.0;
    g[3] = x[0] * (x[0] + x[1] + x[2]);
  }
  bool HasHessian() const override { return true; }
  SparsityPattern HessianPattern() const override {
    return {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}};
  }
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x, double s,
                       Eigen::Ref<Eigen::VectorXd> v) const override {
    v[0] = s * 2.0 * x[3];
    v[1] = s * x[3];
    v[2] = s * x[3];
    v[3] = s * (2.0 * x[0] + x[1] + x[2]);
    v[4] = s * x[0];
    v[5] = s * x[0];
  }
};

inline void AddHs071Variables(Program& program) {
  program.AddVariableSet(VariableSet("x", Eigen::Vector4d::Constant(1.0),
                                     Eigen::Vector4d::Constant(5.0),
                                     Eigen::Vector4d(1.0, 5.0, 5.0, 1.0)));
}

inline void BuildHs071(Program& program, bool wrong_jacobian = false) {
  AddHs071Variables(program);
  program.AddConstraintSet(std::make_unique<Hs071Constraints>(wrong_jacobian));
  program.AddCostTerm(std::make_unique<Hs071Cost>());
}

// The same problem written once as templated functions (AutoDiff derivatives).
struct Hs071ConstraintFunction {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 2, 1>& g) const {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
};
struct Hs071CostFunction {
  template <class T>
  void operator()(const Eigen::Matrix<T, 4, 1>& x, Eigen::Matrix<T, 1, 1>& f) const {
    f[0] = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
};

inline void BuildHs071AutoDiff(Program& program, bool exact_hessian = true) {
  AddHs071Variables(program);
  Eigen::MatrixXi inputs(4, 1);
  inputs << 0, 1, 2, 3;
  auto& g = program.AddConstraintSet(MakeKnotConstraintSet(
      "hs071_constraints", {"x"}, inputs, Hs071ConstraintFunction{}, exact_hessian));
  g.SetBounds(Eigen::Vector2d(25.0, 40.0), Eigen::Vector2d(kInf, 40.0));
  program.AddCostTerm(std::make_unique<KnotCostTerm<Hs071CostFunction, 4>>(
      "hs071_cost", std::vector<std::string>{"x"}, inputs, Hs071CostFunction{}, exact_hessian));
}

// Rosenbrock on the unit disk: min (1 - x)² + 100 (y - x²)²  s.t.  x² + y² <= 1.
inline Eigen::Vector2d RosenbrockDiskSolution() { return {0.7864151541, 0.6176983125}; }
inline constexpr double kRosenbrockDiskObjective = 0.04567480869;

struct RosenbrockFunction {
  template <class T>
  void operator()(const Eigen::Matrix<T, 2, 1>& v, Eigen::Matrix<T, 1, 1>& f) const {
    const T a = T(1.0) - v[0];
    const T b = v[1] - v[0] * v[0];
    f[0] = a * a + T(100.0) * b * b;
  }
};
struct DiskFunction {
  template <class T>
  void operator()(const Eigen::Matrix<T, 2, 1>& v, Eigen::Matrix<T, 1, 1>& g) const {
    g[0] = v[0] * v[0] + v[1] * v[1];
  }
};

struct LineFunction {
  template <class T>
  void operator()(const Eigen::Matrix<T, 2, 1>& v, Eigen::Matrix<T, 1, 1>& g) const {
    g[0] = v[0] + v[1];
  }
};

// With `infeasible`, also x + y >= 3, which no point of the unit disk satisfies.
inline void BuildRosenbrockDisk(Program& program, bool infeasible = false) {
  program.AddVariableSet(VariableSet("xy", 2));
  Eigen::MatrixXi inputs(2, 1);
  inputs << 0, 1;
  auto& disk = program.AddConstraintSet(std::make_unique<KnotConstraintSet<DiskFunction, 2, 1>>(
      "disk", std::vector<std::string>{"xy"}, inputs, DiskFunction{}));
  disk.SetBounds(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, 1.0));
  if (infeasible) {
    auto& line = program.AddConstraintSet(std::make_unique<KnotConstraintSet<LineFunction, 2, 1>>(
        "line", std::vector<std::string>{"xy"}, inputs, LineFunction{}));
    line.SetBounds(Eigen::VectorXd::Constant(1, 3.0), Eigen::VectorXd::Constant(1, kInf));
  }
  program.AddCostTerm(std::make_unique<KnotCostTerm<RosenbrockFunction, 2>>(
      "rosenbrock", std::vector<std::string>{"xy"}, inputs, RosenbrockFunction{}));
}

}  // namespace caper::opt::testing
