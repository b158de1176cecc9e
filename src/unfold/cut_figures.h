#pragma once
// What a builder cares about in a net's seams: how many flat faces the model has and whether they stay whole,
// how many edges must be glued, and how long the cuts are. Counted from the net's own geometry, so the figures
// hold whatever route made the net.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

/// Per topology edge, what it is in the net.
enum class SeamKind {
  kHinge,      ///< a fold (or a flat hinge inside a flat face)
  kClosedCut,  ///< cut in the tree, but both sides land on the same 2D segment of one piece: not a cut at all
  kGlued,      ///< a real cut: two edges of the sheet glued together
  kBoundary,   ///< a boundary (or non-manifold) edge of the model: an outline, never glued
};

struct CutFigures {
  int faces = 0;          ///< faces of the model as a builder counts them: flat regions plus lone triangles
  int flat_faces = 0;     ///< flat regions of two or more triangles (Net::face_region)
  int glued_edges = 0;    ///< glued edges, a run of collinear cut edges between the same two faces counted once
  int flat_cuts = 0;      ///< cut edges inside a flat face that do not close (a seam across a flat wall)
  int closed_cuts = 0;    ///< tree cuts inside flat faces that close up (drawn as nothing)
  double cut_length = 0;  ///< total length of the glued edges, model units (net.positions)
  double flat_cut_length = 0;   ///< of which inside flat faces
  std::vector<SeamKind> seam;   ///< per topology edge
  std::vector<int> glued_id;    ///< per topology edge: its glued edge (0..glued_edges-1), -1 if not glued
};

/// The figures of `net` (a net of `mesh`, topo = build_topology(mesh)). Two sides "land on the same segment"
/// when their 2D end points agree within 1e-9 of the edge's length.
CutFigures cut_figures(const Mesh& mesh, const Topology& topo, const Net& net);

}  // namespace flowfold
