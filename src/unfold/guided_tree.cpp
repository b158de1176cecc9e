#include "unfold/guided_tree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace flowfold {

namespace {

Vec3 centroid(const Mesh& mesh, int f) { return (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0; }
Vec3 normal(const Mesh& mesh, int f) {
  return (mesh.corner(f, 1) - mesh.corner(f, 0)).cross(mesh.corner(f, 2) - mesh.corner(f, 0));
}
Vec2 centroid(const Corners2& c) { return (c[0] + c[1] + c[2]) / 3.0; }

// Barycentric coordinates of the point of triangle abc nearest to p (an edge's nearest point when p
// projects outside; a degenerate triangle falls back to its edges).
Vec3 nearest_barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac), d20 = ap.dot(ab), d21 = ap.dot(ac);
  const double den = d00 * d11 - d01 * d01;
  if (den > 1e-14 * d00 * d11) {  // not (nearly) degenerate
    const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return {1.0 - v - w, v, w};
  }
  // On an edge: the nearest of the three segments' nearest points.
  auto on_segment = [&](const Vec3& s, const Vec3& e) {
    const Vec3 d = e - s;
    const double len2 = d.squaredNorm();
    return len2 > 0.0 ? std::clamp((p - s).dot(d) / len2, 0.0, 1.0) : 0.0;
  };
  const double tab = on_segment(a, b), tbc = on_segment(b, c), tca = on_segment(c, a);
  const double dab = (a + tab * (b - a) - p).squaredNorm(), dbc = (b + tbc * (c - b) - p).squaredNorm(),
               dca = (c + tca * (a - c) - p).squaredNorm();
  if (dab <= dbc && dab <= dca) return {1.0 - tab, tab, 0.0};
  if (dbc <= dca) return {0.0, 1.0 - tbc, tbc};
  return {tca, 0.0, 1.0 - tca};
}

Vec3 nearest_point(const Mesh& mesh, int f, const Vec3& p) {
  const Vec3 l = nearest_barycentric(p, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2));
  return l[0] * mesh.corner(f, 0) + l[1] * mesh.corner(f, 1) + l[2] * mesh.corner(f, 2);
}

// A uniform grid over the coarse faces' centroids (cells never empty in the map).
class CentroidGrid {
 public:
  explicit CentroidGrid(const Mesh& coarse) {
    cell_ = 1.5 * mean_edge_length(coarse);
    if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = 1.0;
    lo_.fill(INT64_MAX);
    hi_.fill(INT64_MIN);
    for (int f = 0; f < coarse.num_faces(); ++f) {
      const auto c = coords(centroid(coarse, f));
      cells_[key(c)].push_back(f);
      for (int i = 0; i < 3; ++i) lo_[i] = std::min(lo_[i], c[i]), hi_[i] = std::max(hi_[i], c[i]);
    }
  }
  std::array<std::int64_t, 3> coords(const Vec3& p) const {
    std::array<std::int64_t, 3> c;
    for (int i = 0; i < 3; ++i) c[i] = static_cast<std::int64_t>(std::clamp(std::floor(p[i] / cell_), -1e6, 1e6));
    return c;
  }
  // Calls visit(f) for the faces in the cells at Chebyshev distance exactly r from cell c.
  template <class Visit>
  void ring(const std::array<std::int64_t, 3>& c, std::int64_t r, Visit&& visit) const {
    for (std::int64_t dx = -r; dx <= r; ++dx)
      for (std::int64_t dy = -r; dy <= r; ++dy)
        for (std::int64_t dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (it != cells_.end())
            for (int f : it->second) visit(f);
        }
  }
  // Beyond this ring around c there are no cells.
  std::int64_t last_ring(const std::array<std::int64_t, 3>& c) const {
    std::int64_t r = 0;
    for (int i = 0; i < 3; ++i) r = std::max({r, c[i] - lo_[i], hi_[i] - c[i]});
    return r;
  }

