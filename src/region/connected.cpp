#include "intervote/region/connected.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace intervote {

namespace {

using End = PairSweep::End;

// Below this many parts every pair is looked at: the sweep's sorting costs more.
constexpr std::size_t kSweepFrom = 32;

// Each hull's interval on component k, sorted by lower end. On a circle an arc is unrolled past
// the seam (hi + P) and copied one period up, so that two arcs that meet, across the seam too,
// overlap on the line as themselves or one of them as its copy. The shifted ends are widened
// by more than the roundings of + P: a pair that meets is never lost, and every pair the sweep
// finds is checked exactly.
void ends_on(const Domain& d, std::size_t k, std::span<const Box> hulls, std::vector<End>& out) {
  out.clear();
  const Component& c = d[k];
  if (!c.circular) {
    for (std::size_t i = 0; i < hulls.size(); ++i)
      out.push_back({hulls[i][k].lo, hulls[i][k].hi, i, false});
  } else {
    const double p = c.width();
    const double slack =
        8 * std::numeric_limits<double>::epsilon() * (std::fabs(c.min) + std::fabs(c.max) + p);
    for (std::size_t i = 0; i < hulls.size(); ++i) {
      const Interval& v = hulls[i][k];
      const double hi = v.lo <= v.hi ? v.hi : v.hi + p;
      out.push_back({v.lo - slack, hi + slack, i, false});
      out.push_back({v.lo + p - slack, hi + p + slack, i, true});
    }
  }
  std::sort(out.begin(), out.end(), [](const End& a, const End& b) {
    if (a.lo != b.lo) return a.lo < b.lo;
    return a.part != b.part ? a.part < b.part : !a.copy && b.copy;
  });
}

// The number of overlapping pairs of sorted ends: what a sweep over them looks at.
std::size_t overlaps(const std::vector<End>& ends) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < ends.size(); ++a) {
    const auto after =
        std::upper_bound(ends.begin() + static_cast<std::ptrdiff_t>(a) + 1, ends.end(), ends[a].hi,
                         [](double hi, const End& e) { return hi < e.lo; });
    n += static_cast<std::size_t>(after - ends.begin()) - a - 1;
  }
  return n;
}

// Calls visit(i, j), i < j, for every pair of parts whose ends overlap on the component where
// the fewest do (a pair may come twice: two arcs that meet twice).
template <class Visit>
void sweep(const Domain& d, std::span<const Box> hulls, PairSweep& s, Visit&& visit) {
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (std::size_t k = 0; k < d.size() && fewest > 0; ++k) {
    ends_on(d, k, hulls, s.trial);
    const std::size_t n = overlaps(s.trial);
    if (n < fewest) {
      fewest = n;
      std::swap(s.ends, s.trial);
    }
  }
  s.active.clear();
  for (std::size_t e = 0; e < s.ends.size(); ++e) {
    const End& x = s.ends[e];
    std::erase_if(s.active, [&](std::size_t a) { return s.ends[a].hi < x.lo; });
    for (const std::size_t a : s.active) {
      const End& y = s.ends[a];
      // Two copies meet where the arcs themselves do.
      if (y.part != x.part && !(y.copy && x.copy))
        visit(std::min(x.part, y.part), std::max(x.part, y.part));
    }
    s.active.push_back(e);
  }
}

}  // namespace

std::size_t label_connected(const Domain& d, std::span<const Box> hulls,
                            const std::function<bool(std::size_t, std::size_t)>& touch,
                            PartLabels& label, PairSweep& scratch) {
  const std::size_t n = hulls.size();
  detail::PartSets sets(n);
  auto visit = [&](std::size_t i, std::size_t j) {
    if (sets.root(i) != sets.root(j) && intersects(d, hulls[i], hulls[j]) && touch(i, j))
      sets.join(i, j);
  };
  if (n < kSweepFrom || d.size() == 0) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j)
        visit(i, j);
  } else {
    sweep(d, hulls, scratch, visit);
  }
  return sets.label(label);
}

std::vector<std::vector<std::size_t>> connected_groups(
    std::size_t n, const std::function<bool(std::size_t, std::size_t)>& touch) {
  PartLabels label;
  std::vector<std::vector<std::size_t>> groups(label_connected(n, touch, label));
  for (std::size_t i = 0; i < n; ++i)
    groups[label[i]].push_back(i);
  return groups;
}

std::vector<std::vector<std::size_t>> connected_groups(
    const Domain& d, std::span<const Box> hulls,
    const std::function<bool(std::size_t, std::size_t)>& touch) {
  PartLabels label;
  PairSweep scratch;
  std::vector<std::vector<std::size_t>> groups(label_connected(d, hulls, touch, label, scratch));
  for (std::size_t i = 0; i < hulls.size(); ++i)
    groups[label[i]].push_back(i);
  return groups;
}

}  // namespace intervote
