#include "intervote/io/registry.hpp"

#include <algorithm>
#include <limits>

#include <nlohmann/json.hpp>

#include "intervote/arbiter/arbiters.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/restriction/box_restriction.hpp"
#include "intervote/select/point_selectors.hpp"
#include "intervote/vote/approval_voting.hpp"
#include "intervote/vote/baldwin.hpp"
#include "intervote/vote/copeland.hpp"
#include "intervote/vote/inverse_borda.hpp"
#include "intervote/vote/kemeny.hpp"
#include "intervote/vote/nanson.hpp"
#include "intervote/vote/plurality.hpp"
#include "intervote/vote/range_voting.hpp"
#include "intervote/vote/schulze.hpp"

namespace intervote {

using nlohmann::json;

template <class Entry>
const Entry& Catalogue<Entry>::at(std::string_view name, const std::string& field) const {
  if (const Entry* e = find(name)) return *e;
  throw InputError(field, "unknown " + what_ + " '" + std::string(name) + "' (" + names() + ")");
}

template <class Entry>
std::string Catalogue<Entry>::names() const {
  std::string out;
  for (const Entry& e : entries_)
    out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

namespace {

std::string keys_of(const RestrictionKind& k) {
  std::string out;
  for (const SpecKey& s : k.keys)
    out += (out.empty() ? "" : ", ") + s.key;
  return out;
}

template <class Made>
std::string keys_of(const ObjectEntry<Made>& e) {
  std::string out;
  for (const ParameterSpec& s : e.parameters)
    out += (out.empty() ? "" : ", ") + s.key + " = " + to_string(s.value);
  return out;
}

}  // namespace

template <class Entry>
std::string Catalogue<Entry>::help() const {
  std::string out;
  for (const Entry& e : entries_) {
    const std::string keys = keys_of(e);
    out += "  " + e.name + ": " + e.description + (keys.empty() ? "" : " [" + keys + "]") + "\n";
  }
  return out;
}

template class Catalogue<RuleEntry>;
template class Catalogue<SelectorEntry>;
template class Catalogue<ArbiterEntry>;
template class Catalogue<RestrictionKind>;

template <class Made>
std::shared_ptr<const Made> make_object(const ObjectEntry<Made>& entry, const Parameters& p,
                                        const std::string& field) {
  Parameters all;
  for (const ParameterSpec& s : entry.parameters)
    all.set(s.key, s.value);
  for (const Parameter& given : p) {
    if (find_parameter(entry, given.name) == nullptr) {
      const std::string keys = keys_of(entry);
      throw InputError(member(field, given.name),
                       "is not a parameter of " + entry.name +
                           (keys.empty() ? " (it has none)" : " (" + keys + ")"));
    }
    all.set(given.name, given.value);
  }
  try {
    return entry.make(all);
  } catch (const InputError& e) {
    // The constructor names its parameter; the caller's field says where it was given.
    if (find_parameter(entry, e.field()) == nullptr) throw;
    const std::string what = e.what();
    throw InputError(member(field, e.field()), what.substr(e.field().size() + 2));
  }
}

template std::shared_ptr<const VotingRule> make_object(const RuleEntry&, const Parameters&,
                                                       const std::string&);
template std::shared_ptr<const PointSelector> make_object(const SelectorEntry&, const Parameters&,
                                                          const std::string&);
template std::shared_ptr<const Arbiter> make_object(const ArbiterEntry&, const Parameters&,
                                                    const std::string&);

std::shared_ptr<const VotingRule> Registry::make_rule(std::string_view name, const Parameters& p,
                                                      const std::string& field) const {
  return make_object(rules.at(name, member(field, "rule")), p, field);
}

std::shared_ptr<const PointSelector> Registry::make_selector(std::string_view name,
                                                             const Parameters& p,
                                                             const std::string& field) const {
  return make_object(selectors.at(name, member(field, "method")), p, field);
}

std::shared_ptr<const Arbiter> Registry::make_arbiter(std::string_view name, const Parameters& p,
                                                      const std::string& field) const {
  return make_object(arbiters.at(name, field), p, field);
}

template <class Made>
std::vector<std::string_view> parameter_keys(const Catalogue<ObjectEntry<Made>>& catalogue) {
  std::vector<std::string_view> out;
  for (const ObjectEntry<Made>& e : catalogue.entries())
    for (const ParameterSpec& s : e.parameters)
      if (std::find(out.begin(), out.end(), s.key) == out.end()) out.push_back(s.key);
  return out;
}

template <class Made>
std::shared_ptr<const Made> read_object(const Catalogue<ObjectEntry<Made>>& catalogue,
                                        const json& j, std::string_view name_key,
                                        const std::string& name_field, const std::string& field,
                                        const std::shared_ptr<const Made>& base) {
  // The entry declaring `key` first, and its spec: nullptr for a key that is not a parameter.
  auto declaring = [&](std::string_view key) -> const ObjectEntry<Made>* {
    for (const ObjectEntry<Made>& e : catalogue.entries())
      if (find_parameter(e, key) != nullptr) return &e;
    return nullptr;
  };
  const bool named = j.contains(name_key);
  bool parameters = false;
  for (const auto& item : j.items())
    parameters = parameters || (item.key() != name_key && declaring(item.key()) != nullptr);
  if (!named && !parameters) return base;
  std::string name;
  if (named)
    name = json_in::string(j[std::string(name_key)], name_field);
  else if (base)
    name = std::string(base->name());
  else
    throw InputError(name_field, "is required");
  const ObjectEntry<Made>& entry = catalogue.at(name, name_field);
  Parameters p;
  if (base)
    for (const Parameter& b : base->parameters())
      if (find_parameter(entry, b.name) != nullptr) p.set(b.name, b.value);
  for (const auto& [key, value] : j.items()) {
    if (key == name_key) continue;
    const std::string f = member(field, key);
    if (const ParameterSpec* s = find_parameter(entry, key)) {
      p.set(key, read_parameter(*s, value, f));
    } else if (const ObjectEntry<Made>* other = declaring(key)) {
      make_object(*other, {{key, read_parameter(*find_parameter(*other, key), value, f)}}, field);
    }
  }
  return make_object(entry, p, field);
}

template std::vector<std::string_view> parameter_keys(const Catalogue<RuleEntry>&);
template std::vector<std::string_view> parameter_keys(const Catalogue<SelectorEntry>&);
template std::vector<std::string_view> parameter_keys(const Catalogue<ArbiterEntry>&);
template std::shared_ptr<const VotingRule> read_object(const Catalogue<RuleEntry>&, const json&,
                                                       std::string_view, const std::string&,
                                                       const std::string&,
                                                       const std::shared_ptr<const VotingRule>&);
template std::shared_ptr<const PointSelector> read_object(
    const Catalogue<SelectorEntry>&, const json&, std::string_view, const std::string&,
    const std::string&, const std::shared_ptr<const PointSelector>&);
template std::shared_ptr<const Arbiter> read_object(const Catalogue<ArbiterEntry>&, const json&,
                                                    std::string_view, const std::string&,
                                                    const std::string&,
                                                    const std::shared_ptr<const Arbiter>&);

ParameterValue read_parameter(const ParameterSpec& spec, const json& j, const std::string& field) {
  switch (spec.value.index()) {
    case 0:
      return json_in::boolean(j, field);
    case 1: {
      // Past the range of a whole-number parameter: the largest, which its constructor refuses.
      const std::uint64_t v = json_in::unsigned_integer(j, field);
      constexpr auto most = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      return static_cast<std::int64_t>(v > most ? most : v);
    }
    case 2:
      return json_in::number(j, field);
    case 3:
      return json_in::string(j, field);
    default: {
      json_in::expect_array(j, field);
      std::vector<std::string> out;
      for (std::size_t k = 0; k < j.size(); ++k)
        out.push_back(json_in::string(j[k], element(field, k)));
      return out;
    }
  }
}

nlohmann::ordered_json to_json(const ParameterValue& v) {
  return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

namespace {

const char* const kTies =
    "how tied alternatives share the positions they occupy: average, min, dense";

template <class Rule>
RuleEntry with_ties(std::string name, std::string description) {
  return {std::move(name),
          std::move(description),
          {{"ties", std::string("average"), kTies}},
          [](const Parameters& p) {
            return std::make_shared<const Rule>(parse_ties(p.text("ties"), "ties"));
          }};
}

template <class Made, class Kind>
std::function<std::shared_ptr<const Made>(const Parameters&)> plain() {
  return [](const Parameters&) { return std::make_shared<const Kind>(); };
}

void add_rules(Catalogue<RuleEntry>& c) {
  c.add(with_ties<InverseBorda>(
      "inverse-borda",
      "1 point for the best, 2 for the next, ...; the least total wins (the paper)"));
  c.add({"plurality",
         "a point per first place, shared by the alternatives tied first",
         {},
         plain<VotingRule, Plurality>()});
  c.add({"approval",
         "a behaviour approves the alternatives whose measure is at most `approval`; the most "
         "approvals win (needs a decision's measures)",
         {{"approval", ApprovalVoting::kDefaultThreshold,
           "the threshold, a measure (normalised distance) >= 0"}},
         [](const Parameters& p) {
           return std::make_shared<const ApprovalVoting>(p.number("approval"));
         }});
  c.add({"range",
         "each behaviour's measures divided by its largest, summed; the least wins (needs a "
         "decision's measures)",
         {},
         plain<VotingRule, RangeVoting>()});
  c.add({"copeland", "1 per head-to-head win, 1/2 per tie", {}, plain<VotingRule, Copeland>()});
  c.add({"schulze", "beatpath, winning votes", {}, plain<VotingRule, Schulze>()});
  c.add(
      {"kemeny", "exact Kemeny-Young (at most 16 alternatives)", {}, plain<VotingRule, Kemeny>()});
  c.add(with_ties<Baldwin>("baldwin", "Inverse Borda rounds, the worst leaving each round"));
  c.add(with_ties<Nanson>("nanson",
                          "Inverse Borda rounds, everyone worse than the mean leaving each round"));
}

void add_selectors(Catalogue<SelectorEntry>& c) {
  c.add({"median",
         "the hull's median, repaired into the region when it is not convex",
         {},
         plain<PointSelector, MedianSelector>()});
  c.add({"uniform", "uniform in the exact region", {}, plain<PointSelector, UniformSelector>()});
  c.add({"normal-current",
         "normal around the current action when it lies in the region, else uniform",
         {{"sigma", NormalCurrentSelector::kDefaultSigma,
           "standard deviation as a fraction of each component's width"},
          {"budget", std::int64_t{NormalCurrentSelector::kDefaultBudget},
           "draws outside the region rejected before falling back to the current action, in [1, "
           "1e9]"},
          {"centre", std::string("point"),
           "point: normal around the current action when the region holds it (the paper); "
           "component: around each component's current value that the region's hull holds "
           "there, uniform on the other components"}},
         [](const Parameters& p) {
           return std::make_shared<const NormalCurrentSelector>(
               p.number("sigma"), p.integer("budget"), p.text("centre"));
         }});
  c.add({"closest-current",
         "the region's point nearest the current action (the median without one)",
         {},
         plain<PointSelector, ClosestCurrentSelector>()});
  c.add({"proposer",
         "the region's point nearest the winning proposer's preferred point",
         {},
         plain<PointSelector, ProposerSelector>()});
  c.add({"chebyshev",
         "the deepest point: the candidate farthest from every forbidden set",
         {{"grid", std::int64_t{ChebyshevSelector::kDefaultGrid},
           "candidates per component over each cell (and its centre), in [1, 100]"}},
         [](const Parameters& p) {
           return std::make_shared<const ChebyshevSelector>(p.integer("grid"));
         }});
}

void add_arbiters(Catalogue<ArbiterEntry>& c) {
  c.add({"priority",
         "behaviours ranked by name prefix; each in turn keeps its wish where that leaves "
         "something; the median of what remains",
         {{"order", std::vector<std::string>{},
           "name prefixes, highest first (the others after them, in input order); empty: input "
           "order"}},
         [](const Parameters& p) {
           return std::make_shared<const PriorityArbiter>(p.texts("order"));
         }});
  c.add({"fusion",
         "the mean of the behaviours' wishes, then the admitted action nearest it",
         {},
         plain<Arbiter, FusionArbiter>()});
  c.add({"context-steering",
         "interest and danger maps over slots of the first circular component",
         {{"slots", ContextSteeringArbiter::kDefaultSlots, "directions, in [3, 1e6]"}},
         [](const Parameters& p) {
           return std::make_shared<const ContextSteeringArbiter>(p.integer("slots"));
         }});
  c.add({"damn",
         "votes over arcs of each component, restrictions vetoing the arcs they forbid",
         {{"slots", DamnArbiter::kDefaultSlots, "arcs per component, in [2, 1e6]"},
          {"spread", DamnArbiter::kDefaultSpread, "arcs over which a wish's vote falls to 0, > 0"}},
         [](const Parameters& p) {
           return std::make_shared<const DamnArbiter>(p.integer("slots"), p.number("spread"));
         }});
}

}  // namespace

void register_core(Registry& r) {
  add_rules(r.rules);
  add_selectors(r.selectors);
  add_arbiters(r.arbiters);
  r.restrictions.add(
      {"box",
       "component -> number or [lo, hi]: the box; components not named span the whole domain",
       {},
       [](const std::shared_ptr<const Domain>& d, const json& spec, bool keep,
          const std::string& field) -> RestrictionPtr {
         return BoxRestriction::from_bounds(
             d, json_in::named_bounds(*d, spec, field, /*allow_any=*/false),
             keep ? BoxRestriction::Mode::keep : BoxRestriction::Mode::forbid, field);
       }});
}

const Registry& core_registry() {
  static const Registry r = [] {
    Registry out;
    register_core(out);
    return out;
  }();
  return r;
}

}  // namespace intervote
