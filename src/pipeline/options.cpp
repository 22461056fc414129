#include "intervote/pipeline/options.hpp"

#include "intervote/error.hpp"

namespace intervote {

std::vector<std::string_view> preset_names() {
  return {"no-indiff-1",   "no-indiff-2",  "product",
          "median-before", "median-after", "one-of-result"};
}

Options preset(std::string_view name, const std::string& field) {
  Options o;
  // The paper compares intervals with the dissemblance index (§4.2); on discrete values every
  // measure ranks alike.
  o.preference.measure = Measure::dissemblance;
  o.vote.tiebreak = TieBreak::random;
  if (name == "no-indiff-1" || name == "no-indiff-2") {
    // no-indiff-2 differs only in what AvoidObstacle proposes (two alternatives).
    o.alternatives = AlternativeForm::discrete;
    o.indifference = Indifference::current;
  } else if (name == "product") {
    o.alternatives = AlternativeForm::discrete;
    o.indifference = Indifference::joker;
  } else if (name == "median-before") {
    o.before = BeforeVote::median;
  } else if (name == "median-after") {
    o.select.method = "median";
  } else if (name == "one-of-result") {
    o.select.method = "normal-current";
  } else {
    std::string known;
    for (auto n : preset_names())
      known += (known.empty() ? "" : ", ") + std::string(n);
    throw InputError(field, "unknown method '" + std::string(name) + "' (" + known + ")");
  }
  return o;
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

}  // namespace intervote
