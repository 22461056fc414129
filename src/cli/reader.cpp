#include "reader.hpp"

#ifdef INTERVOTE_HAVE_CGAL
#include "intervote/cgal/scenario.hpp"
#endif
#ifdef INTERVOTE_HAVE_NLOPT
#include "intervote/nlopt/scenario.hpp"
#endif

namespace intervote::cli {

ScenarioReader make_reader() {
  ScenarioReader reader;
#ifdef INTERVOTE_HAVE_CGAL
  cgal::add_cgal_restrictions(reader);
#endif
#ifdef INTERVOTE_HAVE_NLOPT
  nlopt::add_nlopt_restrictions(reader);
  nlopt::add_nlopt_selectors(reader);
#endif
  return reader;
}

}  // namespace intervote::cli
