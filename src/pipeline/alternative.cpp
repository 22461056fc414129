#include "intervote/pipeline/alternative.hpp"

#include "intervote/error.hpp"

namespace intervote {

Alternative Alternative::any(const Domain& d) {
  return {whole(d), Flags(d.size(), true)};
}

Alternative Alternative::from_bounds(const Domain& d,
                                     const std::vector<std::pair<std::string, Interval>>& bounds,
                                     const std::string& field) {
  Alternative a = any(d);
  for (const auto& [name, v] : bounds) {
    std::string f = field + '.';
    f += name;
    const std::size_t i = d.index(name, f);
    if (!a.indifferent[i]) throw InputError(f, "component named twice");
    a.box[i] = make_interval(d[i], v.lo, v.hi, /*within_domain=*/true, f);
    a.indifferent[i] = false;
  }
  return a;
}

}  // namespace intervote
