// The action space (docs/design.md §2): named components, linear or circular; bad domains throw.

#include <gtest/gtest.h>

#include <limits>

#include "intervote/error.hpp"
#include "intervote/geometry/domain.hpp"
#include "intervote/pipeline/alternative.hpp"

namespace {

using intervote::Component;
using intervote::Domain;
using intervote::InputError;

TEST(Domain, FindsComponentsByName) {
  const Domain d({{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  EXPECT_EQ(d.size(), 2u);
  EXPECT_EQ(d.find("heading"), 1u);
  EXPECT_FALSE(d.find("turn").has_value());
  EXPECT_EQ(d.index("speed", "f"), 0u);
  EXPECT_THROW(d.index("turn", "f"), InputError);
  EXPECT_EQ(d[1].width(), 360);
  EXPECT_TRUE(d[1].circular);
}

TEST(Domain, BadDomainsThrow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Domain(std::vector<Component>{}), InputError);
  EXPECT_THROW(Domain({{"", 0, 1, false}}), InputError);
  EXPECT_THROW(Domain({{"x", 0, 1, false}, {"x", 0, 2, false}}), InputError);
  EXPECT_THROW(Domain({{"x", 1, 1, false}}), InputError);
  EXPECT_THROW(Domain({{"x", 2, 1, false}}), InputError);
  EXPECT_THROW(Domain({{"x", nan, 1, false}}), InputError);
  EXPECT_THROW(Domain({{"x", 0, inf, false}}), InputError);
}

TEST(Alternative, AnyAndFromBounds) {
  const Domain d({{"speed", 0, 3, false}, {"heading", 0, 360, true}});
  const auto any = intervote::Alternative::any(d);
  EXPECT_EQ(any.box, (intervote::Box{{0, 3}, {0, 360}}));
  EXPECT_EQ(any.indifferent, (intervote::Flags{true, true}));
  const auto a = intervote::Alternative::from_bounds(d, {{"heading", {350, 10}}});
  EXPECT_EQ(a.box, (intervote::Box{{0, 3}, {350, 10}}));
  EXPECT_EQ(a.indifferent, (intervote::Flags{true, false}));
  EXPECT_THROW(intervote::Alternative::from_bounds(d, {{"heading", {1, 2}}, {"heading", {3, 4}}}),
               InputError);
}

}  // namespace
