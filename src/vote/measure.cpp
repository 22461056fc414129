#include "intervote/vote/measure.hpp"

#include <algorithm>
#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

namespace {

// sup over a in `a` of the geodesic distance from a to the arc `b`.
double directed_hausdorff(const Component& c, const Interval& a, const Interval& b) {
  const double p = c.width();
  auto to_b = [&](double x) {
    if (contains(c, b, x)) return 0.0;
    return std::min(distance(c, x, b.lo), distance(c, x, b.hi));
  };
  double s = std::max(to_b(a.lo), to_b(a.hi));
  // The farthest point from b is the middle of b's complementary gap.
  const double wb = width(c, b);
  if (wb < p) {
    const double far = b.hi + (p - wb) / 2;
    if (contains(c, a, far)) s = std::max(s, (p - wb) / 2);
  }
  return s;
}

}  // namespace

double component_measure(const Component& c, Measure m, Scale s, const Interval& v,
                         const Interval& w) {
  const double l = c.width();
  if (!c.circular) {
    switch (m) {
      case Measure::hausdorff:
        return std::max(std::fabs(v.lo - w.lo), std::fabs(v.hi - w.hi)) / l;
      case Measure::dissemblance: {
        const double num = std::fabs(v.lo - w.lo) + std::fabs(v.hi - w.hi);
        if (s == Scale::domain) return num / (2 * l);
        const double pair = std::max(v.hi, w.hi) - std::min(v.lo, w.lo);
        return pair > 0 ? num / (2 * pair) : 0.0;
      }
      case Measure::median:
        return std::fabs((v.lo + v.hi) / 2 - (w.lo + w.hi) / 2) / l;
    }
  }
  // Circular: geodesic distances; an arc's start is lo and its end hi (the whole circle starts
  // and ends at min).
  switch (m) {
    case Measure::hausdorff:
      return std::max(directed_hausdorff(c, v, w), directed_hausdorff(c, w, v)) / (l / 2);
    case Measure::dissemblance: {
      const double num = distance(c, v.lo, w.lo) + distance(c, v.hi, w.hi);
      if (s == Scale::domain) return num / l;
      const Interval both[] = {v, w};
      const double pair = width(c, hull(c, both));
      return pair > 0 ? num / (2 * pair) : 0.0;
    }
    case Measure::median:
      return distance(c, midpoint(c, v), midpoint(c, w)) / (l / 2);
  }
  return 0.0;
}

double preference_measure(const Domain& d, const PreferenceOptions& o,
                          const std::vector<Alternative>& proposals, const Box& hull) {
  double best = 0;
  bool first = true;
  for (const Alternative& a : proposals) {
    double acc = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (a.indifferent[i]) continue;
      const double x = component_measure(d[i], o.measure, o.scale, a.box[i], hull[i]);
      switch (o.combine) {
        case Combine::sum:
          acc += x;
          break;
        case Combine::max:
          acc = std::max(acc, x);
          break;
        case Combine::euclidean:
          acc += x * x;
          break;
      }
    }
    if (o.combine == Combine::euclidean) acc = std::sqrt(acc);
    if (first || acc < best) best = acc;
    first = false;
  }
  return best;
}

Measure parse_measure(std::string_view s, const std::string& field) {
  if (s == "hausdorff") return Measure::hausdorff;
  if (s == "dissemblance") return Measure::dissemblance;
  if (s == "median") return Measure::median;
  throw InputError(field,
                   "unknown measure '" + std::string(s) + "' (hausdorff, dissemblance, median)");
}

Combine parse_combine(std::string_view s, const std::string& field) {
  if (s == "sum") return Combine::sum;
  if (s == "max") return Combine::max;
  if (s == "euclidean") return Combine::euclidean;
  throw InputError(field, "unknown combination '" + std::string(s) + "' (sum, max, euclidean)");
}

Scale parse_scale(std::string_view s, const std::string& field) {
  if (s == "domain") return Scale::domain;
  if (s == "pair") return Scale::pair;
  throw InputError(field, "unknown scale '" + std::string(s) + "' (domain, pair)");
}

std::string_view to_string(Measure m) {
  switch (m) {
    case Measure::hausdorff:
      return "hausdorff";
    case Measure::dissemblance:
      return "dissemblance";
    case Measure::median:
      return "median";
  }
  return "?";
}

std::string_view to_string(Combine c) {
  switch (c) {
    case Combine::sum:
      return "sum";
    case Combine::max:
      return "max";
    case Combine::euclidean:
      return "euclidean";
  }
  return "?";
}

std::string_view to_string(Scale s) {
  return s == Scale::domain ? "domain" : "pair";
}

}  // namespace intervote
