#include "repeat.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <vector>

#include "intervote/error.hpp"
#include "intervote/thread_clock.hpp"

namespace intervote::cli {

std::size_t parse_repeat(const std::string& text) {
  const std::string limit = std::to_string(kMaxRepeat);
  std::uint64_t v = 0;
  const char* begin = text.data() + (text.starts_with('-') ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(begin, end, v);
  if (r.ptr != end || (r.ec != std::errc{} && r.ec != std::errc::result_out_of_range))
    throw InputError("repeat", "'" + text + "' is not a whole number (give 1 to " + limit + ")");
  if (text.starts_with('-')) throw InputError("repeat", "must be at least 1, not " + text);
  if (r.ec == std::errc::result_out_of_range || v > kMaxRepeat)
    throw InputError("repeat", text + " is over the limit of " + limit + " repetitions");
  if (v == 0) throw InputError("repeat", "must be at least 1, not " + text);
  return static_cast<std::size_t>(v);
}

namespace {

// Bit for bit: -0 differs from 0, and a NaN equals the same NaN.
bool same(double a, double b);
bool same(const Interval& a, const Interval& b);
bool same(const Box& a, const Box& b);

template <class Range>
bool same_all(const Range& a, const Range& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const auto& x, const auto& y) { return same(x, y); });
}

bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same(const Interval& a, const Interval& b) {
  return same(a.lo, b.lo) && same(a.hi, b.hi);
}
bool same(const Box& a, const Box& b) {
  return same_all(a, b);
}

// What can be compared of two regions without an algebra of their own: kind, size, undecided
// pieces and, for a union of boxes, the boxes (the hull is compared by the caller).
bool same_region(const RegionPtr& a, const RegionPtr& b) {
  if (!a || !b) return !a && !b;
  if (a->kind() != b->kind() || a->size() != b->size() || a->undecided() != b->undecided())
    return false;
  const BoxList* x = a->as_boxes();
  const BoxList* y = b->as_boxes();
  if (!x || !y) return !x && !y;
  return same_all(*x, *y);
}

std::optional<std::string> first_agenda_difference(const std::vector<AgendaItem>& a,
                                                   const std::vector<AgendaItem>& b) {
  if (a.size() != b.size()) return "agenda (its size)";
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string field = element("agenda", i);
    if (a[i].behavior != b[i].behavior || a[i].proposal != b[i].proposal ||
        a[i].piece != b[i].piece)
      return field + " (its provenance)";
    if (!same(a[i].hull, b[i].hull)) return member(field, "hull");
    if (!same_region(a[i].region, b[i].region)) return member(field, "region");
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> first_difference(const Decision& a, const Decision& b) {
  if (auto f = first_agenda_difference(a.agenda, b.agenda)) return f;
  if (a.ballots.size() != b.ballots.size()) return "ballots (their number)";
  for (std::size_t i = 0; i < a.ballots.size(); ++i)
    if (a.ballots[i] != b.ballots[i]) return element("ballots", i);
  if (a.measures.size() != b.measures.size()) return "measures (their number)";
  for (std::size_t i = 0; i < a.measures.size(); ++i)
    if (!same_all(a.measures[i], b.measures[i])) return element("measures", i);
  if (a.scores.size() != b.scores.size()) return "scores (their number)";
  for (std::size_t i = 0; i < a.scores.size(); ++i)
    if (!same(a.scores[i], b.scores[i])) return element("scores", i);
  if (a.winner != b.winner) return "winner";
  if (a.action.has_value() != b.action.has_value() || (a.action && !same_all(*a.action, *b.action)))
    return "action";
  if (a.vetoes.size() != b.vetoes.size()) return "vetoes (their number)";
  for (std::size_t i = 0; i < a.vetoes.size(); ++i)
    if (a.vetoes[i].behavior != b.vetoes[i].behavior ||
        a.vetoes[i].restriction != b.vetoes[i].restriction ||
        a.vetoes[i].removed != b.vetoes[i].removed)
      return element("vetoes", i);
  if (a.undecided != b.undecided) return "undecided";
  if (a.fallback != b.fallback) return "fallback";
  return std::nullopt;
}

nlohmann::ordered_json time_decisions(const ActionSelector& selector, const Scenario& s,
                                      const Decision& reference, std::size_t times,
                                      Workspace& workspace) {
  const std::uint64_t seed = selector.options().vote.seed;
  std::vector<std::int64_t> ns;
  ns.reserve(times);
  for (std::size_t k = 1; k <= times; ++k) {
    const std::int64_t start = thread_cpu_ns();
    const Decision d = selector.decide(s.behaviors, s.current, seed, workspace);
    ns.push_back(thread_cpu_ns() - start);  // d is freed after: not part of the decision
    if (auto field = first_difference(reference, d))
      throw Error("decide --repeat: repetition " + std::to_string(k) + " of " +
                  std::to_string(times) + " differs from the decision printed, in " + *field +
                  " (a decision is meant to be the same every time: please report the input)");
  }
  // Summed and ranked in whole nanoseconds, so the figures print as the clock gave them.
  std::int64_t sum = 0;
  for (std::int64_t v : ns)
    sum += v;
  std::sort(ns.begin(), ns.end());
  const std::size_t mid = ns.size() / 2;
  const double median = ns.size() % 2 == 1
                            ? static_cast<double>(ns[mid])
                            : (static_cast<double>(ns[mid - 1]) + static_cast<double>(ns[mid])) / 2;
  const double mean = std::round(static_cast<double>(sum) / static_cast<double>(ns.size()));
  auto us = [](double v) { return json_number(v / 1e3); };
  return {{"decisions", times},
          {"cpu_us_mean", us(mean)},
          {"cpu_us_min", us(static_cast<double>(ns.front()))},
          {"cpu_us_median", us(median)}};
}

}  // namespace intervote::cli
