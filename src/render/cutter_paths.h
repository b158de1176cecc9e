#pragma once
// What a cutting machine needs from a laid-out page: each piece's outline (its tabs included) as ONE closed
// loop, cuts inside a piece as their own loops, and the fold lines to score, in the order a machine should
// run them (scores, inner cuts, outer cuts: a piece cut free first would shift under the blade). Shared by
// the cutter SVG, DXF and HPGL writers. Millimetres, page coordinates (origin top-left, y down).
#include <vector>

#include "layout/sheets.h"

namespace flowfold {

/// A polyline; `closed` loops do not repeat their first point at the end.
struct CutterPath {
  std::vector<Vec2> points;
  bool closed = false;
  int piece = -1;  ///< index into Sheets::pieces (from the page's faces), -1 when not known
};

/// What a machine does along one kind of fold line: score it (one solid line on its own layer, colour or pen),
/// perforate it (cut through in dashes of CutterOptions::perforation), or leave it out.
enum class FoldAction { Score, Perforate, Skip };

struct CutterOptions {
  FoldAction mountain = FoldAction::Score;
  FoldAction valley = FoldAction::Score;
  FoldAction tab = FoldAction::Score;  ///< the hinges of glue tabs
  std::vector<double> perforation;     ///< mm on/off for the kinds that are perforated
  bool order_paths = true;             ///< join and order strokes for short pen-up travel (cutter_order.h)
  bool group_tools = false;            ///< each piece's folds kind by kind (fewer tool changes, more travel)
  bool engrave_labels = true;          ///< piece names and edge ids (DXF ENGRAVE layer)
  double stroke_width = 0.025;         ///< mm, hairline: cutter software cuts it instead of tracing it
};

/// A fold line a machine draws, with its kind and the piece it lies in (-1 when not known).
struct ScoreLine {
  Segment line;
  FoldKind kind = FoldKind::Mountain;
  int piece = -1;
};

/// The action `options` asks for on folds of `kind`.
FoldAction fold_action(const CutterOptions& options, FoldKind kind);

struct CutterPaths {
  std::vector<CutterPath> outer;   ///< one closed loop per piece outline with its tabs
  std::vector<CutterPath> inner;   ///< closed cuts with paper around them (holes, pinched pockets)
  std::vector<CutterPath> open;    ///< cut chains that do not close (pieces cut by a tile window)
  std::vector<ScoreLine> scores;   ///< fold lines to score or perforate, each once, in page order
};

/// The fold lines a machine draws (those whose action is not Skip), each with the piece whose face or tab it
/// borders, then chains the page's cut segments into loops: each distinct segment is used once (duplicates dropped),
/// end points closer than 1e-6 mm are one point. Loops are traced with the planar "next edge clockwise" rule,
/// so a piece whose outline touches itself still gives one closed loop; a loop is kept when the side it
/// faces is not paper (tested against the page's faces and tabs). Deterministic: page order decides.
CutterPaths cutter_paths(const Page& page, const CutterOptions& options = {});

/// The "on" pieces of a dash pattern along a segment (pattern in mm, alternating on/off, starting on).
/// An empty pattern gives the segment itself.
std::vector<Segment> dash_segment(const Segment& s, const std::vector<double>& pattern);

/// Length of a path in mm, the closing side included when `closed`.
double path_length(const CutterPath& path);

}  // namespace flowfold
