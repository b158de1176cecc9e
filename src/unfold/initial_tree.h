#pragma once
// Start trees for Tabu Unfolding. Face indices are mesh face indices; parent[f] == -1 at each piece's root.
#include <vector>

#include "core/random.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"

namespace flowfold {

/// A direction uniform on the unit sphere, drawn from `rng`.
Vec3 random_direction(Rng& rng);

/// Steepest Edge unfolding (Schlickenrieder 1997): every vertex except the one extreme along `direction`
/// cuts its incident edge that rises most steeply along `direction`; the uncut edges' dual is the tree.
/// On non-convex or higher-genus meshes the uncut dual edges need not form a spanning tree, so the tree is
/// fixed up deterministically: uncut dual edges first, then cut ones, each taken when it joins two parts
/// (Kruskal order = topology edge order). One tree per connected component, rooted at its smallest face.
std::vector<int> steepest_edge_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction);

/// The order in which greedy_tree grows the net.
enum class GreedyOrder {
  kAcross,  ///< hinges whose edge is most perpendicular to the direction first (strips along it)
  kSweep,   ///< faces highest along the direction first (the net grows in bands across it)
  /// kSweep on pieces that are not closed spheres (Euler characteristic != 2: handles or boundaries), kAcross
  /// on spheres: Tabu solved each kind faster from that start (docs/benchmarks.md, "Session 6").
  kByTopology,
};

/// The order of each component (face_components' ids) for `order`: kAcross or kSweep, kByTopology resolved.
std::vector<GreedyOrder> component_orders(const Mesh& mesh, const Topology& topo, GreedyOrder order);
/// The same from the components' counts (component_counts), when they are at hand.
std::vector<GreedyOrder> component_orders(const std::vector<ComponentCounts>& counts, GreedyOrder order);

/// Greedy overlap-avoiding growth (ours, a start for Tabu): from each component's root, grow the net one hinge
/// at a time in its order (Prim order on the key), and accept a face only where it overlaps nothing placed so
/// far; when every candidate overlaps, take the one with the fewest overlaps. Nets of gently curved meshes come
/// out overlap-free or nearly so. `orders`: one per component, as component_orders gives. O(n log n).
std::vector<int> greedy_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction,
                             const std::vector<GreedyOrder>& orders);
/// The same order (kByTopology: resolved per component) on every component.
std::vector<int> greedy_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction,
                             GreedyOrder order = GreedyOrder::kAcross);

/// A spanning forest of the dual graph that prefers the edges with `preferred[e] != 0` (topology edge index),
/// then the others, each in edge order; rooted at each component's smallest face.
std::vector<int> spanning_forest(const Topology& topo, const std::vector<char>& preferred);

}  // namespace flowfold
