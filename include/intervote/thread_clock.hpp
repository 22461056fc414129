#pragma once

#include <cstdint>

namespace intervote {

// The CPU time this thread has run, in nanoseconds (POSIX's thread CPU clock): what a decision
// cost, not what the shared machine did meanwhile. Throws Error when the clock is unavailable.
std::int64_t thread_cpu_ns();

}  // namespace intervote
