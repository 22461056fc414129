#pragma once

#include "intervote/geometry/box.hpp"

namespace intervote {

// A restriction's separator (IBEX's Sep): a pair of contractors, one for the restriction's set
// cl(F) and one for what it does not admit. A paving contracts every cell from both sides
// before it splits one: what the outer part leaves out of the cell is proved outside, what the
// inner part leaves out is proved admitted, and only their common part is bisected.
class Separator {
 public:
  virtual ~Separator() = default;

  // Over a box b of the domain, fills (after clearing them) two unions of boxes inside b:
  //   outer: holds cl(b ∩ F), what a region b keeps under the restriction;
  //   inner: holds b \ F, every point of b outside the feasible set (a predicate's undefined
  //          points included), so that cl(b \ inner) lies in cl(b ∩ F).
  // An empty outer part proves b outside, an empty inner part proves it admitted; {b} on a side
  // proves nothing there. Boxes are closed and may overlap; an arc of b through the seam may come
  // back as its two sides. Both parts must be sound, never tight: a box may hold more.
  virtual void separate(const Box& b, BoxList& outer, BoxList& inner) const = 0;
};

}  // namespace intervote
