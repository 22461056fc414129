#include "intervote/nlopt/witness.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <stdexcept>

#include <nlopt.hpp>

#include "search_space.hpp"

namespace intervote::nlopt {

namespace {

struct Search {
  const detail::SearchSpace& space;
  std::span<const RestrictionPtr> restrictions;
  int budget;  // evaluations left
  int evaluations = 0;
  std::optional<Point> witness;
  ::nlopt::opt* opt = nullptr;
  Point x;

  // One evaluation at cube coordinates u: the worst violation, and the witness if admitted.
  double evaluate(std::span<const double> u) {
    ++evaluations;
    --budget;
    space.point(u, x);
    const detail::Violation v = detail::violation(space.domain(), restrictions, x);
    if (v.admitted && !witness) {
      witness = x;
      if (opt != nullptr) opt->force_stop();
    }
    if (budget <= 0 && opt != nullptr) opt->force_stop();
    return v.worst;
  }
};

double objective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  return static_cast<Search*>(data)->evaluate(std::span<const double>(u, n));
}

// One local search from u; NLopt's exceptions end it, never the caller.
void local_search(Search& s, std::vector<double> u, LocalAlgorithm algorithm, int evaluations,
                  WitnessReport& report) {
  const std::size_t n = u.size();
  try {
    ::nlopt::opt opt(static_cast<::nlopt::algorithm>(detail::nlopt_algorithm(algorithm, n)),
                     static_cast<unsigned>(n));
    opt.set_lower_bounds(0.0);
    opt.set_upper_bounds(1.0);
    opt.set_min_objective(objective, &s);
    // The objective is a violation: feasible points are <= 0, so stopping just below 0 never
    // takes an infeasible point for a solution; the witness test in evaluate() stops earlier.
    opt.set_stopval(-std::numeric_limits<double>::min());
    opt.set_maxeval(std::max(evaluations, 1));
    opt.set_xtol_abs(1e-12);
    opt.set_initial_step(0.25);
    s.opt = &opt;
    double f = 0;
    opt.optimize(u, f);
  } catch (const ::nlopt::forced_stop&) {  // our own stop: a witness, or the budget
  } catch (const ::nlopt::roundoff_limited&) {
    ++report.nlopt_errors;
  } catch (const std::invalid_argument&) {
    ++report.nlopt_errors;
  } catch (const std::bad_alloc&) {
    ++report.nlopt_errors;
  } catch (const std::runtime_error&) {
    ++report.nlopt_errors;
  }
  s.opt = nullptr;
}

}  // namespace

std::optional<Point> find_witness(const Domain& d, const Box& b,
                                  std::span<const RestrictionPtr> restrictions, Rng& rng,
                                  const WitnessOptions& options, WitnessReport* report) {
  WitnessReport local;
  WitnessReport& r = report != nullptr ? *report : local;
  r = {};
  if (b.size() != d.size() || !valid_box(d, b, /*within_domain=*/false)) return std::nullopt;
  const detail::SearchSpace space(d, b);
  Search s{space, restrictions, std::max(options.max_evaluations, 1), 0, std::nullopt, nullptr, {}};
  const std::size_t n = space.dimension();
  const int starts = std::max(options.starts, 1);
  std::vector<double> u(n, 0.5);
  for (int k = 0; k < starts && !s.witness && s.budget > 0; ++k) {
    if (k > 0)
      for (double& t : u)
        t = rng.uniform();
    ++r.starts;
    s.evaluate(u);  // the start itself
    if (s.witness || n == 0) break;
    const int share = s.budget / (starts - k);
    if (share > 0) local_search(s, u, options.algorithm, share, r);
  }
  r.evaluations = s.evaluations;
  if (!s.witness) return std::nullopt;
  // Re-check (the search already did; this keeps the promise independent of it).
  for (const RestrictionPtr& restriction : restrictions)
    if (!restriction->admits(*s.witness)) return std::nullopt;
  return s.witness;
}

}  // namespace intervote::nlopt
