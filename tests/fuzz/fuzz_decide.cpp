// Scenario JSON read as the CLI reads it (builtin_registry(): every restriction kind and point
// selector this build has) into ActionSelector::decide, then printed as the CLI prints it.
//
// InputError and LimitError are the contract for bad input or a reached limit; any other
// exception, a crash or undefined behaviour is a finding. Of the output contract, what is cheap
// to check: one ballot per behaviour and one score per agenda entry; an action has one finite
// value per component inside the domain, lies in the winning entry's region and is admitted by
// every restriction (by every hard one when it is the fallback's); a locked decision has no
// winner's action.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "fuzz_support.hpp"
#include "intervote/builtins.hpp"
#include "intervote/error.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"

namespace {

using namespace intervote;

void check(const Scenario& s, const Decision& dec) {
  const Domain& d = *s.domain;
  if (!dec.agenda.empty()) {
    FUZZ_CHECK(dec.ballots.size() == s.behaviors.size());
    FUZZ_CHECK(dec.scores.size() == dec.agenda.size());
  }
  if (dec.winner && !dec.agenda.empty()) FUZZ_CHECK(*dec.winner < dec.agenda.size());
  if (!dec.action) {
    FUZZ_CHECK(!dec.fallback);
    return;
  }
  const Point& x = *dec.action;
  FUZZ_CHECK(x.size() == d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    FUZZ_CHECK(std::isfinite(x[i]));
    FUZZ_CHECK(d[i].min <= x[i] && x[i] <= d[i].max);
  }
  if (dec.winner && *dec.winner < dec.agenda.size())
    FUZZ_CHECK(dec.agenda[*dec.winner].region->contains(x));
  for (const Behavior& b : s.behaviors)
    for (std::size_t k = 0; k < b.restrictions.size(); ++k) {
      const bool soft = k < b.soft.size() && b.soft[k] > 0;
      if (!(dec.fallback && soft)) FUZZ_CHECK(b.restrictions[k]->admits(x));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  static const ScenarioReader reader(builtin_registry());
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Scenario s = reader.parse(text);
    const ActionSelector selector(s.domain, s.options);
    const Decision dec = selector.decide(s.behaviors, s.current);
    check(s, dec);
    (void)to_json(s, dec).dump();
  } catch (const InputError&) {
  } catch (const LimitError&) {
    // Both are the contract: refused input, or a documented limit reached.
  }
  return 0;
}
