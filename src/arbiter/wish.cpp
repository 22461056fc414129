#include <cmath>
#include <numbers>

#include "intervote/arbiter/arbiters.hpp"

namespace intervote {

namespace detail {

std::optional<double> wish(const Domain& d, const Behavior& b, std::size_t i) {
  if (b.proposals.empty()) return std::nullopt;
  const Alternative& a = b.proposals.front();
  if (i < a.indifferent.size() && a.indifferent[i]) return std::nullopt;
  return midpoint(d[i], a.box[i]);
}

Point fused_wish(const Domain& d, const std::vector<Behavior>& behaviors,
                 const std::optional<Point>& current) {
  Point x(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Component& c = d[i];
    double sum = 0, sx = 0, sy = 0, n = 0;
    for (const Behavior& b : behaviors)
      if (const auto w = wish(d, b, i)) {
        const double t = (*w - c.min) / c.width() * 2 * std::numbers::pi;
        sum += *w;
        sx += std::cos(t);
        sy += std::sin(t);
        n += 1;
      }
    if (n == 0) {
      x[i] = current ? (*current)[i] : midpoint(c, Interval{c.min, c.max});
    } else if (!c.circular) {
      x[i] = sum / n;
    } else if (sx * sx + sy * sy < 1e-24) {
      x[i] = current ? (*current)[i] : sum / n;  // the wishes cancel out: no direction
    } else {
      double t = std::atan2(sy, sx) / (2 * std::numbers::pi);
      if (t < 0) t += 1;
      x[i] = wrap(c, c.min + t * c.width());
    }
  }
  return x;
}

}  // namespace detail

}  // namespace intervote
