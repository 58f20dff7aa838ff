#include "optimization/qp/dense_qp_solver.h"

#include <random>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include "test/optimization/qp/qp_test_utils.h"

namespace caper::opt {
namespace {

using testing::ExpectKkt;

TEST(DenseQpSolverTest, UnconstrainedMinimum) {
  DenseQp qp;
  qp.Resize(3, 0, 0);
  qp.hessian << 4, 1, 0, 1, 3, 0.5, 0, 0.5, 2;
  qp.gradient << 1, -2, 3;
  DenseQpSolver solver(3, 0, 0);
  DenseQpSolution solution;
  ASSERT_EQ(solver.Solve(qp, solution), QpStatus::kOptimal);
  const Eigen::Vector3d expected = -qp.hessian.ldlt().solve(qp.gradient);
  EXPECT_TRUE(solution.x.isApprox(expected, 1e-12));
  EXPECT_EQ(solution.iterations, 0);
  EXPECT_EQ(solution.num_active, 0);
}

// The example of R's quadprog documentation (minimize -(0,5,0)ᵀx + ½xᵀx s.t. Aᵀx >= b),
// written with A_in x <= b_in.
TEST(DenseQpSolverTest, ClassicThreeVariableExample) {
  DenseQp qp;
  qp.Resize(3, 0, 3);
  qp.hessian.setIdentity();
  qp.gradient << 0, -5, 0;
  qp.inequality_matrix << 4, 3, 0, -2, -1, 0, 0, 2, -1;
  qp.inequality_rhs << 8, -2, 0;
  DenseQpSolver solver(3, 0, 3);
  DenseQpSolution solution;
  ASSERT_EQ(solver.Solve(qp, solution), QpStatus::kOptimal);
  EXPECT_TRUE(solution.x.isApprox(Eigen::Vector3d(0.4761905, 1.0476190, 2.0952381), 1e-6))
      << solution.x.transpose();
  EXPECT_NEAR(solution.objective, -2.380952, 1e-6);
  ExpectKkt(qp, solution, 1e-10);
}

TEST(DenseQpSolverTest, BoundsAndEqualities) {
  // min ½‖x - (2, 2, 2)‖² s.t. x0 + x1 + x2 = 3, x <= (0.5, inf, inf)
  DenseQp qp;
  qp.Resize(3, 1, 0);
  qp.hessian.setIdentity();
  qp.gradient << -2, -2, -2;
  qp.equality_matrix << 1, 1, 1;
  qp.equality_rhs << 3;
  qp.upper << 0.5, kInf, kInf;
  DenseQpSolver solver(3, 1, 0);
  DenseQpSolution solution;
  ASSERT_EQ(solver.Solve(qp, solution), QpStatus::kOptimal);
  EXPECT_TRUE(solution.x.isApprox(Eigen::Vector3d(0.5, 1.25, 1.25), 1e-12));
  EXPECT_EQ(solution.num_active, 1);
  EXPECT_GT(solution.bound_multipliers[0], 0.0);
  ExpectKkt(qp, solution, 1e-10);
}

TEST(DenseQpSolverTest, InfeasibleProblemsAreReported) {
  DenseQpSolver solver(2, 2, 2);
  DenseQpSolution solution;
  DenseQp rows;  // x0 + x1 <= -1 and x0 + x1 >= 1
  rows.Resize(2, 0, 2);
  rows.hessian.setIdentity();
  rows.inequality_matrix << 1, 1, -1, -1;
  rows.inequality_rhs << -1, -1;
  EXPECT_EQ(solver.Solve(rows, solution), QpStatus::kInfeasible);
  EXPECT_EQ(solution.status, QpStatus::kInfeasible);
  EXPECT_STREQ(ToString(solution.status), "infeasible");

  DenseQp equalities;  // x0 = 1 and 2 x0 = 3
  equalities.Resize(2, 2, 0);
  equalities.hessian.setIdentity();
  equalities.equality_matrix << 1, 0, 2, 0;
  equalities.equality_rhs << 1, 3;
  EXPECT_EQ(solver.Solve(equalities, solution), QpStatus::kInfeasible);

  DenseQp mixed;  // x0 >= 2 (bound) and x0 + x1 <= 0 with x1 <= -0.5 ... and x1 >= 0
  mixed.Resize(2, 0, 1);
  mixed.hessian.setIdentity();
  mixed.inequality_matrix << 1, 1;
  mixed.inequality_rhs << 1;
  mixed.lower << 2, 0;
  EXPECT_EQ(solver.Solve(mixed, solution), QpStatus::kInfeasible);
}

TEST(DenseQpSolverTest, ConsistentDependentEqualitiesAreSkipped) {
  DenseQp qp;
  qp.Resize(2, 3, 0);
  qp.hessian.setIdentity();
  qp.gradient << -1, -1;
  qp.equality_matrix << 1, 0, 2, 0, 1, 0;
  qp.equality_rhs << 0.25, 0.5, 0.25;
  DenseQpSolver solver(2, 3, 0);
  DenseQpSolution solution;
  ASSERT_EQ(solver.Solve(qp, solution), QpStatus::kOptimal);
  EXPECT_TRUE(solution.x.isApprox(Eigen::Vector2d(0.25, 1.0), 1e-12));
  ExpectKkt(qp, solution, 1e-10);
}

TEST(DenseQpSolverTest, NonConvexAndRegularization) {
  DenseQp qp;
  qp.Resize(2, 0, 0);
  qp.hessian << 1, 0, 0, -1;
  DenseQpSolver solver(2, 0, 0);
  DenseQpSolution solution;
  EXPECT_EQ(solver.Solve(qp, solution), QpStatus::kNonConvex);

  // Semidefinite H with a bound that pins the flat direction.
  qp.hessian << 1, 0, 0, 0;
  qp.gradient << -1, 1;
  qp.lower << -kInf, -2;
  EXPECT_EQ(solver.Solve(qp, solution), QpStatus::kNonConvex);
  DenseQpSolver::Options options;
  options.regularization = 1e-9;
  solver.set_options(options);
  ASSERT_EQ(solver.Solve(qp, solution), QpStatus::kOptimal);
  EXPECT_NEAR(solution.x[0], 1.0, 1e-8);
  EXPECT_NEAR(solution.x[1], -2.0, 1e-8);
}

TEST(DenseQpSolverTest, SizeErrorsNameThePart) {
  DenseQpSolver solver(2, 0, 1);
  DenseQpSolution solution;
  DenseQp qp;
  qp.Resize(3, 0, 0);
  try {
    solver.Solve(qp, solution);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "DenseQpSolver: 3 variables exceed the maximum 2");
  }
  qp.Resize(2, 0, 1);
  qp.inequality_matrix.resize(1, 3);
  try {
    solver.Solve(qp, solution);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "DenseQpSolver: inequality_matrix is 1 x 3, expected 1 x 2");
  }
  qp.Resize(2, 0, 1);
  qp.lower << 1, 0;
  qp.upper << 0, 1;
  EXPECT_THROW(solver.Solve(qp, solution), std::invalid_argument);
}

