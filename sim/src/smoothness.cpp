#include "intervote/sim/smoothness.hpp"

#include "intervote/geometry/interval.hpp"

namespace intervote::sim {

void Smoothness::add_move(double heading) {
  if (last_) {
    sum_ += intervote::distance(heading_, *last_, heading);  // geodesic on the circle
    ++changes_;
  }
  last_ = heading;
}

std::optional<double> Smoothness::value() const {
  if (changes_ == 0) return std::nullopt;
  return sum_ / static_cast<double>(changes_);
}

}  // namespace intervote::sim
