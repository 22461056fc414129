#pragma once

#include <cstddef>

namespace intervote::cli {

// The program's heap in live bytes, counted by its replaced operator new / delete (heap_meter.cpp)
// once enable() is called, on the calling thread: the growth sweep's peak memory per case. Bytes
// are malloc_usable_size's (what the allocator hands out, a deterministic function of the
// request), so the figure is exact, and the same on every run when the allocations are (CGAL's
// are not quite: docs/benchmarks.md); allocations that bypass operator new (C libraries'
// malloc: NLopt) are not seen.
void enable_heap_meter();
// The high-water mark restarts at the live bytes.
void mark_heap();
// The highest live bytes since mark_heap(), less the live bytes at that mark.
std::size_t heap_peak();

}  // namespace intervote::cli
