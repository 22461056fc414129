#include "intervote/io/scenario.hpp"

#include <cmath>
#include <optional>
#include <set>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"

namespace intervote {

using json_in::element;
using json_in::member;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

std::shared_ptr<const Domain> read_domain(const json& j, const std::string& field) {
  json_in::expect_array(j, field);
  std::vector<Component> comps;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string f = element(field, i);
    json_in::expect_object(j[i], f, {"name", "min", "max", "circular"});
    Component c;
    if (!j[i].contains("name")) throw InputError(member(f, "name"), "is required");
    if (!j[i].contains("min")) throw InputError(member(f, "min"), "is required");
    if (!j[i].contains("max")) throw InputError(member(f, "max"), "is required");
    c.name = json_in::string(j[i]["name"], member(f, "name"));
    c.min = json_in::number(j[i]["min"], member(f, "min"));
    c.max = json_in::number(j[i]["max"], member(f, "max"));
    if (j[i].contains("circular"))
      c.circular = json_in::boolean(j[i]["circular"], member(f, "circular"));
    comps.push_back(std::move(c));
  }
  return std::make_shared<const Domain>(std::move(comps));
}

Point read_current(const Domain& d, const json& j, const std::string& field) {
  if (!j.is_object()) throw InputError(field, "expected an object of component values");
  Point p(d.size(), 0.0);
  std::vector<bool> seen(d.size(), false);
  for (const auto& [key, value] : j.items()) {
    const std::string f = member(field, key);
    const std::size_t i = d.index(key, f);
    p[i] = json_in::number(value, f);
    seen[i] = true;
    if (p[i] < d[i].min || p[i] > d[i].max)
      throw InputError(f, "outside the domain [" + json_number(d[i].min).dump() + ", " +
                              json_number(d[i].max).dump() + "] of '" + d[i].name + "'");
    p[i] = wrap(d[i], p[i]);
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!seen[i]) throw InputError(member(field, d[i].name), "is required");
  return p;
}

// The keys of a "vote", "select" or "baseline" object: the name's, the parameters every entry
// of the catalogue declares, then `after`.
template <class Made>
std::vector<std::string_view> object_keys(const Catalogue<ObjectEntry<Made>>& c,
                                          std::string_view name,
                                          std::initializer_list<std::string_view> after = {}) {
  std::vector<std::string_view> keys{name};
  for (std::string_view k : parameter_keys(c))
    keys.push_back(k);
  keys.insert(keys.end(), after);
  return keys;
}

}  // namespace

VoteOptions read_vote_options(const json& v, const std::string& field, VoteOptions o,
                              const Registry& registry) {
  json_in::expect_object(v, field,
                         object_keys(registry.rules, "rule", {"tiebreak", "seed", "clones"}));
  if (v.contains("clones"))
    o.clones = parse_clones(json_in::string(v["clones"], member(field, "clones")),
                            member(field, "clones"));
  o.rule = read_object(registry.rules, v, "rule", member(field, "rule"), field, o.rule);
  if (v.contains("tiebreak"))
    o.tiebreak = parse_tie_break(json_in::string(v["tiebreak"], member(field, "tiebreak")),
                                 member(field, "tiebreak"));
  if (v.contains("seed")) o.seed = json_in::unsigned_integer(v["seed"], member(field, "seed"));
  return o;
}

ScenarioReader::ScenarioReader()
    : registry_(std::shared_ptr<const Registry>(&core_registry(), [](const Registry*) {})) {}

ScenarioReader::ScenarioReader(Registry registry)
    : registry_(std::make_shared<const Registry>(std::move(registry))) {}

