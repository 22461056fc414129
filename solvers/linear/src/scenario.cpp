#include "intervote/linear/scenario.hpp"

#include "intervote/error.hpp"
#include "intervote/io/json_input.hpp"
#include "intervote/linear/linear_restriction.hpp"

namespace intervote::linear {

using json_in::element;
using json_in::member;
using nlohmann::json;

namespace {

RestrictionPtr read_linear(const std::shared_ptr<const Domain>& d, const json& spec, bool keep,
                           const std::string& field) {
  json_in::expect_array(spec, field);
  std::vector<HalfSpace> halves;
  for (std::size_t k = 0; k < spec.size(); ++k) {
    const std::string f = element(field, k);
    const json& h = spec[k];
    json_in::expect_object(h, f, {"a", "le", "ge"});
    if (!h.contains("a")) throw InputError(member(f, "a"), "is required");
    const bool le = h.contains("le"), ge = h.contains("ge");
    if (le == ge) throw InputError(f, "expected exactly one bound, \"le\" or \"ge\"");
    const std::string fa = member(f, "a");
    if (!h["a"].is_object())
      throw InputError(fa, "expected an object of coefficients {\"component\": number, ...}");
    HalfSpace half;
    // "ge" is the half-space -a x <= -ge (negation is exact).
    const double sign = le ? 1.0 : -1.0;
    for (const auto& [name, value] : h["a"].items())
      half.a.emplace_back(name, sign * json_in::number(value, member(fa, name)));
    half.le = sign * json_in::number(h[le ? "le" : "ge"], member(f, le ? "le" : "ge"));
    halves.push_back(std::move(half));
  }
  return std::make_shared<LinearRestriction>(
      d, halves, keep ? LinearRestriction::Mode::keep : LinearRestriction::Mode::forbid, field);
}

}  // namespace

void register_kinds(Registry& registry) {
  registry.restrictions.add(
      {"linear",
       "a conjunction of half-spaces a x <= le (or >= ge) over any components, exact",
       {{"[k].a", "the non-zero coefficients {\"component\": number, ...}"},
        {"[k].le", "the bound: a x <= le (or \"ge\": a x >= ge)"}},
       read_linear});
}

}  // namespace intervote::linear
