#pragma once
// Glue tab placement, the layout stage after the cut edges are numbered: a tab on every glued edge where one
// fits clear of its piece and of the tabs placed before it. Internal to the layout module.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "layout/glued_edges.h"
#include "layout/layout.h"
#include "layout/tabs.h"

namespace flowfold::layout_detail {

constexpr double kPi = 3.14159265358979323846;

struct PlacedTab {
  std::vector<Vec2> polygon;  ///< its base (polygon[0] → polygon[1]) lies on its glued edge's side
  double height;
};

/// Per glued edge (index into GluedEdges::glued), per side: the tab placed there, if any.
using TabPlan = std::vector<std::array<std::optional<PlacedTab>, 2>>;

/// What tab placement reads: the options (tabs, tab_width, tab_angle, min_tab_width, tab_placement), the mesh
/// faces with the 3D corners the net unfolds (a tab at an edge's end keeps inside the corner angle of the
/// face it is glued under), the glued edges and the piece of each face.
struct TabInput {
  const LayoutOptions& options;
  const std::vector<Triangle>& faces;
  const std::vector<Vec3>& positions;
  const GluedEdges& glued;
  const std::vector<int>& piece_of;
};

struct TabResult {
  TabPlan plan;
  int dropped = 0;        ///< tabs that found no room (Sheets::tabs_dropped)
  int dropped_slits = 0;  ///< of those, on slits (Sheets::tabs_dropped_slits)
  std::vector<SlitApex> slits;  ///< those slits, in the order of their glued edges' ids (Sheets::slits)
  int shrunk = 0;         ///< placed lower or steeper than asked (Sheets::tabs_shrunk)
  int narrowed = 0;       ///< placed on part of their edge (Sheets::tabs_narrowed)
  std::optional<std::string> warning;  ///< which were left out and why, for Sheets::warnings
};

/// Places the tabs at `s` mm per net unit. `grids[p]` holds piece p's triangles (mm); `tab_grids[p]` comes in
/// empty (of the piece's extent) and goes out holding the tabs placed on piece p. Deterministic.
TabResult place_tabs(const TabInput& in, double s, const std::vector<PolygonGrid>& grids,
                     std::vector<PolygonGrid>& tab_grids);

}  // namespace flowfold::layout_detail