Options ScenarioReader::read_options(const json& j, const std::string& field, Options o) const {
  auto f = [&](const char* key) { return field.empty() ? std::string(key) : member(field, key); };
  auto text = [&](const char* key) { return json_in::string(j[key], f(key)); };
  if (j.contains("alternatives"))
    o.alternatives = parse_alternative_form(text("alternatives"), f("alternatives"));
  if (j.contains("indifference"))
    o.indifference = parse_indifference(text("indifference"), f("indifference"));
  if (j.contains("before")) o.before = parse_before_vote(text("before"), f("before"));
  if (j.contains("median_whole_circle"))
    o.median_whole_circle =
        parse_whole_circle_median(text("median_whole_circle"), f("median_whole_circle"));
  if (j.contains("split")) o.split = parse_split(text("split"), f("split"));
  if (j.contains("fallback")) o.fallback = json_in::boolean(j["fallback"], f("fallback"));
  const Registry& r = *registry_;
  if (j.contains("baseline")) {
    const json& b = j["baseline"];
    const std::string bf = f("baseline");
    if (b.is_object()) {  // {"name": NAME, parameters...}
      json_in::expect_object(b, bf, object_keys(r.arbiters, "name"));
      o.baseline = read_object(r.arbiters, b, "name", member(bf, "name"), bf, o.baseline);
    } else if (const std::string name = json_in::string(b, bf); name.empty()) {
      o.baseline = nullptr;  // "": the vote
    } else {
      o.baseline = read_object(r.arbiters, json{{"name", name}}, "name", bf, bf, o.baseline);
    }
  }
  if (j.contains("agenda_cap")) {
    const std::uint64_t cap = json_in::unsigned_integer(j["agenda_cap"], f("agenda_cap"));
    if (cap == 0) throw InputError(f("agenda_cap"), "must be at least 1");
    o.agenda_cap = static_cast<std::size_t>(cap);
  }
  if (j.contains("preference")) {
    const json& p = j["preference"];
    const std::string pf = f("preference");
    json_in::expect_object(p, pf, {"measure", "combine", "scale"});
    auto ptext = [&](const char* key) { return json_in::string(p[key], member(pf, key)); };
    if (p.contains("measure"))
      o.preference.measure = parse_measure(ptext("measure"), member(pf, "measure"));
    if (p.contains("combine"))
      o.preference.combine = parse_combine(ptext("combine"), member(pf, "combine"));
    if (p.contains("scale")) o.preference.scale = parse_scale(ptext("scale"), member(pf, "scale"));
  }
  if (j.contains("vote")) o.vote = read_vote_options(j["vote"], f("vote"), o.vote, r);
  if (j.contains("select")) {
    const json& sel = j["select"];
    const std::string sf = f("select");
    json_in::expect_object(sel, sf, object_keys(r.selectors, "method"));
    o.select.method =
        read_object(r.selectors, sel, "method", member(sf, "method"), sf, o.select.method);
  }
  return o;
}

RestrictionPtr ScenarioReader::read_restriction(const std::shared_ptr<const Domain>& d,
                                                const json& j, const std::string& field) const {
  if (!j.is_object() || j.contains("keep") == j.contains("forbid"))
    throw InputError(field, "expected {\"keep\": {...}} or {\"forbid\": {...}}");
  json_in::expect_object(j, field, {"keep", "forbid", "soft"});
  const bool keep = j.contains("keep");
  const std::string f = member(field, keep ? "keep" : "forbid");
  const json& set = j[keep ? "keep" : "forbid"];
  const Catalogue<RestrictionKind>& kinds = registry_->restrictions;
  if (!set.is_object() || set.size() != 1)
    throw InputError(f, "expected an object with one restriction kind (" + kinds.names() + ")");
  const RestrictionKind* kind = kinds.find(set.begin().key());
  if (kind == nullptr)
    throw InputError(member(f, set.begin().key()),
                     "unknown restriction kind (expected one of: " + kinds.names() + ")");
  return kind->make(d, set.begin().value(), keep, member(f, kind->name));
}

Scenario ScenarioReader::parse(std::string_view text) const {
  return read(json_in::parse(text, "scenario"));
}

