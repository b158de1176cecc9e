#pragma once
// Helpers shared by the mesh tests: paths into tests/data and a format-independent view of a mesh.
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"

namespace flowfold::test {

inline std::string data_path(const std::string& rel) { return std::string(FLOWFOLD_SOURCE_DIR) + "/tests/data/" + rel; }

/// The mesh as a sorted list of triangles, each the three corner positions rotated so the smallest comes
/// first (orientation kept): two meshes with the same surface compare equal whatever their vertex order.
/// `as_float` rounds coordinates to float first (to compare a text file with its binary float twin).
inline std::vector<std::array<std::array<double, 3>, 3>> canonical_triangles(const Mesh& m, bool as_float = false) {
  std::vector<std::array<std::array<double, 3>, 3>> out;
  for (const Triangle& t : m.faces) {
    std::array<std::array<double, 3>, 3> c;
    for (int k = 0; k < 3; ++k) {
      c[k] = {m.positions[t[k]].x(), m.positions[t[k]].y(), m.positions[t[k]].z()};
      if (as_float)
        for (double& x : c[k]) x = static_cast<float>(x);
    }
    int first = static_cast<int>(std::min_element(c.begin(), c.end()) - c.begin());
    std::rotate(c.begin(), c.begin() + first, c.end());
    out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The faces' total area.
inline double surface_area(const Mesh& m) {
  double a = 0;
  for (const Triangle& t : m.faces) a += face_area(m.positions, t);
  return a;
}

/// Edges with one face.
inline int boundary_edge_count(const Mesh& m) {
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  int n = 0;
  for (const Edge& e : topo.edges) n += e.sides.size() == 1;
  return n;
}

/// Six times the signed volume enclosed by the faces (positive when closed and outward).
inline double signed_volume6(const Mesh& m, int first_face = 0, int end_face = -1) {
  if (end_face < 0) end_face = m.num_faces();
  double v = 0;
  for (int f = first_face; f < end_face; ++f) v += m.corner(f, 0).dot(m.corner(f, 1).cross(m.corner(f, 2)));
  return v;
}

}  // namespace flowfold::test
