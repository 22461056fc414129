#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "intervote/detail/small_vector.hpp"

namespace intervote {

// Numbers the connected components of n parts, two parts being connected when `touch(i, j)`
// (i < j): label[i] is part i's component, components numbered in order of their first part.
// Returns the number of components. Parts are few: the union-find lives on the stack.
template <class Touch, class Labels>
std::size_t label_connected(std::size_t n, Touch&& touch, Labels& label) {
  boost::container::small_vector<std::size_t, 64> parent(n);
  for (std::size_t i = 0; i < n; ++i)
    parent[i] = i;
  auto root = [&](std::size_t i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (root(i) != root(j) && touch(i, j)) parent[root(j)] = root(i);
  label.assign(n, n);
  std::size_t components = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = root(i);
    if (label[r] == n) label[r] = components++;
    label[i] = label[r];
  }
  return components;
}

// The same components as groups of part indices, each in increasing order, groups ordered by
// their first part. Every region kind uses it for its pieces (closed sets that share a point are
// one piece).
std::vector<std::vector<std::size_t>> connected_groups(
    std::size_t n, const std::function<bool(std::size_t, std::size_t)>& touch);

}  // namespace intervote
