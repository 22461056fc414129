#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace intervote {

// The connected components of n parts, two parts being connected when `touch(i, j)` (i < j):
// groups of part indices, each in increasing order, groups ordered by their first part. Every
// region kind uses it for its pieces (closed sets that share a point are one piece).
std::vector<std::vector<std::size_t>> connected_groups(
    std::size_t n, const std::function<bool(std::size_t, std::size_t)>& touch);

}  // namespace intervote
