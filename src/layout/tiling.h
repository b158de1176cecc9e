#pragma once
// Tiling: a piece larger than a page drawn over a grid of pages, each page a window onto it, neighbouring
// windows sharing `overlap` mm so the tiles can be trimmed and joined. Pure functions over sizes and pages
// (no layout state): the grid, where the piece goes on each tile, what of a drawing shows through a
// window, and the crop marks. The layout (Layouter::tile_piece in packing.cpp) draws the piece and names it.
#include <vector>

#include "layout/sheets.h"

namespace flowfold {

/// The tiles of one piece: `nx` across by `ny` down, the piece's box `width` × `height` mm as laid
/// (`quarter_turn`: turned by a quarter, which needs fewer tiles).
struct TileGrid {
  bool quarter_turn = false;
  double tiles = 1;     ///< nx · ny, in doubles: an absurd size must reach the page ceiling, not overflow
  int nx = 1, ny = 1;   ///< 0 when `tiles` exceeds 10⁹ (the caller refuses that many pages first)
  double width = 0, height = 0;
};

/// The grid for a box of `size` (width, height) mm on pages whose usable area is `area`, neighbours sharing
/// `overlap` mm: as it is, or turned by a quarter where that needs fewer tiles. A box that fits is one tile.
/// \pre overlap >= 0 and smaller than the area's width and height.
TileGrid plan_tiles(const Vec2& size, const Rect& area, double overlap);

/// Where the top-left corner of the piece's (turned) box goes on tile (i, j), 0-based, so that the window
/// `area` shows the piece's x in [i · (aw − overlap), i · (aw − overlap) + aw] (aw: the area's width), and so
/// on down.
Vec2 tile_origin(const Rect& area, double overlap, int i, int j);

/// Appends to `page` what of `drawing` (one page with the whole piece drawn) shows through `window`: every
/// cut, fold, leader, tab and face whose box meets it, every label whose centre is inside it, in their order.
void copy_window(const Page& drawing, const Rect& window, Page& page);

/// Crop marks of tile (i, j) of `grid`: ticks where it is trimmed (its window's left and top edges, after the
/// first column and row) and where the next tile is laid (`overlap` inside the right and bottom edges).
std::vector<Mark> tile_crop_marks(const TileGrid& grid, const Rect& area, double overlap, int i, int j);

}  // namespace flowfold