 private:
  static std::uint64_t key(const std::array<std::int64_t, 3>& c) {
    constexpr std::int64_t kOffset = 1 << 20;  // coordinates are clamped to ±1e6 < 2^20
    return (static_cast<std::uint64_t>(c[0] + kOffset) << 42) | (static_cast<std::uint64_t>(c[1] + kOffset) << 21) |
           static_cast<std::uint64_t>(c[2] + kOffset);
  }
  double cell_ = 1.0;
  std::array<std::int64_t, 3> lo_, hi_;  // the cells' bounding box
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace

std::vector<int> nearest_coarse_faces(const Mesh& fine, const Mesh& coarse) {
  const CentroidGrid grid(coarse);
  std::vector<int> nearest(fine.num_faces(), -1);
  for (int f = 0; f < fine.num_faces(); ++f) {
    const Vec3 p = centroid(fine, f), n = normal(fine, f);
    const auto c = grid.coords(p);
    // (distance², face): the best facing the same way, and the best of all.
    std::pair<double, int> facing{INFINITY, -1}, any{INFINITY, -1};
    auto visit = [&](int g) {
      const std::pair<double, int> d{(nearest_point(coarse, g, p) - p).squaredNorm(), g};
      any = std::min(any, d);
      if (normal(coarse, g).dot(n) > 0.0) facing = std::min(facing, d);
    };
    // Rings outwards until something faces the same way, then one ring more (a nearer face may sit there).
    std::int64_t found_at = -1;
    for (std::int64_t r = 0, last = grid.last_ring(c); r <= last; ++r) {
      grid.ring(c, r, visit);
      if (found_at < 0 && facing.second >= 0) found_at = r;
      if (found_at >= 0 && r > found_at) break;
      if (found_at < 0 && any.second >= 0 && r >= 3) break;  // nothing faces that way nearby: take the nearest
    }
    nearest[f] = facing.second >= 0 ? facing.second : any.second;
  }
  return nearest;
}

Vec2 coarse_net_point(const Mesh& coarse, const std::vector<Corners2>& coarse_corners, int c, const Vec3& p) {
  const Vec3 l = nearest_barycentric(p, coarse.corner(c, 0), coarse.corner(c, 1), coarse.corner(c, 2));
  const Corners2& q = coarse_corners[c];
  return l[0] * q[0] + l[1] * q[1] + l[2] * q[2];
}

std::vector<int> guided_tree(const Mesh& mesh, const Topology& topo, const Mesh& coarse,
                             const std::vector<Corners2>& coarse_corners, const std::vector<int>& coarse_face) {
  const int n = mesh.num_faces();
  std::vector<Vec2> target(n);
  for (int f = 0; f < n; ++f) target[f] = coarse_net_point(coarse, coarse_corners, coarse_face[f], centroid(mesh, f));
  std::vector<int> parent(n, -1);
  std::vector<char> placed(n, 0);
  std::vector<Corners2> corners(n);
  // (distance to target, sequence, face, edge of face towards its would-be parent); the sequence breaks ties.
  using Entry = std::tuple<double, long, int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  long seq = 0;
  auto accept = [&](int g, int k, const Corners2& c) {
    placed[g] = 1;
    parent[g] = k >= 0 ? topo.neighbor[g][k] : -1;
    corners[g] = c;
    for (int j = 0; j < 3; ++j) {
      const int h = topo.neighbor[g][j];
      if (h < 0 || placed[h]) continue;
      const int kh = topo.neighbor_edge[g][j];
      const Corners2 ch = place_child_face(mesh, topo, h, kh, c);
      open.emplace((centroid(ch) - target[h]).norm(), seq++, h, kh);
    }
  };
  // The root turned and moved onto its corners' targets (least squares, no mirroring).
  auto aligned_root = [&](int r) {
    Corners2 c = place_root_face(mesh, r);
    Vec2 t[3];
    for (int i = 0; i < 3; ++i) t[i] = coarse_net_point(coarse, coarse_corners, coarse_face[r], mesh.corner(r, i));
    const Vec2 mc = centroid(c), mt = (t[0] + t[1] + t[2]) / 3.0;
    double dot = 0.0, cross = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Vec2 a = c[i] - mc, b = t[i] - mt;
      dot += a.dot(b);
      cross += a.x() * b.y() - a.y() * b.x();
    }
    const double angle = std::atan2(cross, dot), co = std::cos(angle), si = std::sin(angle);
    for (int i = 0; i < 3; ++i) {
      const Vec2 a = c[i] - mc;
      c[i] = mt + Vec2(co * a.x() - si * a.y(), si * a.x() + co * a.y());
    }
    return c;
  };
  for (int r = 0; r < n; ++r) {
    if (placed[r]) continue;
    accept(r, -1, aligned_root(r));
    while (!open.empty()) {
      const auto [key, s, g, k] = open.top();
      open.pop();
      if (placed[g]) continue;
      accept(g, k, place_child_face(mesh, topo, g, k, corners[topo.neighbor[g][k]]));
    }
  }
  return parent;
}

}  // namespace flowfold
