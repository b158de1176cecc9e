#pragma once
// Nesting: pieces packed onto pages by their outlines, not their bounding boxes, so that one piece goes into
// another's concavities and free corners. A pure function over shapes (no layout state), raster based: each
// shape's ink is rasterised conservatively onto a grid of `cell` mm, grown by the gap, and placed
// bottom-left (lowest reach down the page, then leftmost) on the first page where it fits, in one of
// `rotations` turns (a shape that fits an empty page in none of them, a needle longer than the page: in the
// steepest turns that fit, leaning either way). Largest shapes first; with `search`, other orders and finer
// turns too. Deterministic.
#include <cstdint>
#include <vector>

#include "layout/sheets.h"

namespace flowfold {

/// One shape to nest: its ink as convex polygons (faces, tabs, label boxes, ...), in any frame, y down.
struct NestShape {
  std::vector<std::vector<Vec2>> parts;
};

struct NestOptions {
  double gap = 3;      ///< mm kept clear between the ink of two shapes (not from the area's border)
  double cell = 0.5;   ///< raster cell, mm: the ink is grown to whole cells, so gaps come out up to 2 cells wider
  int rotations = 8;   ///< turns tried: k · 360° / rotations, k = 0 .. rotations-1 (at least 1)
  /// Also nest in twice the turns, in two more orders (box area, longest side), in the plain order with no
  /// page closed (the plain pass closes a page that refused 8 shapes in a row, for speed on many pages, and
  /// so keeps late small shapes out of the first pages' holes) and `last_page_rounds` times with the last
  /// page's shapes first, keeping the fewest pages (the plain pass on a tie): 8 passes, when the plain pass
  /// takes 2 to `search_pages` pages.
  bool search = false;
  int last_page_rounds = 3;
  int search_pages = 30;
  /// A nesting that needs more pages than this is of no use to the caller: a pass stops as soon as it opens one
  /// more, and nest_shapes then returns `over_budget` (placements undefined).
  int max_bins = INT32_MAX;
};

/// Where a shape went: page point = R(angle) · p + offset (R turns x towards y, which is clockwise as seen
/// on a y-down page), on page `bin`; bin = -1 when it fits no empty page in any turn (the caller tiles it).
struct NestPlacement {
  int bin = -1;
  double angle = 0;
  Vec2 offset = Vec2(0, 0);
};

struct NestResult {
  std::vector<NestPlacement> placements;  ///< one per shape, in input order
  int bins = 0;                           ///< pages used (page 0 always counts once anything is placed)
  bool over_budget = false;               ///< more than NestOptions::max_bins pages: nothing placed
};

/// Nests `shapes` on pages whose usable area is `first` on page 0 and `other` on every later page.
/// \throw UsageError for a non-positive cell, a negative gap or an area smaller than one cell.
NestResult nest_shapes(const std::vector<NestShape>& shapes, const Rect& first, const Rect& other,
                       const NestOptions& options = {});

}  // namespace flowfold
