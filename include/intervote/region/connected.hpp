#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "intervote/detail/small_vector.hpp"

#include "intervote/geometry/box.hpp"

namespace intervote {

namespace detail {

// Union-find over parts 0..n-1. Parts are few: it lives on the stack.
class PartSets {
 public:
  explicit PartSets(std::size_t n) : parent_(n) {
    for (std::size_t i = 0; i < n; ++i)
      parent_[i] = i;
  }
  std::size_t root(std::size_t i) {
    while (parent_[i] != i)
      i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(std::size_t i, std::size_t j) { parent_[root(j)] = root(i); }
  // label[i] is part i's set, sets numbered in order of their first part; returns their number.
  template <class Labels>
  std::size_t label(Labels& label) {
    const std::size_t n = parent_.size();
    label.assign(n, n);
    std::size_t sets = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t r = root(i);
      if (label[r] == n) label[r] = sets++;
      label[i] = label[r];
    }
    return sets;
  }

 private:
  boost::container::small_vector<std::size_t, 64> parent_;
};

}  // namespace detail

// Numbers the connected components of n parts, two parts being connected when `touch(i, j)`
// (i < j): label[i] is part i's component, components numbered in order of their first part.
// Returns the number of components. Asks about every pair: for few parts, or without hulls.
template <class Touch, class Labels>
std::size_t label_connected(std::size_t n, Touch&& touch, Labels& label) {
  detail::PartSets sets(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (sets.root(i) != sets.root(j) && touch(i, j)) sets.join(i, j);
  return sets.label(label);
}

// The labels of a box path's candidate, as the decision's workspace keeps them.
using PartLabels = boost::container::small_vector<std::size_t, 16>;

// The sweep's buffers, kept by a caller that groups often (the decision's workspace).
struct PairSweep {
  struct End {
    double lo, hi;     // the part's interval on the swept component (on a circle, unrolled)
    std::size_t part;  // index into the hulls
    bool copy;         // an arc's copy one period up
  };
  std::vector<End> ends, trial;
  std::vector<std::size_t> active;
};

// The same components for parts with hulls: hulls[i] holds part i, so two parts touch only if
// their closed hulls intersect (modulo the period on a circle). touch(i, j) (i < j) is asked
// only for such pairs, found by sorting the hulls on one component and sweeping: the pairs
// looked at are those that overlap there (the component with the fewest), not all n^2.
// The labels are those of label_connected(n, hulls intersect && touch, label).
std::size_t label_connected(const Domain& d, std::span<const Box> hulls,
                            const std::function<bool(std::size_t, std::size_t)>& touch,
                            PartLabels& label, PairSweep& scratch);

// The components as groups of part indices, each in increasing order, groups ordered by their
// first part. Every region kind uses it for its pieces (closed sets that share a point are one
// piece); the second form with each part's hull, as label_connected above.
std::vector<std::vector<std::size_t>> connected_groups(
    std::size_t n, const std::function<bool(std::size_t, std::size_t)>& touch);
std::vector<std::vector<std::size_t>> connected_groups(
    const Domain& d, std::span<const Box> hulls,
    const std::function<bool(std::size_t, std::size_t)>& touch);

}  // namespace intervote
