#include "mesh/topology.h"

#include <algorithm>
#include <numeric>

namespace flowfold {

Topology build_topology(int num_vertices, const std::vector<Triangle>& faces) {
  struct HalfKey {
    int v0, v1, face, k;
  };
  std::vector<HalfKey> keys;
  keys.reserve(faces.size() * 3);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    for (int k = 0; k < 3; ++k) {
      int a = faces[f][k], b = faces[f][(k + 1) % 3];
      keys.push_back({std::min(a, b), std::max(a, b), f, k});
    }
  }
  std::sort(keys.begin(), keys.end(), [](const HalfKey& x, const HalfKey& y) {
    if (x.v0 != y.v0) return x.v0 < y.v0;
    if (x.v1 != y.v1) return x.v1 < y.v1;
    if (x.face != y.face) return x.face < y.face;
    return x.k < y.k;
  });
  (void)num_vertices;

  Topology topo;
  topo.face_edge.assign(faces.size(), {-1, -1, -1});
  topo.neighbor.assign(faces.size(), {-1, -1, -1});
  topo.neighbor_edge.assign(faces.size(), {-1, -1, -1});
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    Edge e{keys[i].v0, keys[i].v1, {}};
    while (j < keys.size() && keys[j].v0 == e.v0 && keys[j].v1 == e.v1) {
      e.sides.push_back({keys[j].face, keys[j].k});
      topo.face_edge[keys[j].face][keys[j].k] = topo.num_edges();
      ++j;
    }
    if (e.sides.size() == 2 && e.sides[0][0] != e.sides[1][0]) {
      auto [f0, k0] = e.sides[0];
      auto [f1, k1] = e.sides[1];
      topo.neighbor[f0][k0] = f1;
      topo.neighbor_edge[f0][k0] = k1;
      topo.neighbor[f1][k1] = f0;
      topo.neighbor_edge[f1][k1] = k0;
    }
    topo.edges.push_back(std::move(e));
    i = j;
  }
  return topo;
}

int face_components(const Topology& topo, std::vector<int>& component_of_face) {
  const int nf = static_cast<int>(topo.neighbor.size());
  component_of_face.assign(nf, -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < nf; ++seed) {
    if (component_of_face[seed] >= 0) continue;
    component_of_face[seed] = count;
    stack.push_back(seed);
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      for (int n : topo.neighbor[f]) {
        if (n >= 0 && component_of_face[n] < 0) {
          component_of_face[n] = count;
          stack.push_back(n);
        }
      }
    }
    ++count;
  }
  return count;
}

std::vector<ComponentCounts> component_counts(const std::vector<Triangle>& faces, const Topology& topo,
                                              const std::vector<int>& component, int count) {
  std::vector<ComponentCounts> counts(count);
  std::vector<std::pair<int, int>> component_vertex;
  component_vertex.reserve(3 * faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    ++counts[component[f]].faces;
    for (int v : faces[f]) component_vertex.push_back({component[f], v});
  }
  std::sort(component_vertex.begin(), component_vertex.end());
  component_vertex.erase(std::unique(component_vertex.begin(), component_vertex.end()), component_vertex.end());
  for (const auto& cv : component_vertex) ++counts[cv.first].vertices;
  for (const Edge& e : topo.edges) ++counts[component[e.sides[0][0]]].edges;
  return counts;
}

}  // namespace flowfold
