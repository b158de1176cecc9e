#pragma once
// Cutting a flat face once instead of freeing it. Where no net keeps a flat face whole (a wall whose window
// reveal cannot fold out of its opening), one straight seam across the face is usually enough: the two halves
// stay whole, each its own rigid flat face, and only the triangle edges along the seam may be cut. The seam
// runs across the face's shortest way (perpendicular to its longest axis), through the middle of the hole
// nearest to where the face overlaps (so a holed wall falls apart into two halves around the hole), or through
// the overlap itself when the face has no hole.
// Face indices are mesh face indices; edge k of f runs from corner k to corner k+1 (mesh/topology.h).
#include <vector>

#include "mesh/topology.h"
#include "unfold/flat_regions.h"

namespace flowfold {

/// Where to cut one region: `faces`, its faces that take part in overlaps (at least one).
struct RegionCut {
  int region = -1;
  std::vector<int> faces;
};

/// `flat` with each listed region cut once across as above. A region becomes the edge-connected parts of its
/// faces on either side of the seam: each part of two or more faces a region of its own (same plane and
/// canonical corners, a spanning tree of its own inner edges locked), a part of one triangle a free face. The
/// other regions keep their ids; the new parts are appended. Deterministic.
FlatRegions split_regions_once(const Topology& topo, const FlatRegions& flat, const std::vector<RegionCut>& cuts);

/// The inner edges of `before`'s regions that `after` no longer keeps inside one region (the seams a split may
/// cut), counted once each.
int seam_edges_opened(const Topology& topo, const FlatRegions& before, const FlatRegions& after);

}  // namespace flowfold
