#pragma once

#include <string>
#include <utility>
#include <vector>

#include "intervote/detail/small_vector.hpp"
#include "intervote/geometry/box.hpp"

namespace intervote {

// What one behaviour proposes: one interval per component (a degenerate [v, v] is a discrete
// value), or indifference ("any") — the whole component for restriction purposes, ignored by
// the behaviour's own preference measure (docs/design.md §3.4).
// One flag per component, up to 8 stored inline (copying an alternative does not allocate).
using Flags = boost::container::small_vector<bool, 8>;

struct Alternative {
  Box box;
  Flags indifferent;  // one flag per component

  // The whole domain, indifferent on every component: `"propose": {}`.
  static Alternative any(const Domain& d);
  // Components not named are indifference. Bounds are checked against the domain ([350, 10]
  // is an arc on a circular component); throws InputError naming `field`.
  static Alternative from_bounds(const Domain& d,
                                 const std::vector<std::pair<std::string, Interval>>& bounds,
                                 const std::string& field = "propose");
};

}  // namespace intervote
