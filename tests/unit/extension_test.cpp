// A user's own voting rule, point selector, restriction kind and baseline, plugged into
// ActionSelector through Options and into the scenario reader through a registry; decisions
// computed by hand. Unknown names list what the registry holds, the user's entries included.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>

#include "intervote/arbiter/arbiter.hpp"
#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/io/registry.hpp"
#include "intervote/io/scenario.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/restriction/restriction.hpp"
#include "intervote/select/point_selector.hpp"
#include "intervote/vote/voting_rule.hpp"

namespace {

using namespace intervote;

// A dictator: the alternatives the ballot of behaviour `voter` ranks first score 1, the others
// 0; the most wins. (No dictator's ballot: everything ties at 0.)
class Dictator final : public VotingRule {
 public:
  explicit Dictator(std::int64_t voter) : voter_(voter) {
    if (voter < 0 || voter >= 1000000) throw InputError("voter", "must be in [0, 1e6)");
  }
  std::string_view name() const override { return "dictator"; }
  Parameters parameters() const override { return {{"voter", voter_}}; }
  bool lower_wins() const override { return false; }

 private:
  std::vector<double> tally(const Profile& p) const override {
    std::vector<double> s(p.alternatives, 0.0);
    const auto v = static_cast<std::size_t>(voter_);
    if (v < p.ballots.size() && p.ballots[v].groups() > 0)
      for (std::size_t a : p.ballots[v].group(0))
        s[a] = 1;
    return s;
  }
  std::int64_t voter_;
};

// The point at `fraction` of the hull on every component (lo + fraction * width), when the
// region holds it (the test's regions are boxes: always).
class FractionSelector final : public PointSelector {
 public:
  explicit FractionSelector(double fraction) : fraction_(fraction) {
    if (!(fraction >= 0 && fraction <= 1)) throw InputError("fraction", "must be in [0, 1]");
  }
  std::string_view name() const override { return "fraction"; }
  Parameters parameters() const override { return {{"fraction", fraction_}}; }
  std::optional<Point> select(const SelectionContext& ctx, Rng&) const override {
    Point p(ctx.hull.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      p[i] = ctx.hull[i].lo + fraction_ * (ctx.hull[i].hi - ctx.hull[i].lo);
    if (!ctx.region.contains(p)) return std::nullopt;
    return p;
  }

 private:
  double fraction_;
};

// Keeps the actions whose component i is at most `value`: a restriction kind of the user's,
// without the box capability (the pipeline applies it to regions like any other kind).
class Below final : public Restriction {
 public:
  Below(std::shared_ptr<const Domain> domain, std::size_t i, double value)
      : domain_(std::move(domain)), i_(i), value_(value) {}
  std::string_view kind() const override { return "below"; }
  RegionPtr apply(const RegionPtr& region) const override {
    Box kept = whole(*domain_);
    kept[i_].hi = value_;
    return region->keep(kept);
  }
  bool admits(const Point& x) const override { return x[i_] <= value_; }
  Verdict classify(const Box& b) const override {
    if (b[i_].hi <= value_) return Verdict::inside;
    return b[i_].lo > value_ ? Verdict::outside : Verdict::boundary;
  }

