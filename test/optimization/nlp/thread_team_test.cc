#include "optimization/nlp/thread_team.h"

#include <array>
#include <atomic>
#include <chrono>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace caper::opt {
namespace {

TEST(ThreadTeamTest, CallsEveryIndexOnceWithAThreadOfTheTeam) {
  for (int threads = 1; threads <= 4; ++threads) {
    ThreadTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    for (const int n : {0, 1, 2, 7, 100}) {
      std::array<std::atomic<int>, 100> calls{};
      std::atomic<int> bad_thread{0};
      team.ForEach(n, [&](int i, int thread) {
        ++calls[static_cast<size_t>(i)];
        if (thread < 0 || thread >= threads) ++bad_thread;
      });
      for (int i = 0; i < 100; ++i) {
        EXPECT_EQ(calls[static_cast<size_t>(i)].load(), i < n ? 1 : 0)
            << threads << " threads, n " << n << ", index " << i;
      }
      EXPECT_EQ(bad_thread.load(), 0);
    }
  }
}

// Each of two tasks waits (up to 5 s) for the other to start: only a team that runs them at the
// same time sees both arrive.
TEST(ThreadTeamTest, RunsTasksAtTheSameTime) {
  ThreadTeam team(2);
  std::atomic<int> arrived{0};
  std::array<bool, 2> saw_both{};
  std::array<int, 2> ran_on{-1, -1};
  team.ForEach(2, [&](int i, int thread) {
    ++arrived;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (arrived.load() < 2 && std::chrono::steady_clock::now() < deadline) {
    }
    saw_both[static_cast<size_t>(i)] = arrived.load() == 2;
    ran_on[static_cast<size_t>(i)] = thread;
  });
  EXPECT_TRUE(saw_both[0]);
  EXPECT_TRUE(saw_both[1]);
  EXPECT_NE(ran_on[0], ran_on[1]);
}

TEST(ThreadTeamTest, RethrowsATasksExceptionAfterTheRestAndStaysUsable) {
  for (const int threads : {1, 3}) {
    ThreadTeam team(threads);
    std::atomic<int> calls{0};
    EXPECT_THAT(
        [&] {
          team.ForEach(10, [&](int i, int) {
            ++calls;
            if (i == 3) throw std::runtime_error("task 3 failed");
          });
        },
        ::testing::ThrowsMessage<std::runtime_error>(::testing::StrEq("task 3 failed")));
    EXPECT_EQ(calls.load(), 10) << threads << " threads";
    std::atomic<long> sum{0};
    for (int loop = 0; loop < 200; ++loop) {
      team.ForEach(5, [&](int i, int) { sum += i; });
    }
    EXPECT_EQ(sum.load(), 200L * (0 + 1 + 2 + 3 + 4)) << threads << " threads";
  }
}

TEST(ThreadTeamTest, RejectsFewerThanOneThread) {
  EXPECT_THAT([] { ThreadTeam team(0); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  ::testing::StrEq("ThreadTeam: threads must be >= 1, got 0")));
}

}  // namespace
}  // namespace caper::opt
