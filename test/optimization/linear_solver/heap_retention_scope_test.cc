#include "optimization/linear_solver/heap_retention_scope.h"

#include <cstdlib>
#include <cstring>

#include <sys/resource.h>

#include <gtest/gtest.h>

namespace caper::opt {
namespace {

long MinorFaults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt;
}

// Page faults of allocating, writing and freeing 64 MiB, the second of two rounds: what a
// factorization pays after the one before freed the same amount.
long SecondRoundFaults() {
  constexpr size_t kBytes = size_t{64} << 20;
  long faults = 0;
  for (int round = 0; round < 2; ++round) {
    const long before = MinorFaults();
    char* block = static_cast<char*>(std::malloc(kBytes));
    if (block == nullptr) return -1;
    std::memset(block, 1, kBytes);
    asm volatile("" : : "r"(block) : "memory");  // the writes must happen
    std::free(block);
    faults = MinorFaults() - before;
  }
  return faults;
}

// The scope changes glibc's malloc; a sanitizer's allocator ignores it.
#if !defined(__GLIBC__) || defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define CAPER_HEAP_RETENTION_UNTESTABLE 1
#endif

TEST(HeapRetentionScopeTest, ASecondLargeBlockReusesThePagesOfTheFirst) {
#ifdef CAPER_HEAP_RETENTION_UNTESTABLE
  GTEST_SKIP() << "not glibc's malloc";
#endif
  ASSERT_EQ(HeapRetentionScope::active(), 0);
  const long unscoped = SecondRoundFaults();
  long scoped = 0;
  {
    HeapRetentionScope scope;
    scoped = SecondRoundFaults();
  }
  // 64 MiB is 16 384 pages of 4 KiB (32 huge pages): each round faults them in afresh, unless
  // the memory stays mapped.
  EXPECT_GE(unscoped, 32);
  EXPECT_LT(scoped, unscoped / 8) << "unscoped " << unscoped;
  EXPECT_GE(SecondRoundFaults(), 32) << "the defaults are not back after the scope";
}

TEST(HeapRetentionScopeTest, TheLastScopeToEndRestores) {
#ifdef CAPER_HEAP_RETENTION_UNTESTABLE
  GTEST_SKIP() << "not glibc's malloc";
#endif
  {
    HeapRetentionScope outer;
    {
      HeapRetentionScope inner;
      EXPECT_EQ(HeapRetentionScope::active(), 2);
    }
    EXPECT_EQ(HeapRetentionScope::active(), 1);
    EXPECT_LT(SecondRoundFaults(), 32);  // still retained: the outer scope is alive
  }
  EXPECT_EQ(HeapRetentionScope::active(), 0);
}

}  // namespace
}  // namespace caper::opt
