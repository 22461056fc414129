#include "intervote/pipeline/options.hpp"

#include "intervote/error.hpp"
#include "intervote/select/point_selectors.hpp"
#include "intervote/vote/inverse_borda.hpp"

namespace intervote {

std::shared_ptr<const VotingRule> default_voting_rule() {
  static const std::shared_ptr<const VotingRule> rule = std::make_shared<const InverseBorda>();
  return rule;
}

std::shared_ptr<const PointSelector> default_point_selector() {
  static const std::shared_ptr<const PointSelector> median =
      std::make_shared<const MedianSelector>();
  return median;
}

namespace {

// The paper's methods (Table 2), each what it changes of the common options.
struct Preset {
  std::string_view name;
  void (*apply)(Options& o);
};

constexpr Preset kPresets[] = {
    // no-indiff-2 differs only in what AvoidObstacle proposes (two alternatives).
    {"no-indiff-1",
     [](Options& o) {
       o.alternatives = AlternativeForm::discrete;
       o.indifference = Indifference::current;
     }},
    {"no-indiff-2",
     [](Options& o) {
       o.alternatives = AlternativeForm::discrete;
       o.indifference = Indifference::current;
     }},
    {"product",
     [](Options& o) {
       o.alternatives = AlternativeForm::discrete;
       o.indifference = Indifference::joker;
     }},
    {"median-before", [](Options& o) { o.before = BeforeVote::median; }},
    {"median-after", [](Options& o) { o.select.method = default_point_selector(); }},
    {"one-of-result",
     [](Options& o) { o.select.method = std::make_shared<const NormalCurrentSelector>(); }},
};

}  // namespace

std::vector<std::string_view> preset_names() {
  std::vector<std::string_view> out;
  for (const Preset& p : kPresets)
    out.push_back(p.name);
  return out;
}

Options preset(std::string_view name, const std::string& field) {
  Options o;
  // The paper compares intervals with the dissemblance index (§4.2); on discrete values every
  // measure ranks alike.
  o.preference.measure = Measure::dissemblance;
  o.vote.tiebreak = TieBreak::random;
  for (const Preset& p : kPresets)
    if (p.name == name) {
      p.apply(o);
      return o;
    }
  std::string known;
  for (const Preset& p : kPresets)
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  throw InputError(field, "unknown method '" + std::string(name) + "' (" + known + ")");
}

namespace {
[[noreturn]] void unknown(const std::string& field, std::string_view what, std::string_view s,
                          std::string_view known) {
  throw InputError(field, "unknown " + std::string(what) + " '" + std::string(s) + "' (" +
                              std::string(known) + ")");
}
}  // namespace

SplitPolicy parse_split(std::string_view s, const std::string& field) {
  if (s == "pieces") return SplitPolicy::pieces;
  if (s == "boxes") return SplitPolicy::boxes;
  if (s == "whole") return SplitPolicy::whole;
  if (s == "best-piece") return SplitPolicy::best_piece;
  unknown(field, "split policy", s, "pieces, boxes, whole, best-piece");
}

AlternativeForm parse_alternative_form(std::string_view s, const std::string& field) {
  if (s == "intervals") return AlternativeForm::intervals;
  if (s == "discrete") return AlternativeForm::discrete;
  unknown(field, "alternative form", s, "intervals, discrete");
}

Indifference parse_indifference(std::string_view s, const std::string& field) {
  if (s == "domain") return Indifference::domain;
  if (s == "current") return Indifference::current;
  if (s == "joker") return Indifference::joker;
  unknown(field, "indifference", s, "domain, current, joker");
}

BeforeVote parse_before_vote(std::string_view s, const std::string& field) {
  if (s == "none") return BeforeVote::none;
  if (s == "median") return BeforeVote::median;
  unknown(field, "before-vote transform", s, "none, median");
}

WholeCircleMedian parse_whole_circle_median(std::string_view s, const std::string& field) {
  if (s == "midpoint") return WholeCircleMedian::midpoint;
  if (s == "current") return WholeCircleMedian::current;
  unknown(field, "whole-circle median", s, "midpoint, current");
}

std::string_view to_string(SplitPolicy p) {
  switch (p) {
    case SplitPolicy::pieces:
      return "pieces";
    case SplitPolicy::boxes:
      return "boxes";
    case SplitPolicy::whole:
      return "whole";
    case SplitPolicy::best_piece:
      return "best-piece";
  }
  return "?";
}

std::string_view to_string(AlternativeForm f) {
  return f == AlternativeForm::intervals ? "intervals" : "discrete";
}

std::string_view to_string(Indifference i) {
  switch (i) {
    case Indifference::domain:
      return "domain";
    case Indifference::current:
      return "current";
    case Indifference::joker:
      return "joker";
  }
  return "?";
}

std::string_view to_string(BeforeVote b) {
  return b == BeforeVote::none ? "none" : "median";
}

std::string_view to_string(WholeCircleMedian m) {
  return m == WholeCircleMedian::midpoint ? "midpoint" : "current";
}

}  // namespace intervote
