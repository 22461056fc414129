// The box-equivalence property: random scenarios whose box restrictions are rewritten as
// half-spaces, one per bound (in random but exact forms: a x <= b, -a x >= -b, scaled by powers
// of two, with zero coefficients on other components), decide bit for bit as the box path:
// the same JSON output (agenda, hulls, ballots, scores, winner, action, vetoes).

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "intervote/builtins.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "test_gen.hpp"

namespace {

using nlohmann::json;

using intervote::test_support::Gen;

struct Comp {
  std::string name;
  double min, max;
  bool circular;
};

// A value on a grid of quarters (so bounds meet and boundaries are hit), now and then any.
double value(Gen& g, double lo, double hi) {
  if (g.chance(0.2)) return lo + (hi - lo) * g.u();
  const long a = static_cast<long>(std::ceil(lo * 4)), b = static_cast<long>(std::floor(hi * 4));
  if (a > b) return lo;
  return static_cast<double>(g.integer(a, b)) / 4;
}

// An interval of the component; a restriction's (`reach` > 0) is at most 60 % of its width and
// may reach past a linear component's bounds.
json interval(Gen& g, const Comp& c, double reach) {
  const double w = c.max - c.min;
  double lo = value(g, c.min - reach * w, c.max);
  double hi = value(g, lo, reach > 0 ? std::max(lo, lo + 0.6 * w * g.u()) : c.max);
  if (c.circular) {
    lo = std::max(lo, c.min);
    hi = std::min(std::max(hi, lo), c.max);
  }
  if (g.chance(0.05)) hi = lo;
  return json::array({lo, hi});
}

// One bound as a half-space in an exact random form.
json half_space(Gen& g, const std::vector<Comp>& cs, std::size_t k, double bound, bool upper) {
  const double scale = std::ldexp(1.0, static_cast<int>(g.integer(-3, 3)));
  json a = json::object();
  for (std::size_t j = 0; j < cs.size(); ++j)
    if (j != k && g.chance(0.15)) a[cs[j].name] = 0;
  const bool flip = g.chance(0.5);  // written as >= with the signs flipped
  const double s = (upper ? 1.0 : -1.0) * (flip ? -1.0 : 1.0) * scale;
  a[cs[k].name] = s;
  json h{{"a", a}};
  h[flip ? "ge" : "le"] = s * bound;
  return h;
}

TEST(LinearCrossPath, BoxEquivalentScenariosDecideBitForBit) {
  const intervote::ScenarioReader reader(intervote::builtin_registry());
  const char* methods[] = {"no-indiff-1", "product", "median-before", "median-after",
                           "one-of-result"};
  const char* selectors[] = {"median",         "uniform",   "closest-current",
                             "normal-current", "chebyshev", "proposer"};
  int compared = 0, locked = 0, split = 0;
  for (std::uint64_t seed = 1; seed <= 1200; ++seed) {
    Gen g(seed * 7919);
    std::vector<Comp> cs;
    const long n = g.integer(2, 4);
    for (long k = 0; k < n; ++k) {
      const std::string name = "c" + std::to_string(k);
      if (g.chance(0.4))
        cs.push_back({name, g.chance(0.5) ? 0.0 : -180.0, 0, true}),
            cs.back().max = cs.back().min + 360;
      else
        cs.push_back({name, static_cast<double>(g.integer(-4, 2)), 0, false}),
            cs.back().max = cs.back().min + static_cast<double>(g.integer(2, 8));
    }
    json domain = json::array(), current = json::object();
    for (const Comp& c : cs) {
      domain.push_back(
          {{"name", c.name}, {"min", c.min}, {"max", c.max}, {"circular", c.circular}});
      double x = value(g, c.min, c.max);
      if (c.circular && x >= c.max) x = c.min;
      current[c.name] = x;
    }
    json box_behaviors = json::array(), linear_behaviors = json::array();
    const long nb = g.integer(2, 5);
    for (long b = 0; b < nb; ++b) {
      json beh{{"name", "B" + std::to_string(b)}};
      if (g.chance(0.85)) {
        json prop = json::object();
        for (const Comp& c : cs)
          if (g.chance(0.6)) prop[c.name] = g.chance(0.15) ? json("any") : interval(g, c, 0);
        beh["propose"] = prop;
      }
      json box_restrict = json::array(), linear_restrict = json::array();
      const long nr = g.integer(0, 2);
      for (long r = 0; r < nr; ++r) {
        const bool keep = g.chance(0.2);
        json box = json::object(), halves = json::array();
        for (std::size_t k = 0; k < cs.size(); ++k) {
          if (!g.chance(0.55)) continue;
          const json v = interval(g, cs[k], 0.25);
          box[cs[k].name] = v;
          halves.push_back(half_space(g, cs, k, v[0].get<double>(), false));
          halves.push_back(half_space(g, cs, k, v[1].get<double>(), true));
        }
        if (halves.empty()) continue;
        // Half-spaces in any order: the set is their conjunction.
        std::vector<json> hs(halves.begin(), halves.end());
        for (std::size_t i = hs.size(); i > 1; --i)
          std::swap(hs[i - 1],
                    hs[static_cast<std::size_t>(g.integer(0, static_cast<long>(i) - 1))]);
        const char* mode = keep ? "keep" : "forbid";
        box_restrict.push_back({{mode, {{"box", box}}}});
        linear_restrict.push_back({{mode, {{"linear", hs}}}});
      }
      json lb = beh;
      if (!box_restrict.empty()) {
        beh["restrict"] = box_restrict;
        lb["restrict"] = linear_restrict;
      }
      box_behaviors.push_back(beh);
      linear_behaviors.push_back(lb);
    }
    json base{{"domain", domain},
              {"current", current},
              {"method", methods[g.integer(0, 4)]},
              {"vote", {{"seed", g.integer(0, 1000)}}}};
    if (g.chance(0.5)) base["select"] = {{"method", selectors[g.integer(0, 5)]}};
    json sb = base, sl = base;
    sb["behaviors"] = box_behaviors;
    sl["behaviors"] = linear_behaviors;
    SCOPED_TRACE("seed " + std::to_string(seed) + "\n" + sl.dump());
    const intervote::Scenario a = reader.read(sb), b = reader.read(sl);
    const intervote::ActionSelector sa(a.domain, a.options), sbl(b.domain, b.options);
    const intervote::Decision da = sa.decide(a.behaviors, a.current);
    const intervote::Decision db = sbl.decide(b.behaviors, b.current);
    const std::string ja = intervote::to_json(a, da).dump(), jb = intervote::to_json(b, db).dump();
    ASSERT_EQ(ja, jb);
    ++compared;
    if (!da.winner) ++locked;
    if (da.agenda.size() > static_cast<std::size_t>(nb)) ++split;
  }
  EXPECT_EQ(compared, 1200);
  // The generator reaches locked and split decisions (not only trivial ones).
  EXPECT_GT(locked, 20);
  EXPECT_GT(split, 100);
  std::cout << compared << " decisions, " << locked << " locked, " << split << " split\n";
}

}  // namespace
