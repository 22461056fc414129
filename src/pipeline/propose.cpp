#include "intervote/pipeline/propose.hpp"

#include <algorithm>

#include "intervote/detail/small_vector.hpp"
#include "intervote/error.hpp"

namespace intervote {

namespace {

bool interval_less(const Interval& a, const Interval& b) {
  return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
}

[[noreturn]] void too_many(std::size_t cap) {
  throw LimitError("agenda cap of " + std::to_string(cap) +
                   " exceeded: the Joker product proposes more alternatives");
}

// Appends the Cartesian product of `values` over the joker components of `a`.
void expand_jokers(const Alternative& a, const Flags& joker,
                   const std::vector<std::vector<Interval>>& values, std::size_t behavior,
                   std::size_t proposal, std::size_t cap, std::vector<Candidate>& out) {
  std::size_t count = 1;  // the product's size, checked before it is built
  for (std::size_t i = 0; i < a.box.size(); ++i)
    if (joker[i]) {
      if (values[i].size() > (cap - out.size()) / count) too_many(cap);
      count *= values[i].size();
    }
  if (count > cap - out.size()) too_many(cap);
  Box box = a.box;
  boost::container::small_vector<std::size_t, 8> at(box.size(), 0);
  for (;;) {
    for (std::size_t i = 0; i < box.size(); ++i)
      if (joker[i]) box[i] = values[i][at[i]];
    out.push_back({behavior, proposal, box});
    std::size_t i = 0;  // odometer over the joker components, last one fastest
    for (i = box.size(); i-- > 0;) {
      if (!joker[i]) continue;
      if (++at[i] < values[i].size()) break;
      at[i] = 0;
    }
    if (i == static_cast<std::size_t>(-1)) return;
  }
}

}  // namespace

Proposals propose(const Domain& d, const std::vector<Behavior>& behaviors, AlternativeForm form,
                  Indifference indifference, const std::optional<Point>& current, std::size_t cap) {
  Proposals p;
  ProposalBuffers buffers;
  propose_into(d, behaviors, form, indifference, current, cap, p, buffers);
  return p;
}

void propose_into(const Domain& d, const std::vector<Behavior>& behaviors, AlternativeForm form,
                  Indifference indifference, const std::optional<Point>& current, std::size_t cap,
                  Proposals& p, ProposalBuffers& buffers) {
  // One list per behaviour; lists no longer needed are parked in `spare` with their storage.
  while (p.preferred.size() > behaviors.size()) {
    buffers.spare.push_back(std::move(p.preferred.back()));
    p.preferred.pop_back();
  }
  while (p.preferred.size() < behaviors.size()) {
    if (buffers.spare.empty()) {
      p.preferred.emplace_back();
    } else {
      p.preferred.push_back(std::move(buffers.spare.back()));
      buffers.spare.pop_back();
    }
  }
  p.candidates.clear();
  for (std::size_t b = 0; b < behaviors.size(); ++b) {
    std::vector<Alternative>& list = p.preferred[b];
    list.clear();
    for (const Alternative& given : behaviors[b].proposals) {
      Alternative& a = list.emplace_back(given);
      for (std::size_t i = 0; i < d.size(); ++i) {
        if (a.indifferent[i]) {
          if (indifference == Indifference::current) {
            if (!current)
              throw InputError("current", "indifference 'current' needs a current value");
            // On a circle the current value is stored like any arc: lo in [min, min + P).
            const double x = wrap(d[i], (*current)[i]);
            a.box[i] = {x, x};
            a.indifferent[i] = false;
          }
          continue;
        }
        if (form == AlternativeForm::discrete) {
          const double m = midpoint(d[i], a.box[i]);
          a.box[i] = {m, m};
        }
      }
    }
  }
  if (indifference != Indifference::joker) {
    for (std::size_t b = 0; b < behaviors.size(); ++b)
      for (std::size_t k = 0; k < p.preferred[b].size(); ++k)
        p.candidates.push_back({b, k, p.preferred[b][k].box});
    return;
  }
  // Joker: the values the alternatives give each component.
  std::vector<std::vector<Interval>>& values = buffers.values;
  values.resize(d.size());
  for (auto& v : values)
    v.clear();
  for (const auto& list : p.preferred)
    for (const Alternative& a : list)
      for (std::size_t i = 0; i < d.size(); ++i)
        if (!a.indifferent[i]) values[i].push_back(a.box[i]);
  for (std::size_t i = 0; i < d.size(); ++i) {
    auto& v = values[i];
    std::sort(v.begin(), v.end(), interval_less);
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.empty()) {
      const double x = current ? wrap(d[i], (*current)[i]) : midpoint(d[i], whole(d[i]));
      v.push_back({x, x});
    }
  }
  for (std::size_t b = 0; b < behaviors.size(); ++b)
    for (std::size_t k = 0; k < p.preferred[b].size(); ++k)
      expand_jokers(p.preferred[b][k], p.preferred[b][k].indifferent, values, b, k, cap,
                    p.candidates);
}

}  // namespace intervote
