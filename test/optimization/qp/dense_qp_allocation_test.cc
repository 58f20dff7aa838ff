// Solve() must not allocate after construction. malloc is interposed for this test binary (a
// forwarding wrapper around glibc's allocator that counts while `counting` is set), which
// catches Eigen's allocations as well as operator new.

#include <atomic>
#include <cstddef>
#include <random>

#include <gtest/gtest.h>

#include "optimization/qp/dense_qp_solver.h"
#include "test/optimization/qp/qp_test_utils.h"

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1);
  return __libc_realloc(pointer, size);
}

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
  counting = true;
  void* probe = malloc(16);
  counting = false;
  free(probe);
  ASSERT_EQ(allocations.load(), 1);

  allocations = 0;
  counting = true;
  const QpStatus warm = solver.Solve(a.qp, solution);
  solver.ResetWarmStart();
  const QpStatus cold = solver.Solve(a.qp, solution);
  counting = false;
  EXPECT_EQ(warm, QpStatus::kOptimal);
  EXPECT_EQ(cold, QpStatus::kOptimal);
  EXPECT_EQ(allocations.load(), 0);

  // A problem of other sizes resizes the solution, but the solver's workspace stays.
  DenseQpSolution other;
  ASSERT_EQ(solver.Solve(b.qp, other), QpStatus::kOptimal);
  allocations = 0;
  counting = true;
  solver.Solve(b.qp, other);
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace caper::opt
