// The replaced global operator new / delete of the intervote program (see heap_meter.hpp). Off
// until enable_heap_meter(): then each allocation adds its usable size to the calling thread's
// live bytes and each release subtracts it. Over-aligned forms keep the library's operators
// (intervote makes no over-aligned allocations).
#include "heap_meter.hpp"

#include <malloc.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace intervote::cli {

namespace {

// Set once, before the sweep, on the main thread.
bool g_enabled = false;
// Per thread, so no atomics; the sweep runs on one thread.
thread_local std::int64_t t_live = 0;
thread_local std::int64_t t_peak = 0;
thread_local std::int64_t t_mark = 0;

void* allocate(std::size_t n) noexcept {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p && g_enabled) {
    t_live += static_cast<std::int64_t>(malloc_usable_size(p));
    t_peak = std::max(t_peak, t_live);
  }
  return p;
}

void release(void* p) noexcept {
  if (p && g_enabled) t_live -= static_cast<std::int64_t>(malloc_usable_size(p));
  std::free(p);
}

}  // namespace

void enable_heap_meter() {
  g_enabled = true;
}

void mark_heap() {
  t_mark = t_peak = t_live;
}

std::size_t heap_peak() {
  return static_cast<std::size_t>(t_peak - t_mark);
}

}  // namespace intervote::cli

void* operator new(std::size_t n) {
  if (void* p = intervote::cli::allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = intervote::cli::allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return intervote::cli::allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return intervote::cli::allocate(n);
}
void operator delete(void* p) noexcept {
  intervote::cli::release(p);
}
void operator delete[](void* p) noexcept {
  intervote::cli::release(p);
}
void operator delete(void* p, std::size_t) noexcept {
  intervote::cli::release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  intervote::cli::release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  intervote::cli::release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  intervote::cli::release(p);
}