 private:
  std::shared_ptr<const Domain> domain_;
  std::size_t i_;
  double value_;
};

// The baseline that takes the midpoint of the first behaviour's first proposal.
class FirstWish final : public Arbiter {
 public:
  std::string_view name() const override { return "first-wish"; }
  std::optional<Point> decide(const std::shared_ptr<const Domain>& domain,
                              const std::vector<Behavior>& behaviors,
                              const std::optional<Point>&) const override {
    if (behaviors.empty() || behaviors[0].proposals.empty()) return std::nullopt;
    return midpoint(*domain, behaviors[0].proposals[0].box);
  }
};

// The core's registry with the four above, as a user registers them.
Registry user_registry() {
  Registry r = core_registry();
  r.rules.add(
      {"dictator",
       "the first choices of one behaviour's ballot win",
       {{"voter", std::int64_t{0}, "the dictator's index, in input order"}},
       [](const Parameters& p) { return std::make_shared<const Dictator>(p.integer("voter")); }});
  r.selectors.add({"fraction",
                   "the point at a fraction of the hull on every component",
                   {{"fraction", 0.5, "in [0, 1]"}},
                   [](const Parameters& p) {
                     return std::make_shared<const FractionSelector>(p.number("fraction"));
                   }});
  r.arbiters.add({"first-wish", "the first behaviour's wish", {}, [](const Parameters&) {
                    return std::make_shared<const FirstWish>();
                  }});
  r.restrictions.add({"below",
                      "a component at most a value",
                      {{"component", "the component's name"}, {"value", "the largest value kept"}},
                      [](const std::shared_ptr<const Domain>& d, const nlohmann::json& spec,
                         bool keep, const std::string& field) -> RestrictionPtr {
                        json_in::expect_object(spec, field, {"component", "value"});
                        for (const char* key : {"component", "value"})
                          if (!spec.contains(key))
                            throw InputError(member(field, key), "is required");
                        if (!keep) throw InputError(field, "keeps only");
                        const std::size_t i = d->index(
                            json_in::string(spec.at("component"), member(field, "component")),
                            member(field, "component"));
                        return std::make_shared<const Below>(
                            d, i, json_in::number(spec.at("value"), member(field, "value")));
                      }});
  return r;
}

const auto kLine = std::make_shared<const Domain>(std::vector<Component>{{"x", 0, 10, false}});

// A proposes [1, 3], B [6, 8] and keeps x <= 7, C [4, 5]. The agenda: A's [1, 3], B's [6, 7]
// (its restriction cuts its own proposal), C's [4, 5]. Hausdorff over the width 10: A measures
// them 0, 0.5, 0.3 (ballot 0 > 2 > 1); B 0.5, 0.1, 0.3 (1 > 2 > 0); C 0.3, 0.2, 0 (2 > 1 > 0).
std::vector<Behavior> behaviors() {
  auto alt = [](double lo, double hi) {
    return Alternative::from_bounds(*kLine, {{"x", {lo, hi}}});
  };
  return {{"A", {alt(1, 3)}, {}},
          {"B", {alt(6, 8)}, {std::make_shared<const Below>(kLine, 0, 7.0)}},
          {"C", {alt(4, 5)}, {}}};
}

const char* kScenario = R"({
  "domain": [{"name": "x", "min": 0, "max": 10}],
  "vote": {"rule": "dictator", "voter": 1, "tiebreak": "first"},
  "select": {"method": "fraction", "fraction": 0.25},
  "behaviors": [
    {"name": "A", "propose": {"x": [1, 3]}},
    {"name": "B", "propose": {"x": [6, 8]},
     "restrict": [{"keep": {"below": {"component": "x", "value": 7}}}]},
    {"name": "C", "propose": {"x": [4, 5]}}]})";

