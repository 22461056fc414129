#include "intervote/thread_clock.hpp"

#include <ctime>

#include "intervote/error.hpp"

namespace intervote {

std::int64_t thread_cpu_ns() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0)
    throw Error("the thread CPU clock (CLOCK_THREAD_CPUTIME_ID) is not available");
  return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

}  // namespace intervote
