// Solve() must not allocate after construction. malloc is interposed for this test binary (a
// forwarding wrapper around glibc's allocator that counts while `counting` is set), which
// catches Eigen's allocations as well as operator new.

#include <atomic>
#include <cstddef>
#include <random>

#include <gtest/gtest.h>

#include "optimization/qp/dense_qp_solver.h"
#include "test/optimization/qp/qp_test_utils.h"
#include "test/support/allocation_counter.h"

namespace caper::opt {
namespace {

TEST(DenseQpAllocationTest, SolveDoesNotAllocate) {
  std::mt19937 rng(5);
  const testing::RandomQp a = testing::MakeRandomQp(rng, 12, false);
  const testing::RandomQp b = testing::MakeRandomQp(rng, 12, true);
  DenseQpSolver solver(12, 4, 40);
  DenseQpSolution solution;
  ASSERT_EQ(solver.Solve(a.qp, solution), QpStatus::kOptimal);  // sizes the solution once

  // The counter itself works.
  caper::test::g_counting_allocations = true;
  void* probe = malloc(16);
  caper::test::g_counting_allocations = false;
  free(probe);
  ASSERT_EQ(caper::test::g_allocations.load(), 1);

  caper::test::g_allocations = 0;
  caper::test::g_counting_allocations = true;
  const QpStatus warm = solver.Solve(a.qp, solution);
  solver.ResetWarmStart();
  const QpStatus cold = solver.Solve(a.qp, solution);
  caper::test::g_counting_allocations = false;
  EXPECT_EQ(warm, QpStatus::kOptimal);
  EXPECT_EQ(cold, QpStatus::kOptimal);
  EXPECT_EQ(caper::test::g_allocations.load(), 0);

  // A problem of other sizes resizes the solution, but the solver's workspace stays.
  DenseQpSolution other;
  ASSERT_EQ(solver.Solve(b.qp, other), QpStatus::kOptimal);
  caper::test::g_allocations = 0;
  caper::test::g_counting_allocations = true;
  solver.Solve(b.qp, other);
  caper::test::g_counting_allocations = false;
  EXPECT_EQ(caper::test::g_allocations.load(), 0);
}

}  // namespace
}  // namespace caper::opt
