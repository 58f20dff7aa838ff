#include "optimization/nlp/nlopt_solver.h"

#include <gtest/gtest.h>

#include "test/optimization/nlp/test_problems.h"

namespace caper::opt {
namespace {

SolverOptions Tight() {
  SolverOptions options;
  options.tolerance = 1e-12;
  options.constraint_tolerance = 1e-7;
  return options;
}

TEST(NloptSolverTest, Hs071Slsqp) {
  Program program;
  testing::BuildHs071(program);
  const SolverResult result = NloptSolver().Solve(program, Tight());
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_NEAR(result.objective, testing::kHs071Objective, 1e-6);
  EXPECT_TRUE(result.x.isApprox(Eigen::VectorXd(testing::Hs071Solution()), 1e-5))
      << result.x.transpose();
  EXPECT_GT(result.iterations, 0);
  EXPECT_EQ(result.backend_status.rfind("NLopt ", 0), 0u) << result.backend_status;
  EXPECT_EQ(result.constraint_multipliers.size(), 0);
}

TEST(NloptSolverTest, RosenbrockOnDiskSlsqp) {
  Program program;
  testing::BuildRosenbrockDisk(program);
  const SolverResult result = NloptSolver().Solve(program, Tight());
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_NEAR(result.x[0], testing::RosenbrockDiskSolution()[0], 1e-5);
  EXPECT_NEAR(result.x[1], testing::RosenbrockDiskSolution()[1], 1e-5);
  EXPECT_NEAR(result.objective, testing::kRosenbrockDiskObjective, 1e-7);
}

TEST(NloptSolverTest, RosenbrockOnDiskMma) {
  Program program;
  testing::BuildRosenbrockDisk(program);
  SolverOptions options = Tight();
  options.tolerance = 1e-10;
  options.max_iterations = 20000;
  const SolverResult result = NloptSolver(nlopt::LD_MMA).Solve(program, options);
  ASSERT_TRUE(result.success) << result.backend_status;
  EXPECT_NEAR(result.x[0], testing::RosenbrockDiskSolution()[0], 1e-4);
  EXPECT_NEAR(result.x[1], testing::RosenbrockDiskSolution()[1], 1e-4);
}

TEST(NloptSolverTest, InfeasibleProblemIsReported) {
  Program program;
  testing::BuildRosenbrockDisk(program, /*infeasible=*/true);
  const SolverResult result = NloptSolver().Solve(program, Tight());
  EXPECT_FALSE(result.success);
  EXPECT_NE(result.status, SolverStatus::kSolved) << result.backend_status;
  EXPECT_GT(result.max_constraint_violation, 0.1);
}

TEST(NloptSolverTest, RejectsUnknownOptionsAndAlgorithms) {
  Program program;
  testing::BuildHs071(program);
  SolverOptions options = Tight();
  options.double_options["no_such_option"] = 1.0;
  try {
    NloptSolver().Solve(program, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "NloptSolver: unknown double option 'no_such_option'");
  }
  EXPECT_THROW(NloptSolver(nlopt::LN_COBYLA), std::invalid_argument);
  // MMA cannot take HS071's equality constraint.
  EXPECT_THROW(NloptSolver(nlopt::LD_MMA).Solve(program, Tight()), std::invalid_argument);
}

TEST(NloptSolverTest, EvaluationLimitIsReported) {
  Program program;
  testing::BuildHs071(program);
  SolverOptions options = Tight();
  options.max_iterations = 3;
  const SolverResult result = NloptSolver().Solve(program, options);
  EXPECT_EQ(result.status, SolverStatus::kMaxIterations) << result.backend_status;
  EXPECT_FALSE(result.success);
}

}  // namespace
}  // namespace caper::opt