// B dictates: its first choice, agenda entry 1 ([6, 7]), scores 1 and the others 0; the
// fraction 0.25 of [6, 7] is 6.25.
void expect_dictated_by_b(const Decision& d) {
  ASSERT_EQ(d.agenda.size(), 3u);
  EXPECT_EQ(d.agenda[0].hull, (Box{{1, 3}}));
  EXPECT_EQ(d.agenda[1].hull, (Box{{6, 7}}));
  EXPECT_EQ(d.agenda[2].hull, (Box{{4, 5}}));
  ASSERT_EQ(d.ballots.size(), 3u);
  EXPECT_EQ(d.ballots[0].order(), (std::vector<std::vector<std::size_t>>{{0}, {2}, {1}}));
  EXPECT_EQ(d.ballots[1].order(), (std::vector<std::vector<std::size_t>>{{1}, {2}, {0}}));
  EXPECT_EQ(d.ballots[2].order(), (std::vector<std::vector<std::size_t>>{{2}, {1}, {0}}));
  EXPECT_EQ(d.scores, (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(d.winner, 1u);
  EXPECT_EQ(d.action, (Point{6.25}));
}

TEST(Extension, UserObjectsThroughOptions) {
  Options o;
  o.vote.rule = std::make_shared<const Dictator>(1);
  o.vote.tiebreak = TieBreak::first;
  o.select.method = std::make_shared<const FractionSelector>(0.25);
  expect_dictated_by_b(ActionSelector(kLine, o).decide(behaviors()));
  // Inverse Borda on the same ballots: 1+3+3 = 7, 3+1+2 = 6, 2+2+1 = 5: C's [4, 5] wins, and
  // the fraction selector takes 4.25.
  o.vote.rule = default_voting_rule();
  const Decision borda = ActionSelector(kLine, o).decide(behaviors());
  EXPECT_EQ(borda.scores, (std::vector<double>{7, 6, 5}));
  EXPECT_EQ(borda.action, (Point{4.25}));
  // A baseline of the user's decides instead of the vote: A's wish, the midpoint 2.
  o.baseline = std::make_shared<const FirstWish>();
  EXPECT_EQ(ActionSelector(kLine, o).decide(behaviors()).action, (Point{2}));
  // The constructors check their parameters.
  EXPECT_THROW(Dictator(-1), InputError);
  EXPECT_THROW(FractionSelector(2), InputError);
}

TEST(Extension, UserKindsThroughTheScenarioReader) {
  const ScenarioReader reader(user_registry());
  const Scenario s = reader.parse(kScenario);
  EXPECT_EQ(s.behaviors[1].restrictions[0]->kind(), "below");
  EXPECT_EQ(s.options.vote.rule->parameters(), (Parameters{{"voter", std::int64_t{1}}}));
  EXPECT_EQ(s.options.select.method->parameters(), (Parameters{{"fraction", 0.25}}));
  const Decision d = ActionSelector(s.domain, s.options).decide(s.behaviors, s.current);
  expect_dictated_by_b(d);
  EXPECT_EQ(to_json(s, d)["action"].dump(), R"({"x":6.25})");

  // Overriding a parameter alone keeps the rule: C dictates, entry 2 ([4, 5]), 4.25.
  const Options c =
      reader.read_options(nlohmann::json::parse(R"({"vote": {"voter": 2}})"), "", s.options);
  EXPECT_EQ(c.vote.rule->name(), "dictator");
  const Decision dc = ActionSelector(s.domain, c).decide(s.behaviors, s.current);
  EXPECT_EQ(dc.scores, (std::vector<double>{0, 0, 1}));
  EXPECT_EQ(dc.action, (Point{4.25}));
  // Keys of the options that are not the rule's keep the very object.
  const Options same = reader.read_options(
      nlohmann::json::parse(R"({"vote": {"tiebreak": "random"}})"), "", s.options);
  EXPECT_EQ(same.vote.rule, s.options.vote.rule);

  // The user's baseline by name.
  const Options b =
      reader.read_options(nlohmann::json::parse(R"({"baseline": "first-wish"})"), "", s.options);
  EXPECT_EQ(ActionSelector(s.domain, b).decide(s.behaviors, s.current).action, (Point{2}));
}

std::string error_of(const ScenarioReader& reader, const std::string& text) {
  try {
    reader.parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(Extension, UnknownNamesListTheRegisteredOnes) {
  const ScenarioReader reader(user_registry());
  const std::string s = kScenario;
  EXPECT_EQ(error_of(reader, with(s, R"("rule": "dictator")", R"("rule": "oligarch")")),
            "vote.rule: unknown voting rule 'oligarch' (inverse-borda, plurality, approval, "
            "range, copeland, schulze, kemeny, baldwin, nanson, dictator)");
  EXPECT_EQ(error_of(reader, with(s, R"("method": "fraction")", R"("method": "third")")),
            "select.method: unknown point selector 'third' (median, uniform, normal-current, "
            "closest-current, proposer, chebyshev, fraction)");
  EXPECT_EQ(error_of(reader, with(s, R"({"below")", R"({"above")")),
            "behaviors[1].restrict[0].keep.above: unknown restriction kind (expected one of: "
            "box, below)");
  EXPECT_EQ(error_of(reader, with(s, R"("voter": 1)", R"("voter": 1000000)")),
            "vote.voter: must be in [0, 1e6)");
  EXPECT_EQ(error_of(reader, with(s, R"("fraction": 0.25)", R"("fraction": 1.5)")),
            "select.fraction: must be in [0, 1]");
  EXPECT_EQ(error_of(reader, with(s, R"("value": 7)", R"("value": "seven")")),
            "behaviors[1].restrict[0].keep.below.value: expected a number, got string");
  // The core's registry knows none of them: the parameter key is not a vote key there.
  EXPECT_EQ(error_of(ScenarioReader{}, s),
            "vote.voter: unknown key (expected one of: rule, ties, approval, tiebreak, seed, "
            "clones)");
  EXPECT_EQ(error_of(ScenarioReader{}, with(s, R"("voter": 1, )", "")),
            "vote.rule: unknown voting rule 'dictator' (inverse-borda, plurality, approval, "
            "range, copeland, schulze, kemeny, baldwin, nanson)");
}

}  // namespace
