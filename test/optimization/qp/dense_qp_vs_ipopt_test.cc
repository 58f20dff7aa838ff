// The dense QP solver against Ipopt (an independent interior-point method) on random strictly
// convex QPs with many active constraints, degenerate ones, and an infeasible one.

#include <random>

#include <gtest/gtest.h>

#include "optimization/nlp/ipopt_solver.h"
#include "optimization/qp/dense_qp_solver.h"
#include "test/optimization/qp/qp_test_utils.h"

namespace caper::opt {
namespace {

SolverOptions QpOptions() {
  SolverOptions options;
  options.tolerance = 1e-11;
  // Exact bounds, and no early stop at Ipopt's loose "acceptable" level.
  options.double_options["bound_relax_factor"] = 0.0;
  options.double_options["acceptable_tol"] = 1e-11;
  // Not Mehrotra's predictor-corrector: a roundoff-level difference in the KKT solves (MUMPS
  // through the MA57 interface rather than Ipopt's own, on some CPUs) can take it on the
  // degenerate trial 25 to hundreds of iterations and a "solved" point 2.4e-4 from the optimum.
  // The monotone default solves all 50 on both paths in at most 19 iterations.
  options.string_options["jac_c_constant"] = "yes";
  options.string_options["jac_d_constant"] = "yes";
  options.string_options["hessian_constant"] = "yes";
  return options;
}

TEST(DenseQpVsIpoptTest, FiftyRandomQpsAgree) {
  std::mt19937 rng(12345);
  DenseQpSolver solver(40, 10, 100);
  DenseQpSolution solution;
  int total_active = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + (trial * 7) % 36;
    const bool degenerate = trial % 4 == 1;
    const testing::RandomQp problem = testing::MakeRandomQp(rng, n, degenerate);
    ASSERT_EQ(solver.Solve(problem.qp, solution), QpStatus::kOptimal) << "trial " << trial;
    total_active += solution.num_active;
    Program program;
    testing::BuildQpProgram(problem.qp, program);
    const SolverResult ipopt = IpoptSolver().Solve(program, QpOptions());
    ASSERT_EQ(ipopt.status, SolverStatus::kSolved)
        << "trial " << trial << ": " << ipopt.backend_status;
    EXPECT_LT((solution.x - ipopt.x).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
    EXPECT_NEAR(solution.objective, ipopt.objective, 1e-6 * (1.0 + std::abs(ipopt.objective)))
        << "trial " << trial;
    EXPECT_LT((solution.x - problem.solution).lpNorm<Eigen::Infinity>(), 1e-8) << "trial " << trial;
    testing::ExpectKkt(problem.qp, solution, 1e-8);
  }
  EXPECT_GT(total_active, 50 * 5);  // many active constraints on average
}

TEST(DenseQpVsIpoptTest, InfeasibleQpReportedByBoth) {
  // x in the unit box, and x0 + x1 + x2 >= 4.
  DenseQp qp;
  qp.Resize(3, 0, 1);
  qp.hessian.setIdentity();
  qp.inequality_matrix << -1, -1, -1;
  qp.inequality_rhs << -4;
  qp.lower.setZero();
  qp.upper.setOnes();
  DenseQpSolver solver(3, 0, 1);
  DenseQpSolution solution;
  EXPECT_EQ(solver.Solve(qp, solution), QpStatus::kInfeasible);
  Program program;
  testing::BuildQpProgram(qp, program);
  // Ipopt's defaults: its restoration phase reports the infeasibility.
  SolverOptions options;
  options.max_iterations = 500;
  const SolverResult ipopt = IpoptSolver().Solve(program, options);
  EXPECT_FALSE(ipopt.success);
  EXPECT_EQ(ipopt.status, SolverStatus::kInfeasible) << ipopt.backend_status;
}

}  // namespace
}  // namespace caper::opt
