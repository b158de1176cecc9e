#pragma once
// The assembly guide: the model seen from the front, the side, the top and at an angle, every piece of the
// sheets in its own light colour with its name as printed on the sheets, and per piece the pieces it joins
// ("A joins B, C"). With `pieces`, also one small card per piece: the model turned to show that piece, its
// neighbours in their colours, the rest grey. Data only, in mm on pages like the sheets' (layout/sheets.h);
// render/guide_draw.h draws it with Cairo. Hidden surfaces: faces are drawn back to front (painter's order by
// depth), back faces of a closed model left out.
#include <array>
#include <string>
#include <vector>

#include "layout/sheets.h"
#include "mesh/mesh.h"
#include "render/profile.h"

namespace flowfold {

/// `--guide`: none, page (the views and the list of neighbours) or pieces (that, and a card per piece).
enum class GuideMode { None, Page, Pieces };

/// "none", "page", "pieces". \throw UsageError otherwise.
GuideMode parse_guide_mode(const std::string& text);

/// The light colour of sheet piece `index` (0 = A): hues a golden angle apart, two lightness steps, so
/// neighbouring letters differ and every colour stays light enough to print a dark letter over it.
Rgba guide_color(int index);

/// One face in a view, page mm (y down), in drawing order (back to front).
struct GuideTriangle {
  std::array<Vec2, 3> p;
  int piece = -1;                 ///< sheet piece (Sheets::pieces index), -1 when the sheets do not show the face
  double shade = 1;               ///< the piece's colour is multiplied by this (lighting)
  std::array<bool, 3> seam{};     ///< edge k (p[k] → p[k+1]) borders another piece: drawn dark
  bool grey = false;              ///< drawn grey (a card's faces of other pieces)
  bool faded = false;             ///< drawn half way to white (a card's neighbours, so its own piece stands out)
};

struct GuideView {
  std::string caption;
  Rect box;                       ///< where the view is drawn (its caption above it)
  std::vector<GuideTriangle> triangles;
  std::vector<Label> names;       ///< piece names, each where most of that piece shows
  /// A card's ring around where its piece shows (radius 0: none), so a small piece is found at a glance.
  Vec2 ring_center{0, 0};
  double ring_radius = 0;
};

/// A colour sample and the text after it.
struct GuideSwatch {
  Rect box;
  int piece = 0;
};

struct GuidePage {
  std::vector<GuideView> views;
  std::vector<GuideSwatch> swatches;
  std::vector<Label> labels;      ///< title, notes, list lines, page number
};

struct GuidePiece {
  std::string name;               ///< as on the sheets
  Rgba color;
  std::vector<int> neighbours;    ///< sheet pieces it shares an edge with, ascending
  int first_page = 0;             ///< 1-based sheet page it is (first) printed on
};

struct AssemblyGuide {
  double width = 210, height = 297;  ///< page size, mm (the sheets')
  std::vector<GuidePiece> pieces;    ///< per Sheets::pieces entry
  std::vector<GuidePage> pages;      ///< empty for GuideMode::None
};

/// The guide of `sheets` (laid out from `mesh`, whose positions the views show). `first_page` is the
/// 1-based number of the guide's first page and `total_pages` the document's page count, for the page
/// numbers. Deterministic.
AssemblyGuide build_guide(const Mesh& mesh, const Sheets& sheets, GuideMode mode, int first_page, int total_pages);

/// How many pages build_guide will make for these sheets (the sheets' page numbers count them).
int guide_page_count(const Sheets& sheets, GuideMode mode);

/// Rewrites the sheets' "page p of N" to "page p of `total`" (the guide's pages counted).
void renumber_pages(Sheets& sheets, int total);

}  // namespace flowfold
