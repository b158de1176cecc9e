#pragma once
// Exact count of overlapping face pairs of a net, kept up to date when some faces move.
// Broad phase: a uniform hashed grid over the faces' 2D bounding boxes; narrow phase: the exact
// triangles_overlap (unfold/predicates.h). Only faces of the same piece are compared.
// Face indices are mesh face indices; faces not given to the index are ignored.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "unfold/placement.h"
#include "unfold/predicates.h"

namespace flowfold {

class OverlapIndex {
 public:
  /// Indexes `faces` (each once) at `corners` (indexed by face, size = #F of the mesh); `piece[f]` says which
  /// faces are compared (pairs with equal piece ids). `cell_size` > 0 in model units: about the mean edge length.
  /// Counting all pairs costs O(n log n) expected for well-spread nets.
  OverlapIndex(const std::vector<int>& faces, const std::vector<Corners2>& corners, const std::vector<int>& piece,
               double cell_size);

  int total() const { return total_; }                     ///< overlapping pairs
  int count(int f) const { return static_cast<int>(partners_[f].size()); }  ///< pairs f is in
  const std::vector<int>& partners(int f) const { return partners_[f]; }
  /// Faces with at least one overlap, in no particular (but deterministic) order.
  const std::vector<int>& overlapping_faces() const { return overlapping_; }
  const Corners2& corners(int f) const { return corners_[f]; }

  /// Overlaps between `faces` and the indexed faces outside `faces` (from the kept pairs, no geometry).
  /// `in_set(f)` tells membership in `faces` (O(1)).
  template <class InSet>
  int cross_count(const std::vector<int>& faces, const InSet& in_set) const {
    int n = 0;
    for (int f : faces)
      for (int g : partners_[f])
        if (!in_set(g)) ++n;
    return n;
  }

  /// How many overlaps `faces` would have with the indexed faces outside the set if they were at
  /// `moved[i]` (i-th of `faces`); the set's pairs among themselves are not counted. Nothing changes.
  /// Stops counting once the count exceeds `stop_above` (returns a value > stop_above then).
  template <class InSet>
  int count_moved(const std::vector<int>& faces, const std::vector<Corners2>& moved, const InSet& in_set,
                  int stop_above) const;

  /// Overlaps face f would have at corners `c` with the indexed faces of its piece (f itself not counted).
  int count_at(int f, const Corners2& c) const;
  /// Sets the piece of a face that is not indexed yet (for indexes that grow piece by piece).
  void set_piece(int f, int piece);
  /// Adds a face that is not yet indexed, at corners `c`, and counts its pairs.
  void add(int f, const Corners2& c);

  /// Overlaps face f would have at corners `c` with indexed faces g of its piece with !in_set(g).
  template <class InSet>
  int count_one(int f, const Corners2& c, const InSet& in_set) const {
    int n = 0;
    const int pf = piece_[f];
    query(box_of(c), f, [&](int g) {
      if (piece_[g] == pf && !in_set(g) && triangles_overlap(c, corners_[g])) ++n;
    });
    return n;
  }

  /// Moves `faces` to new corners (`moved[i]` for faces[i]) and recounts every pair involving them exactly.
  void update(const std::vector<int>& faces, const std::vector<Corners2>& moved);

 private:
  struct Box {
    double x0, y0, x1, y1;
  };
  static Box box_of(const Corners2& c);
  // A face's box as kept for the broad phase: floats rounded outwards (half the memory, so the boxes stay in
  // cache), so it contains the exact box and rejects only pairs whose exact boxes are apart too.
  struct StoredBox {
    float x0, y0, x1, y1;
  };
  static StoredBox stored_box(const Box& b);
  static Box widen(const StoredBox& b) { return {b.x0, b.y0, b.x1, b.y1}; }
  struct CellRange {
    std::int64_t ix0, iy0, ix1, iy1;
  };
  // A face listed in a cell, with its stored box beside it so a query tests boxes without a random load
  // per candidate (the grid scan was half the time of a Tabu run at 20 000 faces).
  struct CellEntry {
    StoredBox box;
    int face;
  };
  using Cell = std::vector<CellEntry>;
  CellRange cells_of(const Box& b) const;
  // Cells inside the dense window (the first faces' extent with a margin) are found by one array read;
  // the others, where faces wander off later, through the hash.
  const Cell* find_cell(std::int64_t ix, std::int64_t iy, int piece) const {
    const std::int64_t dx = ix - dense_x0_, dy = iy - dense_y0_;
    if (piece == dense_piece_ && dx >= 0 && dy >= 0 && dx < dense_w_ && dy < dense_h_) {
      const int slot = dense_[static_cast<size_t>(dy * dense_w_ + dx)];
      return slot < 0 ? nullptr : &cells_[slot];
    }
    return find_hashed_cell(ix, iy, piece);
  }
  const Cell* find_hashed_cell(std::int64_t ix, std::int64_t iy, int piece) const;
  Cell& cell(std::int64_t ix, std::int64_t iy, int piece);
  void make_dense_window(const std::vector<int>& faces);
  void insert(int f);
  void remove(int f);
  void add_pair(int f, int g);
  void remove_pair(int f, int g);
  void mark_overlapping(int f);
  // Calls visit(g) once for every indexed face g != self of self's piece whose box meets `b` (boxes touching
  // count); every caller compares faces of one piece only.
  template <class Visit>
  void query(const Box& b, int self, Visit&& visit) const;

