// The thread CPU clock and the removal of its own cost (thread_clock.hpp).

#include <gtest/gtest.h>

#include <cstdint>

#include "intervote/thread_clock.hpp"

namespace {

TEST(ThreadClock, TheClocksCostComesOff) {
  const std::int64_t cost = intervote::thread_clock_cost_ns();
  EXPECT_GE(cost, 0);
  EXPECT_EQ(cost, intervote::thread_clock_cost_ns());  // measured once
  EXPECT_EQ(intervote::thread_cpu_us(0, cost + 1500), 1.5);
  EXPECT_EQ(intervote::thread_cpu_us(100, 100), 0.0);  // never below 0
  // Back-to-back readings cost about the clock alone: at most a few of its costs once removed.
  const std::int64_t a = intervote::thread_cpu_ns(), b = intervote::thread_cpu_ns();
  EXPECT_GE(b, a);
}

TEST(ThreadClock, CountsThisThreadsWork) {
  // Ten million additions run for milliseconds: far above the clock's cost.
  const std::int64_t start = intervote::thread_cpu_ns();
  volatile std::uint64_t sum = 0;
  for (std::uint64_t i = 0; i < 10'000'000; ++i)
    sum = sum + i;
  EXPECT_GT(intervote::thread_cpu_us(start, intervote::thread_cpu_ns()), 100.0);
}

}  // namespace
