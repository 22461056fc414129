#pragma once

#include <cstddef>
#include <vector>

namespace intervote {

// A non-strict, complete order over the agenda: groups of tied alternatives, best first.
struct Ballot {
  std::vector<std::vector<std::size_t>> order;
};

// Ranks alternatives by measure, smaller is better. Sorted measures chain into one tie group
// while each stays within the tie tolerance of the group's first (smallest) measure; within a
// group, alternatives keep their agenda order.
Ballot rank_by_measure(const std::vector<double>& measures);

}  // namespace intervote
