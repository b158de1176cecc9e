#pragma once
// The intrinsic Delaunay cotan Laplacian (Bobenko & Springborn 2007): the cotan Laplacian of the surface's
// intrinsic Delaunay triangulation, found by flipping edges on the edge lengths alone (the surface, its metric
// and its vertices stay the same; only which vertex pairs are joined changes). Its off-diagonal weights are never
// negative, so a flow solving with it (cMCF's stiffness) moves a vertex towards a weighted mean of its
// neighbours: the input's obtuse triangles, whose negative cotan weights fold the arms of a cactus-like shape as
// their mass shrinks, no longer push a vertex outward.
#include "mesh/operators.h"

namespace flowfold {

struct IntrinsicDelaunayReport {
  int flips = 0;           ///< edge flips made
  bool complete = true;    ///< false when the flip budget ran out before every edge was Delaunay
};

/// L as cotan_laplacian (#V×#V, symmetric, negative semi-definite, L·1 = 0) but of the intrinsic Delaunay
/// triangulation of `faces` with the edge lengths of `positions`. Boundary edges are never flipped. On a mesh
/// already Delaunay it equals cotan_laplacian. \pre faces form a manifold, consistently oriented surface.
SparseMatrix intrinsic_delaunay_laplacian(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces,
                                          IntrinsicDelaunayReport* report = nullptr);

}  // namespace flowfold
