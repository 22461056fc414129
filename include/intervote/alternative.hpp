#pragma once

#include <string>
#include <utility>
#include <vector>

#include "intervote/box.hpp"

namespace intervote {

// What one behaviour proposes: one interval per component (a degenerate [v, v] is a discrete
// value), or indifference ("any") — the whole component for restriction purposes, ignored by
// the behaviour's own preference measure (DESIGN §3.4).
struct Alternative {
  Box box;
  std::vector<bool> indifferent;  // one flag per component

  // The whole domain, indifferent on every component: `"propose": {}`.
  static Alternative any(const Domain& d);
  // Components not named are indifference. Bounds are checked against the domain ([350, 10]
  // is an arc on a circular component); throws InputError naming `field`.
  static Alternative from_bounds(const Domain& d,
                                 const std::vector<std::pair<std::string, Interval>>& bounds,
                                 const std::string& field = "propose");
};

}  // namespace intervote
