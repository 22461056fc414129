#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace intervote {

class Rng;

// random: one of the best, drawn from the decision's generator (the paper); first: the lowest
// canonical index.
enum class TieBreak { random, first };

// The index of the best score (least if `lower_wins`), equal best scores broken by `tb`;
// nullopt when there are no scores.
std::optional<std::size_t> pick_winner(const std::vector<double>& scores, bool lower_wins,
                                       TieBreak tb, Rng& rng);

TieBreak parse_tie_break(std::string_view s, const std::string& field);
std::string_view to_string(TieBreak t);

}  // namespace intervote
