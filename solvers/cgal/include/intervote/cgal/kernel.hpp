#pragma once

// The exact kernel and the CGAL types the polygon solver is written in. Epeck, not Epick:
// Boolean operations on polygon sets construct intersection points, and only exact constructions
// give correct Booleans (CGAL's maintainers document wrong results with Epick).

// CGAL's compile options (CGAL::CGAL's) must be the library's, or the types below differ from
// the ones it was built with.
#ifndef INTERVOTE_CGAL_EXACT
#error "the exact polygon types need CGAL's compile options: link intervote::cgal_exact"
#endif

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

namespace intervote::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point_2 = Kernel::Point_2;
using Segment_2 = Kernel::Segment_2;
using Polygon_2 = CGAL::Polygon_2<Kernel>;
using Polygon_with_holes_2 = CGAL::Polygon_with_holes_2<Kernel>;
using Polygon_set_2 = CGAL::Polygon_set_2<Kernel>;

}  // namespace intervote::cgal
