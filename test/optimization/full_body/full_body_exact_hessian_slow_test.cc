#include <cstdio>

#include <gtest/gtest.h>

#include "optimization/full_body/solve_full_body.h"
#include "test/optimization/full_body/full_body_test_references.h"

namespace caper::opt {
namespace {

using testing::A1Model;
using testing::HopReference;
using testing::HopTask;

// FullBodyOptions::exact_hessian end to end: the reduced hop of full_body_solve_test.cc (dt 20
// ms, 16 intervals) with Ipopt on the exact Hessian solves, satisfies (4) and the integration
// to 1e-6, and reaches the objective of the L-BFGS solve (the same local optimum, 0.1 %). A slow
// test: the Hessians make it several seconds (benchmarks/RESULTS.md, "Exact Hessian").
TEST(FullBodyExactHessianTest, VerticalHopSolvesToTheLimitedMemoryOptimum) {
  const multibody::Model model = A1Model();
  const JumpTask task = HopTask(3);
  FullBodyOptions options;
  options.dt = 0.02;
  options.final_com_tolerance = -1.0;  // as in full_body_solve_test.cc
  const FullBodyReference reference = HopReference(model, 0.16, 0.16);
  const FullBodyResult lbfgs = SolveFullBody(model, task, reference, options);
  options.exact_hessian = true;
  options.base_dynamics = FullBodyBaseDynamics::kNewtonEuler;  // no Hessian of the momentum rows
  const FullBodyResult exact = SolveFullBody(model, task, reference, options);
  ASSERT_TRUE(lbfgs.ok()) << lbfgs.solver.backend_status;
  ASSERT_TRUE(exact.ok()) << ToString(exact.solver.status) << " " << exact.solver.backend_status
                          << " viol " << exact.solver.max_constraint_violation;
  EXPECT_LE(exact.solver.max_constraint_violation, 1e-6);
  EXPECT_LE(exact.max_dynamics_residual, 1e-6);
  EXPECT_GT(exact.evaluation.hessian_calls, 0);
  EXPECT_EQ(lbfgs.evaluation.hessian_calls, 0);
  EXPECT_NEAR(exact.solver.objective, lbfgs.solver.objective, 1e-3 * lbfgs.solver.objective);
  std::printf("hop: L-BFGS %d it. %.2f s, exact %d it. %.2f s (Hessians %.2f s)\n",
              lbfgs.solver.iterations, lbfgs.solver.wall_time_s, exact.solver.iterations,
              exact.solver.wall_time_s, exact.evaluation.hessian_s);
}

}  // namespace
}  // namespace caper::opt
