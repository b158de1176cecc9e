#pragma once
// Nets and independent checks shared by the layout and render tests.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "layout/sheets.h"
#include "mesh/generators.h"
#include "mesh/topology.h"
#include "unfold/initial_tree.h"
#include "unfold/placement.h"
#include "unfold/tabu.h"

namespace flowfold::testing {

/// An L-shaped prism: the L (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) extruded from z = 0 to z = 1, outward.
/// Its one concave edge is the vertical edge over (1,1).
inline Mesh make_l_prism() {
  Mesh m;
  const double xy[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int z = 0; z < 2; ++z)
    for (const auto& p : xy) m.positions.push_back(Vec3(p[0], p[1], z));
  // Caps: a fan from the reflex corner 3, which sees every other corner.
  for (int i : {4, 5, 0, 1}) {
    const int j = i == 1 ? 2 : (i + 1) % 6;
    m.add_face(6 + 3, 6 + i, 6 + j);  // top, counter-clockwise from +z
    m.add_face(3, j, i);              // bottom, reversed
  }
  for (int i = 0; i < 6; ++i) {
    const int j = (i + 1) % 6;
    m.add_face(i, j, 6 + j);
    m.add_face(i, 6 + j, 6 + i);
  }
  return m;
}

/// A fan of `n` triangles around vertex 0 at height `apex` over the unit circle (vertices 1..n; apex 0: a flat
/// regular polygon of radius 1).
inline Mesh make_fan(int n, double apex) {
  Mesh m;
  m.positions.push_back(Vec3(0, 0, apex));
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    m.positions.push_back(Vec3(std::cos(a), std::sin(a), 0));
  }
  for (int i = 0; i < n; ++i) m.add_face(0, 1 + i, 1 + (i + 1) % n);
  return m;
}

/// Index of the mesh edge between vertices a and b.
inline int find_edge(const Topology& topo, int a, int b) {
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.edges[e].v0 == std::min(a, b) && topo.edges[e].v1 == std::max(a, b)) return e;
  return -1;
}

/// An overlap-free one-piece net from Tabu (small meshes: well under a second).
inline Net tabu_net(const Mesh& mesh) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions o = fast_tabu_options();
  o.time_limit = 10;
  return tabu_unfold(mesh, topo, o).net;
}

/// Every face its own piece: trivially overlap-free, many pieces for packing.
inline Net face_pieces_net(const Mesh& mesh) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  return make_net(mesh, topo, std::vector<int>(mesh.num_faces(), -1));
}

/// Interiors of two convex polygons overlap (written independently of the layout's separating-axis test):
/// some pair of edges crosses properly, or a corner of one lies strictly inside the other, or the
/// centroid of one lies strictly inside the other (covers identical polygons). `eps` in mm.
inline bool polygons_overlap(const std::vector<Vec2>& p, const std::vector<Vec2>& q, double eps = 1e-6) {
  auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  auto strictly_inside = [&](const std::vector<Vec2>& poly, const Vec2& x) {
    double area = 0;
    for (size_t i = 0; i < poly.size(); ++i) area += orient(Vec2(0, 0), poly[i], poly[(i + 1) % poly.size()]);
    const double s = area > 0 ? 1 : -1;
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      if (s * orient(a, b, x) / std::max((b - a).norm(), 1e-300) <= eps) return false;
    }
    return true;
  };
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < q.size(); ++j) {
      const Vec2 &a = p[i], &b = p[(i + 1) % p.size()], &c = q[j], &d = q[(j + 1) % q.size()];
      const double la = std::max((b - a).norm(), 1e-300), lc = std::max((d - c).norm(), 1e-300);
      const double o1 = orient(a, b, c) / la, o2 = orient(a, b, d) / la;
      const double o3 = orient(c, d, a) / lc, o4 = orient(c, d, b) / lc;
      if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps)))
        return true;
    }
  for (const Vec2& x : p)
    if (strictly_inside(q, x)) return true;
  for (const Vec2& x : q)
    if (strictly_inside(p, x)) return true;
  Vec2 cp(0, 0), cq(0, 0);
  for (const Vec2& x : p) cp += x / static_cast<double>(p.size());
  for (const Vec2& x : q) cq += x / static_cast<double>(q.size());
  return strictly_inside(q, cp) || strictly_inside(p, cq);
}

/// Overlapping pairs on a page among tabs and faces of different pieces, tabs against everything.
inline int page_overlaps(const Page& page) {
  std::vector<std::vector<Vec2>> polys;
  std::vector<int> owner;  // piece index for faces, -1 for tabs
  for (size_t i = 0; i < page.faces.size(); ++i) {
    polys.push_back({page.faces[i][0], page.faces[i][1], page.faces[i][2]});
    owner.push_back(page.face_piece[i]);
  }
  for (const Tab& t : page.tabs) {
    polys.push_back(t.polygon);
    owner.push_back(-1);
  }
  std::vector<std::array<double, 4>> box;
  for (const auto& p : polys) {
    std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
    for (const Vec2& v : p) b = {std::min(b[0], v.x()), std::min(b[1], v.y()), std::max(b[2], v.x()), std::max(b[3], v.y())};
    box.push_back(b);
  }
  int count = 0;
  for (size_t i = 0; i < polys.size(); ++i)
    for (size_t j = i + 1; j < polys.size(); ++j) {
      if (owner[i] >= 0 && owner[i] == owner[j]) continue;  // faces of one piece: the unfolder's business
      if (box[i][0] > box[j][2] || box[j][0] > box[i][2] || box[i][1] > box[j][3] || box[j][1] > box[i][3]) continue;
      if (polygons_overlap(polys[i], polys[j])) ++count;
    }
  return count;
}

}  // namespace flowfold::testing
