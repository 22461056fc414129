#pragma once

#include <string>
#include <vector>

#include "intervote/pipeline/alternative.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {

// One concurrent behaviour: what it proposes (the paper's fairness is at most one alternative;
// a discrete method may give more), what it restricts, and — by ranking the agenda with its
// preference measure — how it votes. Every behaviour casts a ballot, even one that proposes
// nothing or whose proposal was removed.
struct Behavior {
  std::string name;
  std::vector<Alternative> proposals;
  std::vector<RestrictionPtr> restrictions;
  // soft[k] > 0: restrictions[k] is soft with that weight, which only the empty-agenda fallback
  // may violate (fallback.hpp); a missing entry or 0 is hard. Every restriction applies to the
  // vote either way.
  std::vector<double> soft = {};
};

}  // namespace intervote
