#pragma once
// Compact regions of a surface for segmentation (issue 20 item 2): seeds spread by farthest-point sampling over
// the dual graph, then every face joins its nearest seed (multi-source Dijkstra), so the regions are geodesic
// Voronoi cells: connected, round, of about equal area. Crossing a sharp edge costs more than crossing a smooth
// one, so region borders (later cuts) prefer creases.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"

namespace flowfold {

struct RegionPartitionOptions {
  /// A dual step between faces with unit normals n, m costs their centroid distance times
  /// 1 + crease_cost · (1 − n·m) / 2 (1 across a flat edge, 1 + crease_cost across a folded-flat one): the fronts
  /// slow down at creases, so the borders where they meet (later cuts) run along them.
  double crease_cost = 4.0;
};

/// Splits `faces` (mesh face indices, any order, no duplicates) into `count` regions (fewer when `faces` has
/// fewer faces; more when it is not connected through manifold edges: each part then gets seeds of its own).
/// Each region is connected through manifold edges and lists its faces in the order they were reached.
/// Deterministic: the first seed is the face farthest from the smallest face index. O(count · n log n).
std::vector<std::vector<int>> partition_regions(const Mesh& mesh, const Topology& topo, const std::vector<int>& faces,
                                                int count, const RegionPartitionOptions& options = {});

}  // namespace flowfold
