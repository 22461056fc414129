// Heap allocations and deallocations, counted by replacing the global operator new/delete of a
// benchmark or test program.
// Include this header in exactly one translation unit of a program (the replacement operators
// are defined here, and a program may define them once). Over-aligned allocations (align_val_t)
// keep the library's operators and are not counted; intervote makes none.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace intervote::bench {
// Internal linkage, as the header is included once per program: no TLS wrapper calls.
namespace {

// Per thread, so no atomics: a lock-prefixed add per allocation would cost several ns, a
// noticeable share of a decision that allocates some 100-500 times. The benchmarks run on one
// thread.
thread_local std::uint64_t t_allocations = 0;
thread_local std::uint64_t t_bytes = 0;
thread_local std::uint64_t t_deallocations = 0;

void counted_free(void* p) noexcept {
  if (p) ++t_deallocations;
  std::free(p);
}

void* counted_alloc(std::size_t n) {
  ++t_allocations;
  t_bytes += n;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

void* counted_alloc_nothrow(std::size_t n) noexcept {
  ++t_allocations;
  t_bytes += n;
  return std::malloc(n == 0 ? 1 : n);
}

// Counts the allocations between its construction and report(): `allocs` and `bytes` per
// iteration (a benchmark::State; a template so that tests can count without Google Benchmark).
class AllocationCount {
 public:
  AllocationCount() : allocations_(t_allocations), bytes_(t_bytes) {}
  template <class State>
  void report(State& state) const {
    using Counter = typename decltype(state.counters)::mapped_type;
    state.counters["allocs"] =
        Counter(static_cast<double>(t_allocations - allocations_), Counter::kAvgIterations);
    state.counters["bytes"] =
        Counter(static_cast<double>(t_bytes - bytes_), Counter::kAvgIterations);
  }

 private:
  std::uint64_t allocations_;
  std::uint64_t bytes_;
};

}  // namespace
}  // namespace intervote::bench

void* operator new(std::size_t n) {
  return intervote::bench::counted_alloc(n);
}
void* operator new[](std::size_t n) {
  return intervote::bench::counted_alloc(n);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return intervote::bench::counted_alloc_nothrow(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return intervote::bench::counted_alloc_nothrow(n);
}
void operator delete(void* p) noexcept {
  intervote::bench::counted_free(p);
}
void operator delete[](void* p) noexcept {
  intervote::bench::counted_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  intervote::bench::counted_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  intervote::bench::counted_free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  intervote::bench::counted_free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  intervote::bench::counted_free(p);
}
