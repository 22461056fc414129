#include "plane_view.hpp"

#include <cmath>
#include <numbers>

#include "svg.hpp"

namespace intervote::draw::detail {

PlaneView::PlaneView(const Domain& d, std::size_t u, std::size_t v, double cx, double cy, double r)
    : u_(u),
      v_(v),
      cu_(d[u]),
      cv_(d[v]),
      polar_(cu_.circular != cv_.circular),
      cx_(cx),
      cy_(cy),
      r_(r) {
  angle_is_u_ = polar_ && cu_.circular;
}

std::array<double, 2> PlaneView::at(const UV& p) const {
  if (!polar_)
    return {cx_ - r_ + 2 * r_ * (p[0] - cu_.min) / cu_.width(),
            cy_ + r_ - 2 * r_ * (p[1] - cv_.min) / cv_.width()};
  const Component& ca = angle_is_u_ ? cu_ : cv_;
  const Component& cr = angle_is_u_ ? cv_ : cu_;
  const double a = angle_is_u_ ? p[0] : p[1];
  const double s = angle_is_u_ ? p[1] : p[0];
  const double theta = 2 * std::numbers::pi * (a - ca.min) / ca.width();
  const double rho = r_ * (s - cr.min) / cr.width();
  return {cx_ + rho * std::sin(theta), cy_ - rho * std::cos(theta)};
}

std::string PlaneView::path(const std::vector<UVRing>& rings) const {
  std::string d;
  for (const UVRing& ring : rings) {
    if (ring.empty()) continue;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const UV& a = ring[k];
      const UV& b = ring[(k + 1) % ring.size()];
      // In polar an edge is followed in steps of at most 4 degrees of the angle (a chord then
      // departs from the arc by under 0.3 % of its radius); points to a tenth of a pixel.
      int steps = 1;
      if (polar_) {
        const Component& ca = angle_is_u_ ? cu_ : cv_;
        const double da = std::fabs((angle_is_u_ ? b[0] - a[0] : b[1] - a[1]) / ca.width());
        steps = std::max(1, static_cast<int>(std::ceil(da * 90)));
      }
      if (k == 0) {
        const auto p = at(a);
        d += "M" + num(p[0], 1) + " " + num(p[1], 1);
      }
      if (ring.size() == 1) break;
      const int last = k + 1 == ring.size() ? steps - 1 : steps;  // Z closes the last edge
      for (int i = 1; i <= last; ++i) {
        const double t = static_cast<double>(i) / steps;
        const auto p = at({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        d += "L" + num(p[0], 1) + " " + num(p[1], 1);
      }
    }
    d += "Z";
  }
  return d;
}

namespace {

// An interval of one component as spans of plain numbers lo <= hi: an arc through the seam
// runs on past max (polar) or is cut at the seam (Cartesian).
std::vector<std::array<double, 2>> spans(const Component& c, const Interval& i, bool run_on) {
  if (!c.circular || i.lo <= i.hi) return {{i.lo, i.hi}};
  if (run_on) return {{i.lo, i.hi + c.width()}};
  return {{i.lo, c.max}, {c.min, i.hi}};
}

}  // namespace

std::vector<UVRing> PlaneView::rings(const Box& b) const {
  std::vector<UVRing> out;
  for (const auto& x : spans(cu_, b[u_], polar_))
    for (const auto& y : spans(cv_, b[v_], polar_))
      out.push_back({{x[0], y[0]}, {x[1], y[0]}, {x[1], y[1]}, {x[0], y[1]}});
  return out;
}

std::string PlaneView::outline() const {
  if (polar_)
    return "M" + num(cx_ - r_) + " " + num(cy_) + "a" + num(r_) + " " + num(r_) + " 0 1 0 " +
           num(2 * r_) + " 0a" + num(r_) + " " + num(r_) + " 0 1 0 " + num(-2 * r_) + " 0Z";
  return "M" + num(cx_ - r_) + " " + num(cy_ - r_) + "h" + num(2 * r_) + "v" + num(2 * r_) + "h" +
         num(-2 * r_) + "Z";
}

namespace {

// About five round tick values over [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
    out.push_back(std::fabs(t) < step * 1e-9 ? 0 : t);
  return out;
}

std::string text(double x, double y, const std::string& s, const char* anchor,
                 const char* extra = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\"" + extra +
         ">" + escape(s) + "</text>\n";
}

}  // namespace

std::string PlaneView::axes() const {
  std::string s = "<g class=\"axes\" fill=\"none\" stroke=\"#bbb\" stroke-width=\"0.6\">\n";
  std::string labels = "<g class=\"axis-labels\" font-size=\"11\" fill=\"#333\">\n";
  if (polar_) {
    const Component& ca = angle_is_u_ ? cu_ : cv_;
    const Component& cr = angle_is_u_ ? cv_ : cu_;
    for (double t : ticks(cr.min, cr.max)) {
      const double rho = r_ * (t - cr.min) / cr.width();
      if (rho <= 0) continue;
      s += "<circle cx=\"" + num(cx_) + "\" cy=\"" + num(cy_) + "\" r=\"" + num(rho) + "\"/>\n";
      // Along a ray between two spokes, clear of the angle labels.
      const double th = 2 * std::numbers::pi * 5 / 16;
      labels += text(cx_ + rho * std::sin(th) + 2, cy_ - rho * std::cos(th) - 3, label(t), "start",
                     " fill-opacity=\"0.8\"");
    }
    for (int k = 0; k < 8; ++k) {  // spokes every eighth of the circle
      const double a = ca.min + ca.width() * k / 8;
      const auto p = at(angle_is_u_ ? UV{a, cr.max} : UV{cr.max, a});
      s += "<line x1=\"" + num(cx_) + "\" y1=\"" + num(cy_) + "\" x2=\"" + num(p[0]) + "\" y2=\"" +
           num(p[1]) + "\"/>\n";
      const double th = 2 * std::numbers::pi * k / 8;
      labels += text(cx_ + (r_ + 14) * std::sin(th), cy_ - (r_ + 14) * std::cos(th) + 4, label(a),
                     "middle");
    }
    labels +=
        text(cx_ + r_ + 4, cy_ - r_ + 4, cr.name + " (radius)", "end", " font-style=\"italic\"");
    labels += text(cx_ + r_ + 4, cy_ + r_ + 4, ca.name + " (clockwise from up)", "end",
                   " font-style=\"italic\"");
  } else {
    for (double t : ticks(cu_.min, cu_.max)) {
      const auto p = at({t, cv_.min});
      s += "<line x1=\"" + num(p[0]) + "\" y1=\"" + num(cy_ - r_) + "\" x2=\"" + num(p[0]) +
           "\" y2=\"" + num(cy_ + r_) + "\"/>\n";
      labels += text(p[0], cy_ + r_ + 14, label(t), "middle");
    }
    for (double t : ticks(cv_.min, cv_.max)) {
      const auto p = at({cu_.min, t});
      s += "<line x1=\"" + num(cx_ - r_) + "\" y1=\"" + num(p[1]) + "\" x2=\"" + num(cx_ + r_) +
           "\" y2=\"" + num(p[1]) + "\"/>\n";
      labels += text(cx_ - r_ - 4, p[1] + 4, label(t), "end");
    }
    labels += text(cx_, cy_ + r_ + 30, cu_.name, "middle", " font-style=\"italic\"");
    labels += text(cx_ - r_ - 34, cy_, cv_.name, "middle",
                   (" font-style=\"italic\" transform=\"rotate(-90 " + num(cx_ - r_ - 34) + " " +
                    num(cy_) + ")\"")
                       .c_str());
  }
  s += "<path d=\"" + outline() + "\" stroke=\"#666\" stroke-width=\"1\"/>\n</g>\n";
  return s + labels + "</g>\n";
}

std::string PlaneView::mapping_attributes() const {
  std::string s = " data-mapping=\"" + std::string(polar_ ? "polar" : "cartesian") + "\"";
  s += " data-u=\"" + escape(cu_.name) + "\" data-v=\"" + escape(cv_.name) + "\"";
  if (polar_) s += " data-angle=\"" + escape(angle_is_u_ ? cu_.name : cv_.name) + "\"";
  return s + " data-cx=\"" + num(cx_, -1) + "\" data-cy=\"" + num(cy_, -1) + "\" data-r=\"" +
         num(r_, -1) + "\"";
}

}  // namespace intervote::draw::detail