  double inv_cell_;
  std::vector<int> piece_;
  std::vector<char> indexed_;
  std::vector<Corners2> corners_;
  std::vector<StoredBox> boxes_;
  std::vector<std::vector<int>> partners_;
  std::vector<int> overlapping_;
  std::vector<int> overlapping_pos_;
  int total_ = 0;
  // Open-addressing hash from packed cell coordinates to a slot in cells_ (cells are never removed).
  std::vector<std::uint64_t> keys_;
  std::vector<int> slots_;
  std::vector<Cell> cells_;
  // Cells belong to one piece: every piece's root face is placed at the origin, so the pieces of a model with
  // many components lie on top of each other, and shared cells made each query scan all of them (32 000
  // tetrahedra: 168 s). The dense window serves the largest piece; the others' cells are hashed with their piece.
  int dense_piece_ = -1;
  std::int64_t dense_x0_ = 0, dense_y0_ = 0, dense_w_ = 0, dense_h_ = 0;
  std::vector<int> dense_;  // slot in cells_ per window cell, -1 for none yet
  size_t hashed_cells_ = 0;
  mutable std::vector<unsigned> seen_;
  mutable unsigned seen_stamp_ = 0;
};

/// Overlapping pairs among the faces with piece[f] >= 0, all pairs compared with triangles_overlap (after an
/// exact bounding-box rejection): the independent O(n²) reference. Pairs are within one piece.
int count_overlaps_brute_force(const std::vector<Corners2>& corners, const std::vector<int>& piece);

// ---- template bodies ----

template <class Visit>
void OverlapIndex::query(const Box& b, int self, Visit&& visit) const {
  const CellRange r = cells_of(b);
  const int piece = piece_[self];
  if (++seen_stamp_ == 0) {
    std::fill(seen_.begin(), seen_.end(), 0u);
    seen_stamp_ = 1;
  }
  // b rounded outwards to floats: a box apart from it is apart from b, so no pair is lost (a few more
  // candidates reach the exact test, which rejects them); float against float, one branch per entry.
  const StoredBox q = stored_box(b);
  for (std::int64_t iy = r.iy0; iy <= r.iy1; ++iy)
    for (std::int64_t ix = r.ix0; ix <= r.ix1; ++ix) {
      const Cell* c = find_cell(ix, iy, piece);
      if (!c) continue;
      for (const CellEntry& e : *c) {
        const StoredBox& o = e.box;
        if (!((o.x0 < q.x1) & (q.x0 < o.x1) & (o.y0 < q.y1) & (q.y0 < o.y1))) continue;  // interiors apart
        const int g = e.face;
        // A face whose box misses b misses it in every cell, so marking only the hits keeps the first-seen order.
        if (g == self || seen_[g] == seen_stamp_) continue;
        seen_[g] = seen_stamp_;
        visit(g);
      }
    }
}

template <class InSet>
int OverlapIndex::count_moved(const std::vector<int>& faces, const std::vector<Corners2>& moved, const InSet& in_set,
                              int stop_above) const {
  int n = 0;
  for (size_t i = 0; i < faces.size() && n <= stop_above; ++i) {
    const int f = faces[i];
    const int pf = piece_[f];
    query(box_of(moved[i]), f, [&](int g) {
      if (piece_[g] != pf || in_set(g)) return;
      if (triangles_overlap(moved[i], corners_[g])) ++n;
    });
  }
  return n;
}

}  // namespace flowfold
