// Hostile values through the library API (docs/robustness.md), where JSON cannot carry them:
// NaN and infinities in boxes and current values, widths past the largest double, and the
// limits that bound a decision's size (the Joker product, the measures).
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>

#include "intervote/error.hpp"
#include "intervote/pipeline/action_selector.hpp"
#include "intervote/pipeline/propose.hpp"
#include "intervote/restriction/box_restriction.hpp"

namespace {

using namespace intervote;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

const auto kMotion = std::make_shared<const Domain>(
    std::vector<Component>{{"speed", 0, 3, false}, {"heading", 0, 360, true}});

// The field an InputError names, or "no error".
template <class F>
std::string field_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "no error";
}

template <class F>
std::string limit_of(F&& f) {
  try {
    f();
  } catch (const LimitError& e) {
    return e.what();
  }
  return "no error";
}

std::string numbered(char prefix, int k) {
  std::string s(1, prefix);
  s += std::to_string(k);
  return s;
}

Behavior proposing(const std::string& name, Box box) {
  Alternative a{std::move(box), Flags(2, false)};
  return {name, {a}, {}};
}

TEST(HostileInput, NonFiniteBoundsInABoxBuiltByHand) {
  const ActionSelector selector(kMotion, Options{});
  for (double bad : {kNaN, kInf, -kInf}) {
    EXPECT_EQ(field_of([&] {
                selector.decide(
                    {proposing("A", Box{{0, 1}, {0, 10}}), proposing("B", Box{{bad, 1}, {0, 10}})});
              }),
              "behaviors[1].propose[0].speed");
    EXPECT_EQ(field_of([&] {
                selector.decide({proposing("A", Box{{0, 1}, {0, bad}})});
              }),
              "behaviors[0].propose[0].heading");
    EXPECT_EQ(field_of([&] {
                BoxRestriction::from_bounds(kMotion, {{"speed", {0, bad}}},
                                            BoxRestriction::Mode::forbid, "r");
              }),
              "r.speed");
  }
}

TEST(HostileInput, NonFiniteCurrentValues) {
  const ActionSelector selector(kMotion, Options{});
  const std::vector<Behavior> bs{proposing("A", Box{{0, 1}, {0, 10}})};
  for (double bad : {kNaN, kInf, -kInf, 1e308}) {
    EXPECT_EQ(field_of([&] { selector.decide(bs, Point{bad, 0}); }), "current.speed");
    EXPECT_EQ(field_of([&] { selector.decide(bs, Point{1, bad}); }), "current.heading");
  }
  EXPECT_EQ(field_of([&] { selector.decide(bs, Point{1}); }), "current");
}

TEST(HostileInput, DomainWidthsPastTheLargestDouble) {
  const double max = std::numeric_limits<double>::max();
  EXPECT_EQ(field_of([&] { Domain({{"x", -max, max, false}}); }), "domain[0]");
  EXPECT_EQ(field_of([&] { Domain({{"x", -max / 2, max / 2, false}}); }), "no error");
  EXPECT_EQ(field_of([&] {
              Domain({{"x", 0, std::numeric_limits<double>::denorm_min(), true}});
            }),
            "no error");
}

TEST(HostileInput, JokerProductIsCappedBeforeItIsBuilt) {
  // Three speed values and four heading values: each speed-only proposal is completed with the
  // four headings, each heading-only one with the three speeds: 3 x 4 + 4 x 3 = 24 candidates.
  std::vector<Behavior> bs;
  for (int k = 0; k < 3; ++k)
    bs.push_back({numbered('s', k),
                  {Alternative::from_bounds(*kMotion, {{"speed", {k * 1.0, k * 1.0}}})},
                  {}});
  for (int k = 0; k < 4; ++k)
    bs.push_back({numbered('h', k),
                  {Alternative::from_bounds(*kMotion, {{"heading", {k * 90.0, k * 90.0}}})},
                  {}});
  auto run = [&](std::size_t cap) {
    return propose(*kMotion, bs, AlternativeForm::discrete, Indifference::joker, std::nullopt, cap)
        .candidates.size();
  };
  EXPECT_EQ(run(24), 24u);
  EXPECT_EQ(limit_of([&] { run(23); }),
            "agenda cap of 23 exceeded: the Joker product proposes more alternatives");
  EXPECT_EQ(limit_of([&] { run(1); }),
            "agenda cap of 1 exceeded: the Joker product proposes more alternatives");
}

TEST(HostileInput, MeasuresAreCappedBeforeTheyAreMade) {
  // 2049 behaviours, each proposing: 2049 x 2049 measures, past 2^22 = 2048 x 2048.
  ASSERT_EQ(kMaxMeasures, std::size_t{2048} * 2048);
  std::vector<Behavior> bs;
  for (int k = 0; k < 2049; ++k)
    bs.push_back(proposing(numbered('b', k), Box{{0, 1}, {0, 10}}));
  const ActionSelector selector(kMotion, Options{});
  EXPECT_EQ(limit_of([&] { selector.decide(bs); }),
            "measure cap of 4194304 exceeded: 2049 behaviors x 2049 agenda alternatives");
  // 2049 behaviours over one entry: 2049 measures, decided (every ballot has the one entry).
  for (std::size_t k = 1; k < bs.size(); ++k)
    bs[k].proposals.clear();
  const Decision d = selector.decide(bs);
  ASSERT_EQ(d.agenda.size(), 1u);
  EXPECT_EQ(d.ballots.size(), 2049u);
  EXPECT_EQ(d.winner, 0u);
}

}  // namespace
