#include "mesh/polygon.h"

#include <cmath>

namespace flowfold::io {

namespace {

double cross2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

std::vector<std::array<int, 3>> fan(int n) {
  std::vector<std::array<int, 3>> out;
  for (int i = 1; i + 1 < n; ++i) out.push_back({0, i, i + 1});
  return out;
}

// Ear clipping is O(n^2) per ear in the worst case; beyond this size a fan is the better bet (big caps of
// CAD exports are convex anyway).
constexpr int kMaxEarClip = 256;

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& positions, const std::vector<int>& corners) {
  const int n = static_cast<int>(corners.size());
  if (n <= 3) return fan(n);
  // Newell normal: robust plane of a possibly non-planar polygon.
  Vec3 normal = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& a = positions[corners[i]];
    const Vec3& b = positions[corners[(i + 1) % n]];
    normal += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                   (a.x() - b.x()) * (a.y() + b.y()));
  }
  double len = normal.norm();
  if (!(len > 0) || !std::isfinite(len)) return fan(n);
  normal /= len;
  Vec3 u = normal.unitOrthogonal();
  Vec3 v = normal.cross(u);
  std::vector<Vec2> p(n);
  for (int i = 0; i < n; ++i) p[i] = Vec2(positions[corners[i]].dot(u), positions[corners[i]].dot(v));

  // Counter-clockwise in (u, v) by construction of the Newell normal; convex when every turn is left.
  bool convex = true;
  for (int i = 0; i < n && convex; ++i)
    if (cross2(p[i], p[(i + 1) % n], p[(i + 2) % n]) < 0) convex = false;
  if (convex || n > kMaxEarClip) return fan(n);

  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  std::vector<std::array<int, 3>> out;
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      int a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      if (cross2(p[a], p[b], p[c]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        int q = ring[j];
        if (q == a || q == b || q == c) continue;
        // A keyhole polygon visits its bridge vertices twice: a copy of a corner does not block the ear.
        if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
        if (cross2(p[a], p[b], p[q]) >= 0 && cross2(p[b], p[c], p[q]) >= 0 && cross2(p[c], p[a], p[q]) >= 0)
          empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + i);
      clipped = true;
    }
    if (!clipped) return fan(n);  // self-intersecting: no ear; a fan keeps the count and orientation
  }
  out.push_back({ring[0], ring[1], ring[2]});
  return out;
}

std::vector<std::array<int, 3>> add_polygon_faces(Mesh& mesh, const std::vector<int>& corners, int polygon,
                                                  int material) {
  std::vector<std::array<int, 3>> triangles = triangulate_polygon(mesh.positions, corners);
  for (const auto& t : triangles) {
    mesh.face_id.push_back(mesh.num_faces());
    mesh.faces.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
    mesh.face_polygon.push_back(polygon);
    mesh.face_material.push_back(material);
  }
  return triangles;
}

}  // namespace flowfold::io
