#include "intervote/vote/tie_break.hpp"

#include "intervote/error.hpp"
#include "intervote/random.hpp"

namespace intervote {

std::optional<std::size_t> pick_winner(const std::vector<double>& scores, bool lower_wins,
                                       TieBreak tb, Rng& rng) {
  if (scores.empty()) return std::nullopt;
  double best = scores[0];
  for (double s : scores)
    if (lower_wins ? s < best : s > best) best = s;
  // Scores are sums of (half-)integers: equal best scores compare exactly.
  std::size_t tied = 0, first = scores.size();
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (scores[i] == best) {
      if (tied++ == 0) first = i;
    }
  if (tb == TieBreak::first || tied == 1) return first;
  std::size_t k = rng.index(tied);
  for (std::size_t i = first; i < scores.size(); ++i)
    if (scores[i] == best && k-- == 0) return i;
  return first;  // not reached
}

TieBreak parse_tie_break(std::string_view s, const std::string& field) {
  if (s == "random") return TieBreak::random;
  if (s == "first") return TieBreak::first;
  throw InputError(field, "unknown tie-break '" + std::string(s) + "' (random, first)");
}

std::string_view to_string(TieBreak t) {
  return t == TieBreak::random ? "random" : "first";
}

}  // namespace intervote
