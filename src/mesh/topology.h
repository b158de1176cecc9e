#pragma once
// Edge and face adjacency of a triangle mesh, derived from its faces only.
// Edge k of face f runs from corner k to corner (k+1) % 3.
#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// An undirected edge with every face side that uses it.
struct Edge {
  int v0, v1;                      ///< v0 < v1
  std::vector<std::array<int, 2>> sides;  ///< (face, k) pairs; 1 side = boundary, 2 = manifold, more = non-manifold
};

struct Topology {
  std::vector<Edge> edges;                   ///< deterministic order: by (v0, v1)
  std::vector<std::array<int, 3>> face_edge; ///< #F×3 edge index of face f's edge k
  /// #F×3 the face across edge k of face f, or -1 on a boundary or non-manifold edge.
  std::vector<std::array<int, 3>> neighbor;
  /// #F×3 which edge of neighbor[f][k] is the shared one (so neighbor[n][neighbor_edge[f][k]] == f), -1 if none.
  std::vector<std::array<int, 3>> neighbor_edge;

  int num_edges() const { return static_cast<int>(edges.size()); }
};

/// Builds the topology of `faces` over `num_vertices` vertices. O(F log F).
Topology build_topology(int num_vertices, const std::vector<Triangle>& faces);

/// Connected components over faces through manifold edges: component id per face, ids 0.. in order of
/// their smallest face. Returns the number of components.
int face_components(const Topology& topo, std::vector<int>& component_of_face);

/// Vertices, edges and faces of one component; V − E + F is its Euler characteristic (2 for a closed sphere).
struct ComponentCounts {
  int vertices = 0, edges = 0, faces = 0;
  int euler() const { return vertices - edges + faces; }
};
/// Counts per component (`component` from face_components, `count` of them). A vertex shared by two
/// components (non-manifold) counts in both; an edge counts in the component of its first side's face.
std::vector<ComponentCounts> component_counts(const std::vector<Triangle>& faces, const Topology& topo,
                                              const std::vector<int>& component, int count);

}  // namespace flowfold
