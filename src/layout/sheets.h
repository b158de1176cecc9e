#pragma once
// The hand-off between layout and rendering: pages of placed pieces, in millimetres, origin at the page's
// top-left corner, x to the right, y down (the way PDF/SVG/PNG pages are read). Layout decides where every
// line and label goes and what it means; how a kind of line looks (colour, width, dash) is the renderer's
// business, taken from an output profile.
#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "unfold/slit_split.h"

namespace flowfold {

/// A straight line on a page, end points in mm.
struct Segment {
  Vec2 a, b;
};

/// What a fold line is: folded away from the viewer (mountain), towards the viewer (valley), or the hinge
/// between a face and its glue tab (folded back like a mountain, drawn in its own style).
enum class FoldKind { Mountain, Valley, Tab };

struct FoldLine {
  Segment line;
  FoldKind kind = FoldKind::Mountain;
  double angle_deg = 0;  ///< unsigned dihedral bend: 0 flat, 90 for a cube edge
};

/// A glue tab: a convex polygon (trapezoid or triangle) whose first two points are its base on the edge.
/// The base may be shorter than its glued edge (a tab made narrower to fit), and a glued edge may join
/// several collinear mesh edges; `face`, `corner`, `glued_to` and `edge` name the one under the base's middle.
struct Tab {
  std::vector<Vec2> polygon;  ///< base first (in the direction of its face's edge), then the free side
  int edge_id = 0;
  int face = -1;      ///< mesh face it hangs on; `edge` is that face's corner `corner` → `corner` + 1
  int corner = 0;
  int glued_to = -1;  ///< mesh face it is glued under (across the cut edge)
  Segment edge;       ///< that mesh edge on the page (mm), in the direction of `face`
};

enum class LabelKind { EdgeId, Piece, Title, Note, PageNumber };

/// A line of text centred on `center`, baseline along `angle_rad` (0 = left to right on the page, positive
/// turns clockwise on the page since y is down). The renderer fits it into `height` × `max_width` mm.
struct Label {
  std::string text;
  Vec2 center;
  double angle_rad = 0;
  double height = 3;     ///< cap height of the text in mm
  double max_width = 0;  ///< the text is shrunk to fit this width (mm); 0 = no limit
  LabelKind kind = LabelKind::Note;
};

/// Page decorations that are not part of the model: title block frame, scale bar, legend swatches, crop marks.
enum class MarkKind { Frame, ScaleBar, CropMark, LegendCut, LegendMountain, LegendValley, LegendTab };
struct Mark {
  Segment line;
  MarkKind kind = MarkKind::Frame;
};

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool contains(const Vec2& p, double eps = 1e-9) const {
    return p.x() >= x0 - eps && p.x() <= x1 + eps && p.y() >= y0 - eps && p.y() <= y1 + eps;
  }
};

/// One sheet of paper. `printable` is the area inside the margins; the renderer clips every page to it,
/// which is what makes tiled pieces (drawn beyond one page) print only their share.
struct Page {
  double width = 210, height = 297;   ///< paper size, mm
  Rect printable;
  Rect content;                       ///< where the model may be drawn: `printable`, less the footer on tiles
  std::vector<Segment> cuts;          ///< cut lines (piece outline and tab outlines)
  std::vector<FoldLine> folds;        ///< folds that are drawn (flatter than the flat angle are left out)
  std::vector<Tab> tabs;
  std::vector<std::array<Vec2, 3>> faces;  ///< every placed triangle (for fills and for overlap checks)
  std::vector<int> face_piece;        ///< per entry of `faces`: index into Sheets::pieces
  std::vector<int> face_mesh;         ///< per entry of `faces`: its mesh face (for textures and colours)
  std::vector<Label> labels;
  std::vector<Segment> leaders;       ///< short lines from an edge to its id printed outside the piece
  std::vector<Mark> marks;
  bool tiled = false;                 ///< shows a window of a piece larger than a page
};

/// A piece as laid out: which page(s) it is on and its placement, for reports and tests.
struct PlacedPiece {
  std::string name;                  ///< "A", "B", ..., "Z", "AA", ...
  int net_piece = 0;                 ///< index into Net::pieces of the net given to layout
  int part = 0;                      ///< which part of that net piece (`--oversize split`), 0 when not split
  std::vector<int> pages;            ///< pages it is drawn on (several when tiled)
  double width = 0, height = 0;      ///< its bounding box on the page (tabs included), mm
};

/// An edge id printed on its partner's side only: `piece` (an index into Sheets::pieces) has no room for it clear
/// of other ids; its page's footer says so.
struct OneSidedId {
  int id = 0;  ///< 1-based, as edge_id_text prints it
  int piece = 0;
};

struct Sheets {
  std::vector<Page> pages;
  std::vector<PlacedPiece> pieces;
  double scale = 1;                  ///< mm on the sheet per model unit of the input mesh
  double margin = 10;                ///< mm
  std::string title;                 ///< model name, used for the title block and PDF metadata
  int cut_pairs = 0;                 ///< glued edges, each with one id printed twice (see closed_cuts, merged_cuts)
  int closed_cuts = 0;               ///< cut edges whose two sides coincide on the sheet: not drawn, not glued
  int merged_cuts = 0;               ///< cut edges joined to a collinear neighbour's glued edge (one id, one tab)
  int split_cuts = 0;                ///< tree edges cut by `--oversize split` (each is one more cut pair)
  int tabs_shrunk = 0;               ///< tabs placed lower than the requested tab width to keep clear
  int tabs_dropped = 0;              ///< tabs that could not be placed without overlap (id still printed)
  int tabs_dropped_slits = 0;        ///< of those, on slits: both sides of the cut meet at one corner on the sheet
  std::vector<SlitApex> slits;       ///< those slits: their sides' faces and apex (unfold/slit_split.h parts them)
  int tabs_narrowed = 0;             ///< of the placed tabs, those on only part of their edge (to keep clear)
  double min_font = 6;               ///< pt: the floor of edge ids (LayoutOptions::min_font)
  int ids_on_tabs = 0, ids_in_faces = 0;  ///< edge ids placed at or above the floor, on a tab / in a face
  int ids_outside = 0;               ///< edge ids at the floor just outside their cut, with a leader
  int ids_crowded = 0;               ///< edge ids with no room at the floor: printed at it, over other ink
  std::vector<OneSidedId> ids_one_sided;  ///< ids left off one side (no room there clear of other ids), by id
  std::vector<std::string> warnings; ///< for the CLI to print (library code never prints)
};

}  // namespace flowfold
