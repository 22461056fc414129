#pragma once

#include <cstdint>

namespace intervote {

// The CPU time this thread has run, in nanoseconds (POSIX's thread CPU clock): what a decision
// cost, not what the shared machine did meanwhile. Throws Error when the clock is unavailable.
std::int64_t thread_cpu_ns();

// What reading the clock itself costs between two readings: the median difference of 201
// back-to-back readings, measured once per process. It is not small: where the clock is a
// system call (no vDSO), about a microsecond, a third of a box decision.
std::int64_t thread_clock_cost_ns();

// The CPU time between two readings of thread_cpu_ns, in microseconds, less the clock's own cost
// (0 when the difference is below it: the decision cost less than the clock's jitter).
double thread_cpu_us(std::int64_t start_ns, std::int64_t end_ns);

}  // namespace intervote
