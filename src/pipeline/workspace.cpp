#include "intervote/pipeline/workspace.hpp"

namespace intervote {

void Workspace::release() {
  constexpr std::size_t kKeep = 1024;  // candidates, boxes of one candidate, agenda entries
  Restricted& r = restricted;
  for (RestrictedCandidate& c : r.candidates) {
    c.region.reset();
    if (c.boxes.capacity() > kKeep) c.boxes = BoxList{};
  }
  if (r.candidates.size() > kKeep) r.candidates = {};
  if (r.spare.capacity() > kKeep) r.spare = BoxList{};
  SummaryBuffers& s = summary;
  s.parts.clear();
  s.entries.clear();
  if (s.grouped.capacity() > kKeep) s.grouped = BoxList{};
  if (s.entries.capacity() > kKeep) s.entries = {};
  if (s.order.capacity() > kKeep) s.order = {};
  if (s.parts.capacity() > kKeep) s.parts = {};
  if (s.hulls.capacity() > kKeep) s.hulls = {};
  if (s.sweep.ends.capacity() > 2 * kKeep) s.sweep = PairSweep{};
  if (group_of.capacity() > kKeep) group_of = {};
  if (proposed.candidates.capacity() > kKeep) proposed = Proposals{};
}

}  // namespace intervote
