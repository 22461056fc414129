#include "intervote/region/connected.hpp"

namespace intervote {

std::vector<std::vector<std::size_t>> connected_groups(
    std::size_t n, const std::function<bool(std::size_t, std::size_t)>& touch) {
  boost::container::small_vector<std::size_t, 16> label;
  std::vector<std::vector<std::size_t>> groups(label_connected(n, touch, label));
  for (std::size_t i = 0; i < n; ++i)
    groups[label[i]].push_back(i);
  return groups;
}

}  // namespace intervote
