#pragma once

// Helpers shared by the unit tests: printing for GoogleTest and order-free comparison of sets of
// intervals and boxes. Nothing here computes an expected value: expectations are written by hand
// in each test.

#include <algorithm>
#include <ostream>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/geometry/interval.hpp"

namespace intervote {

// Found by argument-dependent lookup, so failures print intervals as [lo, hi].
inline void PrintTo(const Interval& v, std::ostream* os) {
  *os << "[" << v.lo << ", " << v.hi << "]";
}

}  // namespace intervote

namespace ivtest {

using intervote::Box;
using intervote::Interval;

inline bool interval_before(const Interval& a, const Interval& b) {
  return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
}

// Sorted copy, so that sets of intervals compare regardless of the order they were produced in.
inline std::vector<Interval> sorted(std::vector<Interval> v) {
  std::sort(v.begin(), v.end(), interval_before);
  return v;
}

inline bool box_before(const Box& a, const Box& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), interval_before);
}

inline std::vector<Box> sorted(std::vector<Box> v) {
  std::sort(v.begin(), v.end(), box_before);
  return v;
}

inline intervote::BoxList sorted(intervote::BoxList v) {
  std::sort(v.begin(), v.end(), box_before);
  return v;
}

}  // namespace ivtest
