#pragma once

#include <cstddef>
#include <vector>

#include "intervote/region/paving_options.hpp"
#include "intervote/region/region.hpp"
#include "intervote/restriction/restriction.hpp"

namespace intervote {

// A region the core cannot represent exactly: a base region under restrictions that have no exact
// algebra with it (nonlinear predicates, polygons over another pair of components, ...), held
// as a paving of the base's hull. Cells are proved inside (every point belongs to the set) or
// boundary (undecided within the tolerance); cells proved outside are dropped. The set itself is
// exact: contains() asks the base and every restriction (and the cells, to tell the pieces
// apart); only hulls and measure are approximations from the paving, and the hull is an outer
// one (it contains the set's points).
class PavedRegion final : public Region {
 public:
  PavedRegion(RegionPtr base, std::vector<RestrictionPtr> constraints,
              const PavingOptions& options = {});

  const RegionPtr& base() const { return base_; }
  const std::vector<RestrictionPtr>& constraints() const { return constraints_; }
  struct Cell {
    Box box;
    bool proved = false;  // every point of the box is in the set
  };
  const std::vector<Cell>& paving() const { return cells_; }
  // Pieces that neither held a proved cell nor gave a witness point within the budget.
  std::size_t undecided() const override { return undecided_; }

  std::string_view kind() const override { return "paved"; }
  bool empty() const override { return cells_.empty(); }
  Box hull() const override;
  // The hull of the proved cells and of the witness points that decided pieces.
  std::optional<Box> inner_hull() const override;
  bool contains(const Point& x) const override;
  // Proved cells plus boundary cells: an outer measure, within the tolerance of the true one.
  double measure() const override;
  bool is_box() const override { return false; }
  std::size_t size() const override { return cells_.size(); }
  RegionList pieces() const override;
  RegionList cells() const override;
  Verdict classify(const Box& b) const override;
  RegionPtr keep(const Box& k) const override;
  RegionPtr forbid(const Box& r) const override;
  RegionPtr constrain(const RestrictionPtr& r) const override;
  std::optional<Point> sample(Rng& rng) const override;
  std::optional<Point> nearest(const Point& x) const override;
  RegionShape shape() const override;

 private:
  struct Slice {};  // tag: a piece of an existing paving, cells already judged
  PavedRegion(Slice, RegionPtr base, std::vector<RestrictionPtr> constraints,
              std::vector<Cell> cells, const PavingOptions& options, bool undecided,
              std::optional<Point> witness);
  // Paves the start boxes; those marked proved are proved under the base and every constraint
  // but the last.
  void pave(std::vector<Box> start, std::vector<bool> proved_start = {});
  // One cell under the base and the constraints from `from` on (from > 0: the cell is proved
  // under the base and the ones before): the boxes proved in the set and those left undecided
  // (constraints with a separator contract the cell from both sides, the others classify it
  // whole).
  void separate(const Box& b, std::size_t from, BoxList& proved, BoxList& undecided) const;
  void split_into_pieces();
  Verdict judge(const Box& b) const;
  // x in the base and admitted by every constraint: contains() for a point known to lie in one
  // of this region's cells.
  bool in_set(const Point& x) const;
  void settle(Box b);
  // From p in `cell` (not in the set) toward the cell's centre: the centre when the set holds it
  // and `search` is off, else the point of that segment nearest to p the set was found to hold;
  // nullopt when the centre is not in the set.
  std::optional<Point> toward_centre(const Box& cell, const Point& p, bool search) const;

  RegionPtr base_;
  std::vector<RestrictionPtr> constraints_;
  std::vector<Cell> cells_;             // grouped by piece, pieces in canonical order
  std::vector<std::size_t> piece_end_;  // cells_[piece_end_[k-1], piece_end_[k]) is piece k
  std::vector<bool> piece_undecided_;   // piece k has no proved cell and no witness
  // The point that decided piece k when it has no proved cell (nearest() and sample() use it).
  std::vector<std::optional<Point>> piece_witness_;
  PavingOptions options_;
  std::size_t undecided_ = 0;
};

}  // namespace intervote
