#include "optimization/nlp/ipopt_solver.h"

#include <gtest/gtest.h>

#include "optimization/nlp/derivative_checker.h"
#include "test/optimization/nlp/test_problems.h"

namespace caper::opt {
namespace {

using testing::BuildHs071;
using testing::BuildHs071AutoDiff;
using testing::BuildRosenbrockDisk;

SolverOptions Quiet() {
  SolverOptions options;
  options.tolerance = 1e-9;
  return options;
}

void ExpectHs071(const SolverResult& result) {
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_EQ(result.status, SolverStatus::kSolved);
  EXPECT_NEAR(result.objective, testing::kHs071Objective, 1e-6);
  EXPECT_TRUE(result.x.isApprox(Eigen::VectorXd(testing::Hs071Solution()), 1e-6))
      << result.x.transpose();
  // Ipopt relaxes bounds by bound_relax_factor (1e-8) by default.
  EXPECT_LE(result.max_constraint_violation, 1e-7);
  EXPECT_GT(result.iterations, 0);
  EXPECT_GE(result.wall_time_s, 0.0);
}

TEST(IpoptSolverTest, Hs071ExactHessian) {
  Program program;
  BuildHs071(program);
  IpoptSolver solver;
  const SolverResult result = solver.Solve(program, Quiet());
  ExpectHs071(result);
  EXPECT_EQ(result.backend_status, "Ipopt: Solve_Succeeded");
  // Stationarity with Ipopt's sign convention: ∇f + Jᵀλ - z_L + z_U = 0.
  Eigen::VectorXd gradient(4);
  program.EvaluateCostGradient(result.x, gradient);
  Eigen::VectorXd values(static_cast<Eigen::Index>(program.jacobian_pattern().size()));
  program.EvaluateJacobian(result.x, values);
  Eigen::VectorXd residual =
      gradient - result.lower_bound_multipliers + result.upper_bound_multipliers;
  for (size_t k = 0; k < program.jacobian_pattern().size(); ++k) {
    const Nonzero& nz = program.jacobian_pattern()[k];
    residual[nz.col] +=
        values[static_cast<Eigen::Index>(k)] * result.constraint_multipliers[nz.row];
  }
  EXPECT_LT(residual.lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(IpoptSolverTest, Hs071LimitedMemory) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.hessian = HessianMode::kLimitedMemory;
  ExpectHs071(IpoptSolver().Solve(program, options));
}

TEST(IpoptSolverTest, Hs071AutoDiffBlocksMatchHandWritten) {
  Program program;
  BuildHs071AutoDiff(program);
  ASSERT_NO_THROW(program.Build());
  EXPECT_TRUE(program.HasExactHessian());
  const DerivativeCheckReport report =
      DerivativeChecker().Check(program, Eigen::Vector4d(1.3, 4.1, 3.7, 1.9));
  EXPECT_TRUE(report.Passed(1e-6)) << report.ToString();
  ExpectHs071(IpoptSolver().Solve(program, Quiet()));
}

TEST(IpoptSolverTest, AutoDiffWithoutHessianUsesLimitedMemory) {
  Program program;
  BuildHs071AutoDiff(program, /*exact_hessian=*/false);
  program.Build();
  EXPECT_FALSE(program.HasExactHessian());
  ExpectHs071(IpoptSolver().Solve(program, Quiet()));
  SolverOptions exact = Quiet();
  exact.hessian = HessianMode::kExact;
  EXPECT_THROW(IpoptSolver().Solve(program, exact), std::invalid_argument);
}

TEST(IpoptSolverTest, RosenbrockOnDisk) {
  for (HessianMode mode : {HessianMode::kExact, HessianMode::kLimitedMemory}) {
    Program program;
    BuildRosenbrockDisk(program);
    SolverOptions options = Quiet();
    options.hessian = mode;
    const SolverResult result = IpoptSolver().Solve(program, options);
    ASSERT_TRUE(result.success) << result.backend_status;
    EXPECT_NEAR(result.x[0], testing::RosenbrockDiskSolution()[0], 1e-6);
    EXPECT_NEAR(result.x[1], testing::RosenbrockDiskSolution()[1], 1e-6);
    EXPECT_NEAR(result.objective, testing::kRosenbrockDiskObjective, 1e-8);
    EXPECT_NEAR(result.x.squaredNorm(), 1.0, 1e-8);  // the disk constraint is active
  }
}

TEST(IpoptSolverTest, InfeasibleProblemIsReported) {
  Program program;
  BuildRosenbrockDisk(program, /*infeasible=*/true);
  const SolverResult result = IpoptSolver().Solve(program, Quiet());
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.status, SolverStatus::kInfeasible) << result.backend_status;
  EXPECT_EQ(result.backend_status, "Ipopt: Infeasible_Problem_Detected");
  EXPECT_GT(result.max_constraint_violation, 0.1);
}

TEST(IpoptSolverTest, WarmStartFromSolutionConvergesQuickly) {
  Program program;
  BuildHs071(program);
  const SolverResult cold = IpoptSolver().Solve(program, Quiet());
  ASSERT_TRUE(cold.success);
  SolverOptions options = Quiet();
  options.warm_start = &cold;
  const SolverResult warm = IpoptSolver().Solve(program, options);
  ExpectHs071(warm);
  EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(IpoptSolverTest, IterationCallbackSeesProgressAndCanStop) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  int calls = 0;
  options.iteration_callback = [&](const IterationInfo& info) {
    EXPECT_EQ(info.iteration, calls);
    ++calls;
    return info.iteration < 3;
  };
  const SolverResult result = IpoptSolver().Solve(program, options);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(result.status, SolverStatus::kUserStop);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.x.size(), 4);
}

TEST(IpoptSolverTest, OptionsArePassedThrough) {
  Program program;
  BuildHs071(program);
  SolverOptions options = Quiet();
  options.int_options["max_iter"] = 2;
  const SolverResult result = IpoptSolver().Solve(program, options);
  EXPECT_EQ(result.status, SolverStatus::kMaxIterations);
  EXPECT_EQ(result.iterations, 2);

  SolverOptions bad = Quiet();
  bad.string_options["no_such_option"] = "yes";
  try {
    IpoptSolver().Solve(program, bad);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "IpoptSolver: option 'no_such_option' rejected value 'yes'");
  }
}

TEST(IpoptSolverTest, WarmStartOfWrongSizeThrows) {
  Program program;
  BuildHs071(program);
  SolverResult wrong;
  wrong.x = Eigen::VectorXd::Zero(3);
  SolverOptions options = Quiet();
  options.warm_start = &wrong;
  EXPECT_THROW(IpoptSolver().Solve(program, options), std::invalid_argument);
}

}  // namespace
}  // namespace caper::opt
