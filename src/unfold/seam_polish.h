#pragma once
// Seam polishing: among overlap-free nets, move the seams onto the model's sharp edges and shorten them.
// Once Tabu has a net with no overlap, edge swaps (hinge a cut edge, cut a tree edge on the cycle that closes)
// lower a cut cost that grows with an edge's length and its flatness, and are made only where the moved side
// still overlaps nothing. Deterministic: no clock, no randomness, a budget of faces placed.
// Face indices are mesh face indices; edge k of f runs from corner k to corner k+1 (mesh/topology.h).
#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/flat_regions.h"
#include "unfold/net.h"

namespace flowfold {

struct SeamPolishOptions {
  /// Faces placed while trying swaps, in all (the work's measure); 0: 40 per face of the mesh.
  long max_faces_placed = 0;
  int passes = 3;              ///< sweeps over the cut edges, costliest first; stops early once a sweep changes nothing
  int cuts_tried = 16;         ///< tree edges tried per cut edge, cheapest first
  int max_cycle = 4096;        ///< tree path length beyond which a cut edge is left as it is
  /// The cost of a cut ending at a smooth interior vertex (unfold/cut_ends.h: a slit no glue tab fits), in
  /// mean edge lengths; less towards a sharp corner, nothing on a boundary. 0: ends cost nothing.
  double end_cost = 4.0;
  /// A glued edge shorter than `short_cut_length` mean edge lengths has no room for a glue tab at the size its
  /// model is printed (decimated to a median printed edge of --min-edge): cutting it costs up to
  /// `short_cut_cost` mean edge lengths more, the shorter the more. 0: no such cost.
  double short_cut_cost = 4.0;
  double short_cut_length = 0.35;
  /// The flat regions the net keeps whole (the ones Tabu ran with), or null. A piece whose regions are not all
  /// whole is left untouched.
  std::shared_ptr<const FlatRegions> flat;
};

struct SeamPolishResult {
  double cost_before = 0, cost_after = 0;  ///< total cut cost of the net's glued edges and of their ends
  long swaps = 0;
  long faces_placed = 0;
};

/// The cost of cutting the edge shared by two faces with unit normals n1, n2 over `length`: length times a
/// weight from 4 (flat) down to 1 (a right angle or sharper), so seams prefer creases and short runs.
double seam_cost(double length, const Vec3& n1, const Vec3& n2);

/// Polishes the seams of `net` (a net of `mesh`, topo = build_topology(mesh)) in place: only its overlap-free
/// pieces change, each stays overlap-free and isometric, and the total cut cost never rises.
SeamPolishResult polish_seams(const Mesh& mesh, const Topology& topo, Net& net, const SeamPolishOptions& options = {});

}  // namespace flowfold
