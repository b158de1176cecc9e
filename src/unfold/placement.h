#pragma once
// Isometric 2D placement of faces along an unfold tree, and the simplest tree (breadth-first).
// Face indices are mesh face indices (0-based); parent[f] == -1 at the root of each piece.
#include <array>
#include <memory>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

struct FlatRegions;

/// 2D corners of a face, in the order of mesh.faces[f], counter-clockwise.
using Corners2 = std::array<Vec2, 3>;

/// Places face f as a root: corner 0 at the origin, corner 1 on the +x axis, CCW.
Corners2 place_root_face(const Mesh& mesh, int f);

/// Places face f hinged on its neighbour g across f's edge `k` (corner k → k+1), g's corners being `g_corners`.
/// The two hinge corners are copied from `g_corners` (the very same doubles), so touching along a hinge is exact;
/// the third corner is put on the left of the directed edge (CCW, never mirrored), at its 3D distances.
/// \pre topo.neighbor[f][k] == g.
Corners2 place_child_face(const Mesh& mesh, const Topology& topo, int f, int k, const Corners2& g_corners);

/// Where face f's third corner lies in the frame of its edge k (corner k → k+1): along = t·|edge|,
/// across (left) = h·|edge|, returned as (t, h). Depends on the 3D face only, so a tree can keep it per edge.
using EdgeFrame = std::array<double, 2>;
EdgeFrame face_edge_frame(const Mesh& mesh, int f, int k);

/// place_child_face with f's edge frame `th` = face_edge_frame(mesh, f, k) given: the very same doubles.
Corners2 place_child_on_hinge(const Topology& topo, int f, int k, const EdgeFrame& th, const Corners2& g_corners);

/// The edge index k of f (0..2) that f shares with its dual neighbour g, or -1 if they are not neighbours.
int shared_edge(const Topology& topo, int f, int g);

/// Breadth-first spanning forest of the dual graph: one tree per connected component, rooted at the
/// component's smallest face; neighbours visited in edge order. Returns parent per face (-1 at roots).
std::vector<int> breadth_first_tree(const Mesh& mesh, const Topology& topo);

/// Places every face isometrically by unfolding from its piece's root along `parent` (double precision),
/// every face CCW, and fills Net::pieces (one per tree, faces parents first, pieces in order of their roots' face index).
/// `positions` = mesh.positions, overlaps = 0 (not counted here), scale = 1.
/// With `flat`, the faces of each flat region are placed as one rigid polygon (unfold/flat_regions.h).
/// \throw std::invalid_argument when `parent` is not a forest of dual edges.
Net make_net(const Mesh& mesh, const Topology& topo, const std::vector<int>& parent,
             std::shared_ptr<const FlatRegions> flat = nullptr);

}  // namespace flowfold
