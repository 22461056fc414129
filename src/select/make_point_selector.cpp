#include <cmath>

#include "intervote/error.hpp"
#include "intervote/select/point_selectors.hpp"

namespace intervote {

std::vector<std::string_view> point_selector_names() {
  return {"median", "uniform", "normal-current", "closest-current", "proposer", "chebyshev"};
}

std::unique_ptr<PointSelector> make_point_selector(const SelectOptions& o,
                                                   const std::string& field) {
  if (!(o.sigma > 0) || !std::isfinite(o.sigma))
    throw InputError(field + ".sigma", "must be a positive number");
  if (o.budget < 1) throw InputError(field + ".budget", "must be at least 1");
  const std::string& m = o.method;
  if (m == "median") return std::make_unique<MedianSelector>();
  if (m == "uniform") return std::make_unique<UniformSelector>();
  if (m == "normal-current") return std::make_unique<NormalCurrentSelector>(o.sigma, o.budget);
  if (m == "closest-current") return std::make_unique<ClosestCurrentSelector>();
  if (m == "proposer") return std::make_unique<ProposerSelector>();
  if (m == "chebyshev") return std::make_unique<ChebyshevSelector>();
  std::string known;
  for (auto n : point_selector_names())
    known += (known.empty() ? "" : ", ") + std::string(n);
  throw InputError(field + ".method", "unknown point selector '" + m + "' (" + known + ")");
}

}  // namespace intervote
