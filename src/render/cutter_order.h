#pragma once
// The order a cutting machine or plotter runs a page in (docs/cutters.md, "Path order"): fold lines that meet
// end to end are joined into polylines (per piece and kind), and every piece is run as its folds (of every kind
// in one go, or kind by kind with CutterOptions::group_tools), then its inner cuts, then its outline, so a piece
// is cut free only after it is scored. The
// pieces, and the strokes inside each of those stages, are ordered to keep the travel with the pen (knife,
// beam) raised short: greedy nearest neighbour with direction flips, then 2-opt and Or-opt moves, and closed
// loops entered at their best corner. Deterministic: the page decides everything, no randomness.
// Millimetres, page coordinates (origin top-left, y down).
#include <vector>

#include "layout/sheets.h"
#include "render/cutter_paths.h"

namespace flowfold {

/// What draws a stroke: one layer (DXF), colour and Inkscape layer (SVG) or pen (HPGL) each.
enum class CutterTool { Mountain, Valley, Tab, Cut };

/// One stroke of the machine: pen down at points[0] through every point (and back to points[0] when
/// `closed`: a closed stroke starts and ends at its first point).
struct CutterStroke {
  std::vector<Vec2> points;
  bool closed = false;
  CutterTool tool = CutterTool::Cut;
  bool perforated = false;  ///< drawn in dashes of CutterOptions::perforation
  int piece = -1;           ///< index into Sheets::pieces, -1 when not known
};

struct CutterPlan {
  std::vector<CutterStroke> strokes;  ///< in machine order
  Vec2 start{0, 0};                   ///< where the machine starts (the page's bottom-left corner, HPGL's 0,0)
  double pen_up_mm = 0;               ///< travel with the pen raised: from `start` through every stroke
                                      ///< (perforation gaps included), see pen_up_travel
};

/// The strokes of `page` in machine order. With `options.order_paths` false: the order of the page, one
/// two-point stroke per fold line, all folds before all cuts (what flowfold wrote before, kept as the
/// baseline of tests and benchmarks).
CutterPlan plan_cutter_page(const Page& page, const CutterOptions& options = {});

/// Joins segments that meet end to end (within 1e-6 mm) into as few polylines as the graph allows (one per
/// connected part when every point has an even number of ends, else half the odd points'), each segment used
/// once; a polyline that comes back to its start is `closed`. Order and directions follow the input.
std::vector<CutterStroke> join_segments(const std::vector<Segment>& segments);

/// Pen-up travel in mm of running `strokes` in order from `start`: the moves to each stroke's (or, when
/// perforated, each dash's) first point. \param perforation the dash pattern of perforated strokes.
double pen_up_travel(const std::vector<CutterStroke>& strokes, const Vec2& start,
                     const std::vector<double>& perforation);

/// The "on" pieces of a dash pattern along a polyline (closed: back to its first point), the pattern running on
/// across corners; each piece is a polyline. An empty pattern gives the polyline itself.
std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, bool closed,
                                             const std::vector<double>& pattern);

/// The SVG/DXF name and the HPGL pen of each tool (docs/cutters.md): cut 1, mountain 2, valley 3, tab 4.
int hpgl_pen(CutterTool tool);

}  // namespace flowfold
