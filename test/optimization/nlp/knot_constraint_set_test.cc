#include "optimization/nlp/knot_constraint_set.h"

#include <cmath>

#include <gtest/gtest.h>

#include "optimization/nlp/derivative_checker.h"
#include "optimization/nlp/ipopt_solver.h"
#include "optimization/nlp/knot_cost_term.h"
#include "optimization/nlp/program.h"

namespace caper::opt {
namespace {

// A pendulum-like defect between consecutive knots, with per-knot data (the time step):
//   [θ_{k+1} - θ_k - h_k ω_k,  ω_{k+1} - ω_k + h_k sin θ_k]
struct Defect {
  static constexpr int kInputSize = 4;
  static constexpr int kOutputSize = 2;
  std::vector<double> step;
  template <class T>
  void operator()(int knot, const Eigen::Matrix<T, 4, 1>& v, Eigen::Matrix<T, 2, 1>& out) const {
    using std::sin;
    const T h(step[knot]);
    out[0] = v[2] - v[0] - h * v[1];
    out[1] = v[3] - v[1] + h * sin(v[0]);
  }
};

TEST(AutoDiffFunctionTest, JacobianAndHessianAreExact) {
  const AutoDiffFunction<Defect, 4, 2> f(Defect{{0.1}});
  const Eigen::Vector4d x(0.3, -0.2, 0.5, 0.1);
  Eigen::Vector2d y;
  Eigen::Matrix<double, 2, 4> jacobian;
  f.ValueAndJacobian(0, x, y, jacobian);
  EXPECT_NEAR(y[0], 0.5 - 0.3 + 0.1 * 0.2, 1e-15);
  EXPECT_NEAR(y[1], 0.1 + 0.2 + 0.1 * std::sin(0.3), 1e-15);
  Eigen::Matrix<double, 2, 4> expected;
  expected << -1, -0.1, 1, 0, 0.1 * std::cos(0.3), -1, 0, 1;
  EXPECT_TRUE(jacobian.isApprox(expected, 1e-14));
  Eigen::Matrix4d hessian;
  f.LagrangianHessian(0, x, Eigen::Vector2d(2.0, 3.0), hessian);
  Eigen::Matrix4d expected_hessian = Eigen::Matrix4d::Zero();
  expected_hessian(0, 0) = -3.0 * 0.1 * std::sin(0.3);
  EXPECT_TRUE(hessian.isApprox(expected_hessian, 1e-14)) << hessian;
}

void BuildChain(Program& program, int knots) {
  program.AddVariableSet(VariableSet("theta", knots + 1));
  program.AddVariableSet(VariableSet("omega", knots + 1));
  // x_local = [theta (K+1), omega (K+1)]
  Eigen::MatrixXi inputs(4, knots);
  for (int k = 0; k < knots; ++k) {
    inputs.col(k) << k, knots + 1 + k, k + 1, knots + 2 + k;
  }
  program.AddConstraintSet(MakeKnotConstraintSet("defects", {"theta", "omega"}, inputs,
                                                 Defect{std::vector<double>(knots, 0.05)}));
}

TEST(KnotConstraintSetTest, ScattersIntoGlobalPatternAndPassesChecker) {
  Program program;
  program.AddVariableSet(VariableSet("theta", 6));
  program.AddVariableSet(VariableSet("omega", 6));
  Eigen::MatrixXi inputs(4, 5);
  for (int k = 0; k < 5; ++k) inputs.col(k) << k, 6 + k, k + 1, 7 + k;
  auto& defects = program.AddConstraintSet(MakeKnotConstraintSet(
      "defects", {"theta", "omega"}, inputs, Defect{{0.1, 0.2, 0.3, 0.4, 0.5}}));
  EXPECT_EQ(defects.size(), 10);
  EXPECT_EQ(defects.num_knots(), 5);
  program.Build();
  EXPECT_EQ(program.jacobian_pattern().size(), 5u * 2 * 4);
  EXPECT_EQ(program.hessian_pattern().size(), 5u * 10);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(12, -1.0, 2.0);
  const DerivativeCheckReport report = DerivativeChecker().Check(program, x);
  EXPECT_TRUE(report.Passed(1e-7)) << report.ToString();
}

TEST(KnotConstraintSetTest, RejectsRepeatedIndexInAKnot) {
  Eigen::MatrixXi inputs(4, 1);
  inputs << 0, 1, 1, 2;
  try {
    MakeKnotConstraintSet("bad", {"x"}, inputs, Defect{{0.1}});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "constraint set 'bad': knot 0 reads index 1 twice");
  }
}

// A swing-up-like boundary value problem solved with the exact AutoDiff Hessian.
struct Effort {
  template <class T>
  void operator()(const Eigen::Matrix<T, 1, 1>& omega, Eigen::Matrix<T, 1, 1>& f) const {
    f[0] = omega[0] * omega[0];
  }
};

TEST(KnotConstraintSetTest, ChainSolvesWithExactHessian) {
  const int knots = 40;
  Program program;
  BuildChain(program, knots);
  program.variable_set("theta").SetBounds(0, 0.0, 0.0);
  program.variable_set("theta").SetBounds(knots, 1.0, 1.0);
  Eigen::MatrixXi inputs(1, knots + 1);
  for (int k = 0; k <= knots; ++k) inputs(0, k) = k;
  program.AddCostTerm(std::make_unique<KnotCostTerm<Effort, 1>>(
      "effort", std::vector<std::string>{"omega"}, inputs, Effort{}));
  program.Build();
  ASSERT_TRUE(program.HasExactHessian());
  SolverOptions options;
  const SolverResult result = IpoptSolver().Solve(program, options);
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_LT(result.max_constraint_violation, 1e-8);
  EXPECT_NEAR(result.x[knots], 1.0, 1e-12);
}

}  // namespace
}  // namespace caper::opt
