#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "intervote/geometry/domain.hpp"
#include "intervote/parameters.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {

class Arbiter;
class PointSelector;
class VotingRule;

// A parameter an entry declares: its key (the same in scenario files, in the Parameters the
// entry is built from and in the built object's parameters()), its default, whose type is the
// parameter's, and one line on what it does.
struct ParameterSpec {
  std::string key;
  ParameterValue value;
  std::string description;
};

// A voting rule, point selector or arbiter by name: what --help and error messages list, and how
// to build one. `make` receives every declared key (the defaults overlaid with the caller's);
// the object's constructor validates them, throwing InputError on the parameter's key.
template <class Made>
struct ObjectEntry {
  std::string name;
  std::string description;  // one line
  std::vector<ParameterSpec> parameters;
  std::function<std::shared_ptr<const Made>(const Parameters&)> make;
};
using RuleEntry = ObjectEntry<VotingRule>;
using SelectorEntry = ObjectEntry<PointSelector>;
using ArbiterEntry = ObjectEntry<Arbiter>;

// A key of a restriction kind's spec, for --help.
struct SpecKey {
  std::string key;
  std::string description;
};

// A restriction kind: the KIND of `{"keep"|"forbid": {KIND: spec}}` in a scenario. `make` parses
// the spec into the restriction (keep: the set is the feasible set; forbid: its complement),
// throwing InputError naming `field` (the spec's path) or a key below it.
struct RestrictionKind {
  std::string name;
  std::string description;  // one line
  std::vector<SpecKey> keys;
  std::function<RestrictionPtr(const std::shared_ptr<const Domain>& domain,
                               const nlohmann::json& spec, bool keep, const std::string& field)>
      make;
};

// The entries of one sort, in the order they were added (the order every list prints).
template <class Entry>
class Catalogue {
 public:
  // `what` names the sort in messages: "voting rule", "point selector", ...
  explicit Catalogue(std::string what) : what_(std::move(what)) {}
  // Adds an entry; one with the same name is replaced, in its place.
  void add(Entry entry) {
    for (Entry& e : entries_)
      if (e.name == entry.name) {
        e = std::move(entry);
        return;
      }
    entries_.push_back(std::move(entry));
  }
  // nullptr when no entry has that name.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  // The entry, or InputError on `field`: "unknown voting rule 'x' (inverse-borda, ...)".
  const Entry& at(std::string_view name, const std::string& field) const;
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& what() const { return what_; }
  // "a, b, c", in the order added.
  std::string names() const;
  // One line an entry: name, description, parameters with their defaults (for --help).
  std::string help() const;

 private:
  std::string what_;
  std::vector<Entry> entries_;
};

// Names -> factories for everything a scenario, a ballot file or an experiment's method can
// name: voting rules, point selectors, non-voting baselines and restriction kinds. The readers
// (ScenarioReader, read_ballot_file, sim::read_method) and the CLI's --help read one; a library
// adds its own with the catalogues' `add` (each solver library has a registration function,
// e.g. intervote::nlopt::register_kinds), and so can a user, for a rule, selector, arbiter or
// restriction kind of their own.
class Registry {
 public:
  Catalogue<RuleEntry> rules{"voting rule"};
  Catalogue<SelectorEntry> selectors{"point selector"};
  Catalogue<ArbiterEntry> arbiters{"baseline"};
  Catalogue<RestrictionKind> restrictions{"restriction kind"};

  // The entry `name` built from its defaults overlaid with `p`. Throws InputError: an unknown
  // name on member(field, "rule") (`method` for a selector, `field` itself for an arbiter),
  // listing the known ones; a key of `p` the entry does not declare, or a value its constructor
  // refuses, on member(field, key).
  std::shared_ptr<const VotingRule> make_rule(std::string_view name, const Parameters& p = {},
                                              const std::string& field = "vote") const;
  std::shared_ptr<const PointSelector> make_selector(std::string_view name,
                                                     const Parameters& p = {},
                                                     const std::string& field = "select") const;
  std::shared_ptr<const Arbiter> make_arbiter(std::string_view name, const Parameters& p = {},
                                              const std::string& field = "baseline") const;
};

// Adds the core's rules (inverse-borda, plurality, approval, range, copeland, schulze, kemeny,
// baldwin, nanson), point selectors (median, uniform, normal-current, closest-current, proposer,
// chebyshev), baselines (priority, fusion, context-steering, damn) and the restriction kind box.
void register_core(Registry& registry);
// A registry holding what register_core adds, built once.
const Registry& core_registry();

// Building from a catalogue's entry: its defaults overlaid with `p`, errors as Registry's make_*.
template <class Made>
std::shared_ptr<const Made> make_object(const ObjectEntry<Made>& entry, const Parameters& p,
                                        const std::string& field);
// The declared parameter `key` of an entry, or nullptr.
template <class Made>
const ParameterSpec* find_parameter(const ObjectEntry<Made>& entry, std::string_view key) {
  for (const ParameterSpec& s : entry.parameters)
    if (s.key == key) return &s;
  return nullptr;
}

// The parameter keys the entries of a catalogue declare, each once, in the order first declared
// (the keys a scenario's "vote", "select" or "baseline" object accepts besides the name).
template <class Made>
std::vector<std::string_view> parameter_keys(const Catalogue<ObjectEntry<Made>>& catalogue);

// The object the JSON object `j` chooses over `base`: the entry named by j[name_key] (absent:
// base's name), built from the parameters of base that entry declares, overlaid with j's (so a
// scenario overriding only `vote.approval` over a preset keeps its rule). A key of j the entry
// does not declare but another entry does is checked by that entry's constructor and otherwise
// unused (vote.approval beside inverse-borda is accepted, as it always was); j's other keys are
// the caller's. Returns base itself when j gives neither a name nor a parameter. Throws
// InputError: an unknown name on `name_field`, listing the known ones; a parameter on
// member(field, key).
template <class Made>
std::shared_ptr<const Made> read_object(const Catalogue<ObjectEntry<Made>>& catalogue,
                                        const nlohmann::json& j, std::string_view name_key,
                                        const std::string& name_field, const std::string& field,
                                        const std::shared_ptr<const Made>& base);

// A parameter's value from JSON, of the spec's type (a number, a non-negative whole number, a
// string, a bool, an array of strings); InputError on `field` otherwise.
ParameterValue read_parameter(const ParameterSpec& spec, const nlohmann::json& j,
                              const std::string& field);
// A value as JSON: whole numbers as integers, lists as arrays.
nlohmann::ordered_json to_json(const ParameterValue& v);

}  // namespace intervote
