#pragma once
// Lays a net out on printable sheets, in stages: pieces larger than a page split into parts that fit
// (layout/split.h), each piece scaled, given glue tabs and edge ids, folds classified and turned onto its
// minimal-area box, packed onto as few pages as possible (by boxes, layout/box_packing.h, or by outlines,
// layout/nesting.h), a title block on page 1. Everything in millimetres; see layout/sheets.h for the result.
#include <functional>
#include <string>
#include <vector>

#include "core/resource_limits.h"
#include "layout/option_error.h"
#include "layout/paper.h"
#include "layout/sheets.h"
#include "layout/split.h"
#include "unfold/net.h"

namespace flowfold {

/// A title block line whose text needs the printed scale (mm per model unit).
using ScaledNote = std::function<std::string(double scale_mm)>;

/// How the model's size on paper is chosen.
enum class SizeMode {
  Fit,      ///< the largest scale at which every piece fits on one page (default)
  Height,   ///< `size` is the model's real height (its extent along Y, the glTF up axis) in mm
  Width,    ///< `size` is its extent along X in mm
  Longest,  ///< `size` is its longest bounding-box extent in mm
  Scale,    ///< `size` is the factor: mm on paper per model unit
};

/// What to do with a piece larger than a page (only possible with an explicit size).
enum class Oversize { Tile, Split, Shrink };

enum class TabMode { None, One, Both, Alternate };

/// How tabs are fitted between their piece and the tabs already placed.
enum class TabPlacement {
  /// Cut pairs with the fewest shapes clear of their piece choose first; shapes largest first: the requested
  /// height down to `min_tab_width`, the requested side angle, then 30° and 15° (default).
  Search,
  /// The first version, kept as the benchmark's baseline: pairs in id order, both sides at full height, then
  /// both at 70, 50, 35, 25 %, the requested angle only.
  FirstFit,
};

/// How pieces are packed onto pages: by their bounding boxes (turned by 90° where that fits better), or by
/// their outlines (layout/nesting.h).
enum class Packing {
  Fewest,   ///< all below, keeping the one with the fewest pages (skyline, then shelf on a tie); the default
  Nest,     ///< by outlines: into each other's concavities, in eighth turns, each as high up the page as it fits
  Skyline,  ///< largest box first, each where its bottom edge ends highest up on the first page it fits
  Shelf,    ///< rows of pieces, tallest first, each row as high as its first piece
};

struct LayoutOptions {
  PaperSize paper;            ///< portrait size; `landscape` swaps it
  bool landscape = false;
  double margin = 10;         ///< mm on every side, at least 6.35 (the printable limit of most printers)
  SizeMode size_mode = SizeMode::Fit;
  double size = 0;            ///< meaning per size_mode
  Oversize oversize = Oversize::Tile;
  double tile_overlap = 10;   ///< mm shared by neighbouring tiles of an oversized piece
  SplitStrategy split = SplitStrategy::Compact;  ///< how `Oversize::Split` cuts a piece into parts
  /// `Oversize::Split` on more than one page less than 45 % full: also cut parts of at most 85 % and 70 % of a
  /// page's width and height, and keep those where pages × 6 + parts is lower, or as low on fewer pages (a
  /// sprawling part that only just fits its page keeps the other parts off it). False: parts of a whole page
  /// only (the baseline).
  bool smaller_parts = true;
  /// With `smaller_parts`, on a layout still under 45 % full: the parts on its last page cut to half the split
  /// target (twice at most, while that lowers pages × 6 + parts), so they go into the free space on the pages
  /// before it. False: the baseline.
  bool split_last_page = true;
  TabMode tabs = TabMode::One;
  double tab_width = 5;       ///< tab height from its edge, mm
  double tab_angle = 45;      ///< degrees between a tab's side and its edge (clipped to the glued face's corner)
  /// Smallest edge id, font size in points (digits are 0.73 of it): ids go on their tab, else in their face,
  /// else just outside the cut with a leader, never smaller (docs/cli.md says why 6).
  double min_font = 6;
  double min_tab_width = 1;   ///< tabs shrunk below this are dropped (with a warning)
  TabPlacement tab_placement = TabPlacement::Search;
  double flat_angle = 3;      ///< folds bending less than this (degrees) are not drawn
  double piece_gap = 3;       ///< mm between packed pieces
  Packing packing = Packing::Fewest;
  std::string title;          ///< model name for the title block
  std::vector<std::string> notes;  ///< more lines in the title block, e.g. how the model was decimated
  /// Lines after `notes` whose text needs the scale the layout finds (mm per model unit), e.g. a size to
  /// print at for more detail: a page-fitted scale is only estimated before laying out.
  std::vector<ScaledNote> notes_at_scale;
  /// Model units; > 0: the unfolded shape is an approximation of the model, at most this far from it, which
  /// the title block states in mm at the printed size.
  double approximation_deviation = 0;
  /// Pages one layout may have (ResourceLimits::pages): more (a small model at a scale of 300 would tile into
  /// 56 401 pages, a larger scale exhausts memory) is refused with LayoutLimitError, tiles before their pages
  /// are made.
  int max_pages = ResourceLimits{}.pages;
};

/// Lays out `net` (the unfolding of `mesh`). Deterministic.
/// \throw LayoutOptionError for an option out of range (margin too small or too large for the paper, tab sizes,
///        angles, font), LayoutLimitError for more pages than `max_pages`, UsageError for other impossible
///        requests, TopologyError when the net does not match the mesh.
/// With `Oversize::Split` and an explicit size, pieces larger than a page are first cut into parts
/// (layout/split.h); a single face larger than a page is still tiled.
Sheets layout_sheets(const Mesh& mesh, const Net& net, const LayoutOptions& options);

}  // namespace flowfold
