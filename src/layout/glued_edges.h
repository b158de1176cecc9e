#pragma once
// Which cut edges of a net a person glues. A cut pair whose two sides land on the same 2D segment of one
// piece is *closed*: not a cut at all (inside a flat region every spanning tree leaves such edges), so it
// gets no line, no tab and no id. Consecutive collinear cut edges along one outline side that are glued to
// one neighbouring outline side (also consecutive and collinear) form ONE glued edge: one id, one tab.
// Found from the net's 2D corners alone, so it does not depend on how the unfold tree was chosen.
#include <array>
#include <vector>

#include "layout/folds.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

/// One side of a cut edge: edge `k` (corner k → k + 1) of mesh face `face`; the face is on its left in the net.
struct EdgeSide {
  int face = -1, k = 0;
  bool operator==(const EdgeSide&) const = default;
};

/// A glued edge: one or more cut edges, in order along side 0 (on side 1 they run the other way).
struct GluedEdge {
  std::vector<int> edges;                      ///< mesh edges (Topology::edges), in order along side 0
  std::array<std::vector<EdgeSide>, 2> sides;  ///< per side, its members in order along that side
  /// Per side: the straight base from its first member's start to its last member's end, in net units,
  /// running in the direction of that side's faces (counter-clockwise: the piece is on its left).
  std::array<std::array<Vec2, 2>, 2> base;
};

struct GluedEdges {
  std::vector<GluedEdge> glued;  ///< glued[i] has id i + 1; side 0 holds the member met first (see below)
  std::vector<int> glued_of;     ///< per mesh edge: index into `glued`, -1 for hinges, boundaries, closed cuts
  std::vector<char> closed;      ///< per mesh edge: 1 for a closed cut
  int closed_cuts = 0;           ///< closed cut edges
  int merged = 0;                ///< cut edges that joined another one's glued edge (cut edges − glued edges
                                 ///< − closed cuts)
};

struct GluedEdgeOptions {
  /// Two sides coincide when their end points are this close, relative to their piece's bounding-box
  /// diagonal: far below any printed size, far above the unfolding's rounding (about 1e-12).
  double closed_tolerance = 1e-7;
  /// Two members are collinear when the sine of the angle between them is below this (0.006°).
  double collinear_tolerance = 1e-4;
};

/// Groups the cut pairs of `net` (EdgeRole::CutPair in `edges`) into glued edges and closed cuts. Glued edges
/// are numbered in the order their first member is met: pieces in order, their faces in order, edges
/// k = 0, 1, 2. `piece_of[f]` is the piece index of face f. Deterministic.
GluedEdges find_glued_edges(const Net& net, const Topology& topo, const NetEdges& edges,
                            const std::vector<int>& piece_of, const GluedEdgeOptions& options = {});

}  // namespace flowfold
