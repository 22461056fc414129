#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "intervote/detail/small_vector.hpp"

namespace intervote {

// A non-strict, complete order over the agenda: groups of tied alternatives, best first.
// Stored flat: the alternatives best first and where each group ends, inline up to 8
// alternatives, so that ranking a paper-sized agenda does not touch the heap.
class Ballot {
 public:
  // Groups as nested lists, best first (what ballot files and the JSON output write).
  using Groups = std::vector<std::vector<std::size_t>>;

  Ballot() = default;
  // The groups in order, as in `Ballot b = {{1}, {0, 2}}`; an empty group is skipped (it ranks
  // nothing).
  Ballot(const Groups& groups);  // NOLINT(google-explicit-constructor): a ballot is its groups

  // Appends alternative a: in a new group, worse than every alternative so far, or tied with
  // the last group.
  void add(std::size_t a, bool tied_with_last = false);
  // Appends a group (nothing when it is empty).
  void add_group(std::span<const std::size_t> group);
  // Appends alternatives sorted best first, cut into tie groups: each joins the group being
  // built while tied(the group's first, it) holds. Each group is put in agenda order.
  template <class Tied>
  void add_ranked(std::span<const std::size_t> best_first, Tied tied) {
    std::size_t begin = ranked_.size();
    ranked_.insert(ranked_.end(), best_first.begin(), best_first.end());  // one allocation at most
    ends_.reserve(ends_.size() + best_first.size());  // at most a group per alternative
    for (std::size_t k = begin + 1; k <= ranked_.size(); ++k)
      if (k == ranked_.size() || !tied(ranked_[begin], ranked_[k])) {
        std::sort(ranked_.begin() + static_cast<std::ptrdiff_t>(begin),
                  ranked_.begin() + static_cast<std::ptrdiff_t>(k));
        ends_.push_back(k);
        begin = k;
      }
  }

  std::size_t groups() const { return ends_.size(); }
  // Group g, best first: the alternatives tied at that place.
  std::span<const std::size_t> group(std::size_t g) const {
    const std::size_t begin = g == 0 ? 0 : ends_[g - 1];
    return {ranked_.data() + begin, ends_[g] - begin};
  }
  // Every alternative ranked, best first.
  std::span<const std::size_t> ranked() const { return {ranked_.data(), ranked_.size()}; }
  bool empty() const { return ranked_.empty(); }
  // The groups as nested lists (for output and tests).
  Groups order() const;

  friend bool operator==(const Ballot& a, const Ballot& b) {
    return a.ranked_ == b.ranked_ && a.ends_ == b.ends_;
  }

 private:
  boost::container::small_vector<std::size_t, 8> ranked_;
  boost::container::small_vector<std::size_t, 8> ends_;  // group g is [ends_[g-1], ends_[g])
};

// Ranks alternatives by measure, smaller is better. Sorted measures chain into one tie group
// while each stays within the tie tolerance of the group's first (smallest) measure; within a
// group, alternatives keep their agenda order.
Ballot rank_by_measure(std::span<const double> measures);

}  // namespace intervote
