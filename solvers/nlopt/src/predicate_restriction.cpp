#include "intervote/nlopt/predicate_restriction.hpp"
#include "intervote/nlopt/witness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "intervote/error.hpp"
#include "intervote/geometry/interval.hpp"

#include "box_parts.hpp"
#include "expression_tree.hpp"

namespace intervote::nlopt {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::size_t> all_components(const Domain& d) {
  std::vector<std::size_t> r(d.size());
  std::iota(r.begin(), r.end(), std::size_t{0});
  return r;
}

}  // namespace

std::shared_ptr<PredicateRestriction> PredicateRestriction::from_expression(
    std::shared_ptr<const Domain> domain, std::string_view predicate, Mode mode,
    const std::string& field) {
  if (!domain) throw InputError(field, "no domain");
  Expression e(*domain, predicate, field);
  return from_expression(std::move(domain), std::move(e), mode, field);
}

std::shared_ptr<PredicateRestriction> PredicateRestriction::from_expression(
    std::shared_ptr<const Domain> domain, Expression predicate, Mode mode,
    const std::string& field) {
  if (!domain) throw InputError(field, "no domain");
  if (!predicate.is_predicate())
    throw InputError(field, "expected a predicate such as 'x < 1' (combine with && and ||), got '" +
                                predicate.text() + "'");
  std::string text = predicate.text();
  std::vector<std::size_t> reads = predicate.variables();
  // The evaluations go through the expression itself (see g()); no std::function needed.
  return std::make_shared<PredicateRestriction>(Passkey{}, std::move(domain), std::move(predicate),
                                                nullptr, nullptr, mode, std::move(text),
                                                std::move(reads));
}

std::shared_ptr<PredicateRestriction> PredicateRestriction::from_functions(
    std::shared_ptr<const Domain> domain, PointFunction point, BoxFunction box, Mode mode,
    std::string description, std::vector<std::size_t> reads) {
  if (!domain) throw InputError(description, "no domain");
  if (!point || !box)
    throw InputError(description, "a callable restriction needs both evaluations");
  if (reads.empty()) reads = all_components(*domain);
  std::sort(reads.begin(), reads.end());
  reads.erase(std::unique(reads.begin(), reads.end()), reads.end());
  if (reads.back() >= domain->size())
    throw InputError(description, "reads a component the domain does not have");
  return std::make_shared<PredicateRestriction>(Passkey{}, std::move(domain), std::nullopt,
                                                std::move(point), std::move(box), mode,
                                                std::move(description), std::move(reads));
}

PredicateRestriction::PredicateRestriction(Passkey, std::shared_ptr<const Domain> domain,
                                           std::optional<Expression> expression,
                                           PointFunction point, BoxFunction box, Mode mode,
                                           std::string description, std::vector<std::size_t> reads)
    : domain_(std::move(domain)),
      expression_(std::move(expression)),
      point_(std::move(point)),
      box_(std::move(box)),
      mode_(mode),
      description_(std::move(description)),
      reads_(std::move(reads)) {
  if (expression_) {
    tree_ = &expression_->tree();
    // Proved once over the whole domain, it holds on every box (enclosures are monotone).
    defined_everywhere_ = !g(whole(*domain_)).maybe_undefined();
  }
}

RegionPtr PredicateRestriction::apply(const RegionPtr& region) const {
  return region->constrain(shared_from_this());
}

PavingOptions PredicateRestriction::paving() const {
  PavingOptions o;
  o.witness = [](const Domain& d, const Box& b, std::span<const RestrictionPtr> rs, Rng& rng) {
    return find_witness(d, b, rs, rng);
  };
  return o;
}

double PredicateRestriction::g(std::span<const double> x) const {
  if (x.size() != domain_->size()) return kNaN;
  double v = kNaN;
  if (expression_) {
    v = expression_->evaluate(x);  // wraps circular components itself
  } else {
    boost::container::small_vector<double, 4> wrapped(x.begin(), x.end());
    for (std::size_t i : reads_)
      wrapped[i] = wrap((*domain_)[i], wrapped[i]);
    try {
      v = point_(std::span<const double>(wrapped.data(), wrapped.size()));
    } catch (...) {  // documented: a throwing callable leaves the point undefined
      failures_.fetch_add(1, std::memory_order_relaxed);
      return kNaN;
    }
  }
  return mode_ == Mode::keep ? v : -v;
}

Enclosure PredicateRestriction::g(const Box& b) const {
  if (b.size() != domain_->size()) return Enclosure::whole();
  Enclosure r = Enclosure::undefined();
  bool first = true;
  bool failed = false;
  detail::for_each_part(*domain_, b, reads_, [&](std::span<const Enclosure> part) {
    Enclosure e;
    if (expression_) {
      e = expression_->evaluate(part);
    } else {
      try {
        e = box_(part);
      } catch (...) {  // documented: a throwing callable leaves the box undecided
        failures_.fetch_add(1, std::memory_order_relaxed);
        failed = true;
        return false;
      }
    }
    r = first ? e : hull(r, e);
    first = false;
    return true;
  });
  if (failed) return Enclosure::whole();
  return mode_ == Mode::keep ? r : -r;
}

bool PredicateRestriction::admits(const Point& x) const {
  return g(std::span<const double>(x.data(), x.size())) <= 0;  // NaN: not admitted
}

void PredicateRestriction::separate(const Box& b, BoxList& outer, BoxList& inner) const {
  outer.clear();
  inner.clear();
  if (!tree_ || b.size() != domain_->size()) {
    outer.push_back(b);
    inner.push_back(b);
    return;
  }
  // keep: admitted where the predicate holds; forbid: where its negation does.
  using detail::Side;
  const Side admitted = mode_ == Mode::keep ? Side::set : Side::complement;
  const Side refused = mode_ == Mode::keep ? Side::complement : Side::set;
  if (!detail::contract_union(*tree_, b, admitted, outer)) {
    inner.push_back(b);  // proved outside: every point of b is refused
    return;
  }
  // The contractors drop undefined points from both sides: where the predicate may be
  // undefined, nothing is proved admitted.
  if (!defined_everywhere_ && g(b).maybe_undefined()) {
    inner.push_back(b);
    return;
  }
  detail::contract_union(*tree_, b, refused, inner);
}

Verdict PredicateRestriction::classify(const Box& b) const {
  const Enclosure e = g(b);
  if (e.empty() || e.lower() > 0) return Verdict::outside;
  if (!e.maybe_undefined() && e.upper() <= 0) return Verdict::inside;
  return Verdict::boundary;
}

}  // namespace intervote::nlopt
