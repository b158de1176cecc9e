#include "unfold/cut_figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace flowfold {

namespace {

// The face of the model f belongs to: its flat region, or f itself (encoded below the region ids).
int face_unit(const Net& net, int f) {
  const int r = f < static_cast<int>(net.face_region.size()) ? net.face_region[f] : -1;
  return r >= 0 ? r : -1 - f;
}

// Whether the two sides of edge e coincide in 2D: f's corners k, k+1 on g's corners kg+1, kg.
bool sides_coincide(const Net& net, int f, int k, int g, int kg) {
  const Vec2& a = net.corners[f][k];
  const Vec2& b = net.corners[f][(k + 1) % 3];
  const double tol = 1e-9 * std::max((b - a).norm(), 1e-300);
  return (a - net.corners[g][(kg + 1) % 3]).norm() <= tol && (b - net.corners[g][kg]).norm() <= tol;
}

int find(std::vector<int>& up, int x) {
  while (up[x] != x) x = up[x] = up[up[x]];
  return x;
}

}  // namespace

CutFigures cut_figures(const Mesh& mesh, const Topology& topo, const Net& net) {
  CutFigures c;
  const int n = mesh.num_faces();
  const int ne = topo.num_edges();
  std::vector<int> piece(n, -1);
  for (size_t p = 0; p < net.pieces.size(); ++p)
    for (int f : net.pieces[p].faces) piece[f] = static_cast<int>(p);
  int regions = 0;
  for (int f = 0; f < n; ++f) {
    const int r = f < static_cast<int>(net.face_region.size()) ? net.face_region[f] : -1;
    regions = std::max(regions, r + 1);
    if (r < 0) ++c.faces;
  }
  c.flat_faces = regions;
  c.faces += regions;

  c.seam.assign(ne, SeamKind::kBoundary);
  c.glued_id.assign(ne, -1);
  auto length = [&](int e) { return (net.positions[topo.edges[e].v1] - net.positions[topo.edges[e].v0]).norm(); };
  for (int e = 0; e < ne; ++e) {
    const Edge& edge = topo.edges[e];
    if (edge.sides.size() != 2) continue;
    const auto [f, k] = edge.sides[0];
    const auto [g, kg] = edge.sides[1];
    if (topo.neighbor[f][k] != g) continue;  // not a manifold pair
    const bool same_face = face_unit(net, f) == face_unit(net, g);
    if (net.parent[f] == g || net.parent[g] == f) {
      c.seam[e] = SeamKind::kHinge;
    } else if (piece[f] == piece[g] && sides_coincide(net, f, k, g, kg)) {
      c.seam[e] = SeamKind::kClosedCut;
      c.closed_cuts += same_face;
    } else {
      c.seam[e] = SeamKind::kGlued;
      c.cut_length += length(e);
      if (same_face) {
        ++c.flat_cuts;
        c.flat_cut_length += length(e);
      }
    }
  }
  // Glued edges: runs of collinear glued edges between the same two faces of the model, joined at shared vertices.
  std::map<std::pair<int, int>, std::vector<int>> by_pair;
  for (int e = 0; e < ne; ++e) {
    if (c.seam[e] != SeamKind::kGlued) continue;
    int a = face_unit(net, topo.edges[e].sides[0][0]), b = face_unit(net, topo.edges[e].sides[1][0]);
    if (a > b) std::swap(a, b);
    by_pair[{a, b}].push_back(e);
  }
  std::vector<int> up(ne);
  std::iota(up.begin(), up.end(), 0);
  for (const auto& [pair, edges] : by_pair) {
    if (pair.first == pair.second) continue;  // a flat cut: each one its own glued edge
    for (size_t i = 0; i < edges.size(); ++i)
      for (size_t j = i + 1; j < edges.size(); ++j) {
        const Edge& x = topo.edges[edges[i]];
        const Edge& y = topo.edges[edges[j]];
        int shared = -1, ox = -1, oy = -1;
        for (int vx : {x.v0, x.v1})
          for (int vy : {y.v0, y.v1})
            if (vx == vy) shared = vx, ox = vx == x.v0 ? x.v1 : x.v0, oy = vy == y.v0 ? y.v1 : y.v0;
        if (shared < 0) continue;
        const Vec3 dx = net.positions[ox] - net.positions[shared], dy = net.positions[oy] - net.positions[shared];
        // Collinear and on opposite sides of the shared vertex (within 0.1°).
        if (dx.dot(dy) < -std::cos(0.1 * 3.14159265358979323846 / 180.0) * dx.norm() * dy.norm())
          up[find(up, edges[i])] = find(up, edges[j]);
      }
  }
  std::vector<int> id_of_root(ne, -1);
  for (int e = 0; e < ne; ++e) {
    if (c.seam[e] != SeamKind::kGlued) continue;
    int& id = id_of_root[find(up, e)];
    if (id < 0) id = c.glued_edges++;
    c.glued_id[e] = id;
  }
  return c;
}

}  // namespace flowfold
