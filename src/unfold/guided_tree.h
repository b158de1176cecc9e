#pragma once
// A start tree that follows the net of a coarser version of the mesh (ours, a multilevel start for Tabu).
// Each fine face takes a target in the plane: where the coarse net puts the point of the coarse surface
// nearest to it. The fine net is grown so that every face lands as close to its target as it can, so it
// inherits the coarse net's overall arrangement and its overlaps are small and local (docs/benchmarks.md,
// "Session 7"). Face indices are mesh face indices; parent[f] == -1 at each piece's root.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/placement.h"

namespace flowfold {

/// For every face of `fine`, the face of `coarse` nearest to its centroid among those facing the same way
/// (normals less than 90° apart), or the nearest of all when none does. Both meshes describe about the same
/// surface (e.g. `coarse` decimated from `fine`). Searches a uniform grid over the coarse centroids. \pre coarse has faces.
std::vector<int> nearest_coarse_faces(const Mesh& fine, const Mesh& coarse);

/// Where point p lands in the coarse net: its nearest point on coarse face c, in barycentric coordinates,
/// mapped by the face's 2D corners `coarse_corners[c]`.
Vec2 coarse_net_point(const Mesh& coarse, const std::vector<Corners2>& coarse_corners, int c, const Vec3& p);

/// Grows a tree over each component of `mesh` in Prim order of the distance between a face's placed centroid
/// and its target, the coarse net point of its centroid on `coarse_face[f]` (nearest_coarse_faces). Each
/// component's first face is the root, turned and moved onto its corners' targets. O(n log n).
std::vector<int> guided_tree(const Mesh& mesh, const Topology& topo, const Mesh& coarse,
                             const std::vector<Corners2>& coarse_corners, const std::vector<int>& coarse_face);

}  // namespace flowfold
