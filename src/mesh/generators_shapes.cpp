#include "mesh/generators_shapes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "mesh/generators.h"

namespace flowfold {
namespace {

struct Capsule {
  Vec3 a, b;
  double radius;
};

double segment_distance(const Vec3& p, const Capsule& c) {
  const Vec3 ab = c.b - c.a;
  const double s = std::clamp((p - c.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (c.a + s * ab)).norm();
}

// How far the ray from the origin along the unit vector u stays inside the capsule (convex, containing the
// origin, so the inside of the ray is one interval [0, s]); by bisection.
double exit_distance(const Vec3& u, const Capsule& c) {
  double lo = 0.0, hi = 1.0;
  while (segment_distance(hi * u, c) <= c.radius) hi *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (segment_distance(mid * u, c) <= c.radius ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

Mesh make_geodesic_sphere(int n) {
  n = std::max(1, n);
  const Mesh ico = make_icosphere(0);
  Mesh m;
  std::map<std::array<long long, 3>, int> index;  // welds the points shared by neighbouring icosahedron faces
  auto vertex = [&](const Vec3& p) {
    const Vec3 q = p.normalized();
    const std::array<long long, 3> key{std::llround(q.x() * 1e9), std::llround(q.y() * 1e9), std::llround(q.z() * 1e9)};
    auto [it, inserted] = index.emplace(key, m.num_vertices());
    if (inserted) m.positions.push_back(q);
    return it->second;
  };
  for (const Triangle& t : ico.faces) {
    const Vec3 A = ico.positions[t[0]], B = ico.positions[t[1]], C = ico.positions[t[2]];
    auto at = [&](int i, int j) { return vertex(A + (B - A) * (double(i) / n) + (C - A) * (double(j) / n)); };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i + j < n; ++i) {
        m.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j < n - 1) m.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  }
  return m;
}

Mesh make_bumpy_blob(int target_faces) {
  Mesh m = make_geodesic_sphere(static_cast<int>(std::lround(std::sqrt(std::max(20, target_faces) / 20.0))));
  for (Vec3& p : m.positions) {
    p *= 1.0 + 0.2 * std::sin(3 * p.x()) * std::sin(3 * p.y()) * std::sin(3 * p.z());
    p.x() *= 1.6;
  }
  return m;
}

Mesh make_capsule_cactus(int n) {
  // Each capsule's axis starts within its radius of the origin (so it contains the origin).
  const std::array<Capsule, 4> parts{{{Vec3(0, 0, -1.3), Vec3(0, 0, 1.6), 0.55},
                                      {Vec3(0, 0, 0.1), Vec3(1.5, 0.1, 0.9), 0.32},
                                      {Vec3(0, 0, -0.1), Vec3(-1.3, 0.3, 1.1), 0.3},
                                      {Vec3(0, 0, -0.2), Vec3(0.3, -1.2, -0.1), 0.27}}};
  Mesh m = make_geodesic_sphere(n);
  for (Vec3& p : m.positions) {
    double r = 0.0;
    for (const Capsule& c : parts) r = std::max(r, exit_distance(p, c));
    p *= r;
  }
  return m;
}

}  // namespace flowfold
