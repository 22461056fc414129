#include "intervote/thread_clock.hpp"

#include <algorithm>
#include <array>
#include <ctime>

#include "intervote/error.hpp"

namespace intervote {

std::int64_t thread_cpu_ns() {
  timespec t{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t) != 0)
    throw Error("the thread CPU clock (CLOCK_THREAD_CPUTIME_ID) is not available");
  return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec;
}

std::int64_t thread_clock_cost_ns() {
  static const std::int64_t cost = [] {
    std::array<std::int64_t, 201> d{};
    for (std::int64_t& x : d) {
      const std::int64_t a = thread_cpu_ns();
      x = thread_cpu_ns() - a;
    }
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
  }();
  return cost;
}

double thread_cpu_us(std::int64_t start_ns, std::int64_t end_ns) {
  return static_cast<double>(
             std::max<std::int64_t>(end_ns - start_ns - thread_clock_cost_ns(), 0)) /
         1000;
}

}  // namespace intervote