TEST(DenseQpSolverTest, WarmStartGivesSameAnswerInFewerIterations) {
  std::mt19937 rng(7);
  testing::RandomQp problem = testing::MakeRandomQp(rng, 20, false);
  DenseQpSolver warm_solver(20, 10, 60);
  DenseQpSolution first;
  ASSERT_EQ(warm_solver.Solve(problem.qp, first), QpStatus::kOptimal);
  ASSERT_GT(first.iterations, 5);
  // A nearby problem (same active set): a controller's next tick.
  problem.qp.gradient += 1e-3 * Eigen::VectorXd::Ones(20);
  DenseQpSolution warm, cold;
  ASSERT_EQ(warm_solver.Solve(problem.qp, warm), QpStatus::kOptimal);
  DenseQpSolver cold_solver(20, 10, 60);
  ASSERT_EQ(cold_solver.Solve(problem.qp, cold), QpStatus::kOptimal);
  EXPECT_TRUE(warm.x.isApprox(cold.x, 1e-10));
  EXPECT_NEAR(warm.objective, cold.objective, 1e-10);
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_EQ(warm.iterations, 0);
  ExpectKkt(problem.qp, warm, 1e-8);

  // A different problem of the same size: the stale active set must not change the answer.
  std::mt19937 other(99);
  testing::RandomQp different = testing::MakeRandomQp(other, 20, false);
  ASSERT_EQ(different.qp.num_inequalities(), problem.qp.num_inequalities());
  DenseQpSolution stale;
  ASSERT_EQ(warm_solver.Solve(different.qp, stale), QpStatus::kOptimal);
  EXPECT_TRUE(stale.x.isApprox(different.solution, 1e-8));
  ExpectKkt(different.qp, stale, 1e-8);
}

TEST(DenseQpSolverTest, RandomProblemsMatchConstructedOptimum) {
  std::mt19937 rng(2024);
  DenseQpSolver solver(40, 10, 100);
  DenseQpSolution solution;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 5 + trial % 36;
    const testing::RandomQp problem = testing::MakeRandomQp(rng, n, trial % 3 == 0);
    solver.ResetWarmStart();
    ASSERT_EQ(solver.Solve(problem.qp, solution), QpStatus::kOptimal) << "trial " << trial;
    EXPECT_LT((solution.x - problem.solution).lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    ExpectKkt(problem.qp, solution, 1e-8);
  }
}

}  // namespace
}  // namespace caper::opt
