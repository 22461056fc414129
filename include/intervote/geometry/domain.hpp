#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace intervote {

// One component of the action: linear [min, max], or circular with period max - min
// (a heading in [0, 360): 360 and 0 are the same point).
struct Component {
  std::string name;
  double min = 0.0;
  double max = 1.0;
  bool circular = false;

  double width() const { return max - min; }
};

// The action space: an ordered list of named components. Throws InputError on empty or
// duplicate names, non-finite bounds, or min >= max.
class Domain {
 public:
  Domain() = default;
  explicit Domain(std::vector<Component> components);

  std::size_t size() const { return components_.size(); }
  const Component& operator[](std::size_t i) const { return components_[i]; }
  const std::vector<Component>& components() const { return components_; }

  // Index of the component named `name`, or nullopt.
  std::optional<std::size_t> find(std::string_view name) const;
  // Index of the component named `name`; throws InputError(field, "unknown component") if absent.
  std::size_t index(std::string_view name, const std::string& field) const;

 private:
  std::vector<Component> components_;
};

}  // namespace intervote
