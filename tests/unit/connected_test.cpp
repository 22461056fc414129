// Connected groups of parts with hulls (region/connected.hpp): the sweep gives exactly the
// groups of the pairwise version (same labels, same order), and asks touch() only about parts
// whose hulls meet; seam cases worked out by hand.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "intervote/geometry/box.hpp"
#include "intervote/region/connected.hpp"

namespace {

using intervote::Box;
using intervote::Component;
using intervote::Domain;
using intervote::Interval;
using Groups = std::vector<std::vector<std::size_t>>;

const auto kAlways = [](std::size_t, std::size_t) { return true; };

// Arcs of 4 degrees 9 degrees apart ([0, 4], [9, 13], ..., [351, 355]), then `last`: 41 parts,
// enough for the sweep.
std::vector<Box> arcs_and(Interval last) {
  std::vector<Box> hulls;
  hulls.reserve(41);
  for (int k = 0; k < 40; ++k)
    hulls.push_back({{9.0 * k, 9.0 * k + 4}});
  hulls.push_back({last});
  return hulls;
}

TEST(ConnectedGroups, ArcEndingOnTheSeamJoinsTheFirstAndTheLast) {
  const Domain d({{"h", 0, 360, true}});
  // [355, 360] meets [351, 355] at 355 and [0, 4] at 360, the seam.
  Groups expected{{0, 39, 40}};
  for (std::size_t k = 1; k < 39; ++k)
    expected.push_back({k});
  EXPECT_EQ(intervote::connected_groups(d, arcs_and({355, 360}), kAlways), expected);
  // The same through the seam: [355, 2].
  EXPECT_EQ(intervote::connected_groups(d, arcs_and({355, 2}), kAlways), expected);
  // [355, 359.5] stops short of it.
  Groups apart;
  for (std::size_t k = 0; k < 39; ++k)
    apart.push_back({k});
  apart.push_back({39, 40});
  EXPECT_EQ(intervote::connected_groups(d, arcs_and({355, 359.5}), kAlways), apart);
}

TEST(ConnectedGroups, TouchIsAskedOnlyAboutHullsThatMeet) {
  const Domain d({{"h", 0, 360, true}});
  const std::vector<Box> hulls = arcs_and({355, 360});
  std::vector<std::pair<std::size_t, std::size_t>> asked;
  const Groups g = intervote::connected_groups(d, hulls, [&](std::size_t i, std::size_t j) {
    asked.emplace_back(i, j);
    return false;
  });
  EXPECT_EQ(g.size(), hulls.size());
  // Only [0, 4] and [351, 355] meet [355, 360].
  std::sort(asked.begin(), asked.end());
  EXPECT_EQ(asked, (std::vector<std::pair<std::size_t, std::size_t>>{{0, 40}, {39, 40}}));
}

// A random interval on c: bounds on a grid of 1/8 of its width (so that boxes often share a
// face or a corner), up to 2/8 wide; on a circle arcs through the seam, now and then the whole
// circle or (on [0, max)) an end a hair past the seam.
Interval random_interval(std::mt19937_64& rng, const Component& c) {
  const double step = c.width() / 8;
  const double lo = c.min + step * static_cast<double>(rng() % 8);
  double hi = lo + step * static_cast<double>(rng() % 3);
  if (!c.circular) return {lo, std::min(hi, c.max)};
  if (rng() % 16 == 0) return {c.min, c.max};
  if (c.min == 0 && rng() % 8 == 0) return {lo, 1e-300};  // a hair past the seam
  return {lo, hi > c.max ? hi - c.width() : hi};
}

TEST(ConnectedGroups, SweepGivesThePairwiseGroups) {
  std::mt19937_64 rng(20261217);
  std::size_t sets = 0, swept = 0;
  for (int round = 0; round < 600; ++round) {
    std::vector<Component> cs;
    const std::size_t dims = 1 + rng() % 3;
    for (std::size_t k = 0; k < dims; ++k) {
      const double min = k == 0 ? 0.0 : -16.0;
      cs.push_back(
          {"c" + std::to_string(k), min, min + 4 + static_cast<double>(rng() % 8), rng() % 2 == 0});
    }
    const Domain d(cs);
    std::vector<Box> hulls(1 + rng() % 120);
    for (Box& b : hulls)
      for (std::size_t k = 0; k < dims; ++k)
        b.push_back(random_interval(rng, d[k]));
    const std::uint64_t salt = rng();
    // Some pairs whose hulls meet do not touch.
    auto touch = [&](std::size_t i, std::size_t j) { return (i * 31 + j * 17 + salt) % 5 != 0; };
    for (const bool all : {true, false}) {
      bool asked_apart = false;
      const Groups got = intervote::connected_groups(d, hulls, [&](std::size_t i, std::size_t j) {
        asked_apart = asked_apart || i >= j || !intervote::intersects(d, hulls[i], hulls[j]);
        return all || touch(i, j);
      });
      const Groups pairwise =
          intervote::connected_groups(hulls.size(), [&](std::size_t i, std::size_t j) {
            return intervote::intersects(d, hulls[i], hulls[j]) && (all || touch(i, j));
          });
      ASSERT_EQ(got, pairwise) << "round " << round << ", " << hulls.size() << " parts";
      EXPECT_FALSE(asked_apart) << "round " << round;
    }
    ++sets;
    swept += hulls.size() >= 32;
  }
  EXPECT_GT(swept, sets / 2);  // most sets go through the sweep
}

}  // namespace