Scenario ScenarioReader::read(const json& j) const {
  json_in::expect_object(j, "",
                         {"domain", "current", "behaviors", "preference", "vote", "select", "split",
                          "method", "alternatives", "indifference", "before", "median_whole_circle",
                          "agenda_cap", "fallback", "baseline"});
  Scenario s;
  if (!j.contains("domain")) throw InputError("domain", "is required");
  s.domain = read_domain(j["domain"], "domain");
  const Domain& d = *s.domain;
  if (j.contains("method")) s.options = preset(json_in::string(j["method"], "method"), "method");
  s.options = read_options(j, "", s.options);
  if (j.contains("current")) s.current = read_current(d, j["current"], "current");

  if (!j.contains("behaviors")) throw InputError("behaviors", "is required");
  const json& bs = j["behaviors"];
  json_in::expect_array(bs, "behaviors");
  std::set<std::string, std::less<>> names;
  for (std::size_t b = 0; b < bs.size(); ++b) {
    const std::string f = element("behaviors", b);
    json_in::expect_object(bs[b], f, {"name", "propose", "restrict"});
    Behavior beh;
    if (!bs[b].contains("name")) throw InputError(member(f, "name"), "is required");
    beh.name = json_in::string(bs[b]["name"], member(f, "name"));
    if (beh.name.empty()) throw InputError(member(f, "name"), "must not be empty");
    if (!names.insert(beh.name).second)
      throw InputError(member(f, "name"), "duplicate behavior name '" + beh.name + "'");
    if (bs[b].contains("propose")) {
      const json& p = bs[b]["propose"];
      const std::string pf = member(f, "propose");
      if (p.is_array()) {  // several proposals (e.g. no-indiff-2's two bounds of an obstacle)
        for (std::size_t k = 0; k < p.size(); ++k)
          beh.proposals.push_back(Alternative::from_bounds(
              d, json_in::named_bounds(d, p[k], element(pf, k), true), element(pf, k)));
      } else {
        beh.proposals.push_back(
            Alternative::from_bounds(d, json_in::named_bounds(d, p, pf, true), pf));
      }
    }
    if (bs[b].contains("restrict")) {
      const json& rs = bs[b]["restrict"];
      const std::string rf = member(f, "restrict");
      json_in::expect_array(rs, rf);
      for (std::size_t r = 0; r < rs.size(); ++r) {
        beh.restrictions.push_back(read_restriction(s.domain, rs[r], element(rf, r)));
        double w = 0;  // hard
        if (rs[r].contains("soft")) {
          w = json_in::number(rs[r]["soft"], member(element(rf, r), "soft"));
          if (!(w > 0) || !std::isfinite(w))
            throw InputError(member(element(rf, r), "soft"), "must be a positive weight");
        }
        beh.soft.push_back(w);
      }
    }
    s.behaviors.push_back(std::move(beh));
  }
  return s;
}

ordered_json json_number(double v) {
  if (v == 0) return 0;  // also -0
  if (std::nearbyint(v) == v && std::fabs(v) < 9007199254740992.0)
    return static_cast<std::int64_t>(v);
  return v;
}

ordered_json to_json(const Scenario& s, const Decision& dec) {
  const Domain& d = *s.domain;
  ordered_json out;
  ordered_json agenda = ordered_json::array();
  for (std::size_t i = 0; i < dec.agenda.size(); ++i) {
    const AgendaItem& item = dec.agenda[i];
    const auto bounds = [&](const Box& b) {
      ordered_json h = ordered_json::object();
      for (std::size_t c = 0; c < d.size(); ++c)
        h[d[c].name] = {json_number(b[c].lo), json_number(b[c].hi)};
      return h;
    };
    agenda.push_back({{"id", i},
                      {"from", s.behaviors[item.behavior].name},
                      {"hull", bounds(item.hull)},
                      {"kind", std::string(item.region->kind())}});
    // A paving's hull is an outer one: what is proved lies within its inner hull (null: nothing
    // proved), the true hull between the two. Written only when they differ.
    const std::optional<Box> inner = item.region->inner_hull();
    if (!inner || *inner != item.hull)
      agenda.back()["inner_hull"] = inner ? bounds(*inner) : ordered_json(nullptr);
  }
  out["agenda"] = std::move(agenda);
  ordered_json ballots = ordered_json::array();
  for (std::size_t b = 0; b < dec.ballots.size(); ++b)
    ballots.push_back({{"behavior", s.behaviors[b].name}, {"order", dec.ballots[b].order()}});
  out["ballots"] = std::move(ballots);
  ordered_json scores = ordered_json::array();
  for (double v : dec.scores)
    scores.push_back(json_number(v));
  out["scores"] = std::move(scores);
  // The winner is an agenda entry: a baseline has neither (its action says whether it locked).
  if (!s.options.baseline)
    out["winner"] = dec.winner ? ordered_json(*dec.winner) : ordered_json(nullptr);
  if (dec.action) {
    ordered_json action = ordered_json::object();
    for (std::size_t c = 0; c < d.size(); ++c)
      action[d[c].name] = json_number((*dec.action)[c]);
    out["action"] = std::move(action);
  } else {
    out["action"] = nullptr;
  }
  ordered_json vetoes = ordered_json::array();
  for (const Veto& v : dec.vetoes)
    vetoes.push_back({{"behavior", s.behaviors[v.behavior].name},
                      {"restriction", v.restriction},
                      {"removed", v.removed}});
  out["vetoes"] = std::move(vetoes);
  if (dec.undecided > 0) out["undecided"] = dec.undecided;  // only a paving can leave any
  if (dec.fallback) out["fallback"] = true;
  if (s.options.baseline) out["baseline"] = std::string(s.options.baseline->name());
  return out;
}

}  // namespace intervote
