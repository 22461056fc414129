#pragma once

#include <cstddef>
#include <optional>
#include <utility>

#include "intervote/geometry/domain.hpp"

namespace intervote::sim {

// The smoothness of a run's path (docs/simulator.md): the mean absolute heading change between
// consecutive moves, geodesic on the heading's circle (350 then 10 is a change of 20).
class Smoothness {
 public:
  explicit Smoothness(Component heading) : heading_(std::move(heading)) {}

  // One move along `heading`. Call it for the moves only (a step that was not locked, at a
  // speed above 0): locked steps and moves at speed 0 leave the path where it was.
  void add_move(double heading);
  // The mean change; none before the second move.
  std::optional<double> value() const;

 private:
  Component heading_;
  std::optional<double> last_;
  double sum_ = 0;
  std::size_t changes_ = 0;
};

}  // namespace intervote::sim
