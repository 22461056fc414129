#include "intervote/geometry/domain.hpp"

#include <cmath>

#include "intervote/error.hpp"

namespace intervote {

Domain::Domain(std::vector<Component> components) : components_(std::move(components)) {
  if (components_.empty()) throw InputError("domain", "needs at least one component");
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const Component& c = components_[i];
    const std::string field = "domain[" + std::to_string(i) + "]";
    if (c.name.empty()) throw InputError(field + ".name", "must not be empty");
    if (!std::isfinite(c.min)) throw InputError(field + ".min", "must be a finite number");
    if (!std::isfinite(c.max)) throw InputError(field + ".max", "must be a finite number");
    if (!(c.min < c.max)) throw InputError(field, "min must be less than max");
    if (!std::isfinite(c.max - c.min)) throw InputError(field, "width max - min overflows");
    for (std::size_t j = 0; j < i; ++j)
      if (components_[j].name == c.name)
        throw InputError(field + ".name", "duplicate component name '" + c.name + "'");
  }
}

std::optional<std::size_t> Domain::find(std::string_view name) const {
  for (std::size_t i = 0; i < components_.size(); ++i)
    if (components_[i].name == name) return i;
  return std::nullopt;
}

std::size_t Domain::index(std::string_view name, const std::string& field) const {
  if (auto i = find(name)) return *i;
  throw InputError(field, "unknown component '" + std::string(name) + "'");
}

}  // namespace intervote
