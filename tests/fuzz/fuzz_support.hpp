#pragma once

// Shared by the fuzz targets: reading bytes as small numbers, and failing loudly.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace intervote::fuzz {

// The input as a stream of small numbers; past its end every read gives 0, so any input decodes.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() {
    if (size_ == 0) return 0;
    --size_;
    return *data_++;
  }
  // A value in [0, n) (n >= 1).
  unsigned below(unsigned n) { return byte() % n; }
  bool flag() { return (byte() & 1) != 0; }
  std::size_t left() const { return size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

// Whether INTERVOTE_FUZZ_VERBOSE is set: then the targets print the case they decoded.
inline bool verbose() {
  // Read once; a target sets no environment variable and runs on one thread.
  static const bool set =
      std::getenv("INTERVOTE_FUZZ_VERBOSE") != nullptr;  // NOLINT(concurrency-mt-unsafe)
  return set;
}

// A broken invariant is a finding: say which, then abort so libFuzzer keeps the input.
[[noreturn]] inline void fail(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant broken: %s\n", file, line, what);
  std::abort();
}

}  // namespace intervote::fuzz

#define FUZZ_CHECK(cond) \
  ((cond) ? static_cast<void>(0) : ::intervote::fuzz::fail(#cond, __FILE__, __LINE__))
