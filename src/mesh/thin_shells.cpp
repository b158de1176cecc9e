#include "mesh/thin_shells.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mesh/sub_mesh.h"
#include "mesh/topology.h"

namespace flowfold {

namespace {

// The face a wall face's ray meets must face back within this angle: the wall's other side.
const double kFacingBackCos = std::cos(30.0 * M_PI / 180.0);
// A thin-walled part is mostly wall: rims (a wall's top, a window's reveals) are the rest.
constexpr double kWallShare = 0.75;
// The faces tested first, spread over the part: fewer than half of their area walled ends the test early.
constexpr int kSampleFaces = 64;
constexpr double kSampleWallShare = 0.5;
// A kept skin mostly faces no kept one.
constexpr double kFacingKeptShare = 0.5;
// Outer wall faces whose partner is on their own skin (a beam, a tube) hold at most this share.
constexpr double kSelfFacingShare = 0.25;
// A face is on the outside when at least this many of its rays outward leave the part.
constexpr int kRays = 5, kEscaping = 3;
// The kept skins hold at least this share of the part: one side of a wall holds nearly a half (less where
// another part of the same piece stands in front of it).
constexpr double kKeptShare = 0.2;
constexpr size_t kMaxFaces = 6000;
// A wall face's partner is no farther than this times the wall's (area-weighted median) thickness.
constexpr double kThicknessSpread = 1.5;
// Kept skins holding more than this share leave nearly nothing out: not two sides.
constexpr double kMostShare = 0.7;
// Walls are flat between corners: kept skins whose inner edges bend between these angles over more than this
// share of their length are curved (a casing), not walls.
const double kFlatBend = 2.0 * M_PI / 180.0, kCornerBend = 40.0 * M_PI / 180.0;
constexpr double kCurvedShare = 0.05;
// Walls thinner than this share of the limit are the two faces of one sheet.
constexpr double kSheetShare = 0.1;

struct LocalFace {
  Vec3 centroid, normal, lo, hi;
  double area = 0;
};

// Distance along the ray (origin o, unit direction d) to triangle (a, b, c), or +inf when it misses
// (Möller and Trumbore 1997).
double ray_triangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return INFINITY;
  const Vec3 s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return INFINITY;
  const Vec3 q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return INFINITY;
  return e2.dot(q) / det;
}

// The face (index into `local`) the inward ray from face i meets first within `reach`, when it faces back;
// -1 otherwise. `inward` is -1 for outward normals.
int wall_partner(const Mesh& mesh, const std::vector<int>& faces, const std::vector<LocalFace>& local, int i,
                 double reach, double inward, double* distance) {
  const Vec3 d = inward * local[i].normal, o = local[i].centroid;
  const Vec3 end = o + reach * d, lo = o.cwiseMin(end), hi = o.cwiseMax(end);
  const double skip = 1e-9 * std::max(reach, 1.0);
  double nearest = INFINITY;
  int hit = -1;
  for (int j = 0; j < static_cast<int>(local.size()); ++j) {
    if (j == i || (local[j].lo.array() > hi.array()).any() || (local[j].hi.array() < lo.array()).any()) continue;
    const Triangle& t = mesh.faces[faces[j]];
    const double at = ray_triangle(o, d, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    if (at > skip && at <= reach && at < nearest) nearest = at, hit = j;
  }
  if (hit < 0 || local[hit].normal.dot(local[i].normal) > -kFacingBackCos) return -1;
  *distance = nearest;
  return hit;
}

// True when the ray from `o` along `d` meets no face of the part.
bool escapes(const Mesh& mesh, const std::vector<int>& faces, const std::vector<LocalFace>& local, int from,
             const Vec3& o, const Vec3& d, double skip) {
  for (int j = 0; j < static_cast<int>(local.size()); ++j) {
    if (j == from) continue;
    // The ray misses the face's box when, on some axis, it starts beyond the box and moves away from it.
    bool misses = false;
    for (int a = 0; a < 3 && !misses; ++a)
      misses = (o[a] > local[j].hi[a] && d[a] >= 0) || (o[a] < local[j].lo[a] && d[a] <= 0);
    if (misses) continue;
    const Triangle& t = mesh.faces[faces[j]];
    const double at = ray_triangle(o, d, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    if (at > skip && at < INFINITY) return false;
  }
  return true;
}

// True when most of face i's rays outward (along `outward` × its normal, and tilted 30° four ways) leave the part.
bool exposed(const Mesh& mesh, const std::vector<int>& faces, const std::vector<LocalFace>& local, int i, double outward) {
  const Vec3 n = outward * local[i].normal;
  const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
  const double tilt = std::tan(30.0 * M_PI / 180.0);
  const Vec3 span = local[i].hi - local[i].lo;
  const double skip = 1e-9 * std::max(span.norm(), 1.0);
  const std::array<Vec3, kRays> rays = {n, (n + tilt * u).normalized(), (n - tilt * u).normalized(),
                                        (n + tilt * v).normalized(), (n - tilt * v).normalized()};
  int escaping = 0;
  for (const Vec3& d : rays) escaping += escapes(mesh, faces, local, i, local[i].centroid, d, skip);
  return escaping >= kEscaping;
}

// True when the kept skins bend smoothly (a casing, a pipe) rather than at corners between flat walls: more
// than kCurvedShare of their inner edges' length bends by more than kFlatBend and less than kCornerBend. Such a
// skin is an open curved surface with long borders, which Tabu often does not unfold in its time (assimp's
// 2CylinderEngine: 11 casings kept as skins put 3 pieces through approximation and 29 more pieces on the sheets).
bool curved(const Mesh& mesh, const std::vector<int>& faces, const std::vector<LocalFace>& local,
            const std::vector<std::array<int, 3>>& neighbour, const std::vector<int>& skin, const std::vector<char>& kept) {
  double smooth = 0, all = 0;
  const double flat = std::cos(kFlatBend), corner = std::cos(kCornerBend);
  for (size_t i = 0; i < local.size(); ++i) {
    if (skin[i] < 0 || !kept[skin[i]]) continue;
    for (int k = 0; k < 3; ++k) {
      const int j = neighbour[i][k];
      if (j <= static_cast<int>(i) || skin[j] < 0 || !kept[skin[j]]) continue;  // each inner edge once
      const Triangle& t = mesh.faces[faces[i]];
      const double length = (mesh.positions[t[(k + 1) % 3]] - mesh.positions[t[k]]).norm();
      const double c = local[i].normal.dot(local[j].normal);
      all += length;
      if (c < flat && c > corner) smooth += length;
    }
  }
  return smooth > kCurvedShare * all;
}

// The area-weighted median of the wall faces' thicknesses.
double median_wall_thickness(const std::vector<LocalFace>& local, const std::vector<int>& partner,
                             const std::vector<double>& thickness) {
  std::vector<std::pair<double, double>> walls;  // (thickness, area)
  double total = 0;
  for (size_t i = 0; i < local.size(); ++i)
    if (partner[i] >= 0) walls.push_back({thickness[i], local[i].area}), total += local[i].area;
  std::sort(walls.begin(), walls.end());
  double below = 0;
  for (const auto& [t, a] : walls)
    if ((below += a) >= 0.5 * total) return t;
  return walls.empty() ? 0.0 : walls.back().first;
}

// Each face's neighbours across the part's edges (-1 on a boundary), in the order of `faces` (increasing).
std::vector<std::array<int, 3>> part_neighbours(const Mesh& mesh, const std::vector<int>& faces) {
  const Mesh part = extract_faces(mesh, faces).mesh;
  return build_topology(part.num_vertices(), part.faces).neighbor;
}

}  // namespace

std::vector<int> outer_skin(const Mesh& mesh, const std::vector<int>& faces, double max_thickness, double* thickness) {
  const int n = static_cast<int>(faces.size());
  if (!(max_thickness > 0) || faces.size() < 8 || faces.size() > kMaxFaces) return {};
  const std::vector<std::array<int, 3>> neighbour = part_neighbours(mesh, faces);
  std::vector<LocalFace> local(n);
  double total = 0, volume = 0;
  for (int i = 0; i < n; ++i) {
    const Triangle& t = mesh.faces[faces[i]];
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const Vec3 twice = (b - a).cross(c - a);
    local[i] = {(a + b + c) / 3, twice.normalized(), a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), 0.5 * twice.norm()};
    total += local[i].area;
    volume += a.dot(b.cross(c));
  }
  if (!(total > 0) || volume == 0) return {};
  const double inward = volume > 0 ? -1.0 : 1.0;

  std::vector<int> partner(n, -2);  // -2 = not tested yet
  std::vector<double> wall_thickness(n, 0);
  auto test = [&](int i) {
    if (partner[i] == -2) partner[i] = local[i].area > 0 ? wall_partner(mesh, faces, local, i, max_thickness, inward, &wall_thickness[i]) : -1;
    return partner[i] >= 0;
  };
  double sampled = 0, sampled_wall = 0;
  for (int s = 0; s < std::min(n, kSampleFaces); ++s) {
    const int i = static_cast<int>(static_cast<long>(s) * n / std::min(n, kSampleFaces));
    sampled += local[i].area;
    if (test(i)) sampled_wall += local[i].area;
  }
  if (sampled_wall < kSampleWallShare * sampled) return {};
  for (int i = 0; i < n; ++i) test(i);
  // The wall is as thick as most of its area says: a rim the ray crosses lengthwise (a window's reveal, through
  // the pillar to the next window) is farther from its partner, and not wall.
  const double wall_t = median_wall_thickness(local, partner, wall_thickness);
  double wall = 0;
  for (int i = 0; i < n; ++i) {
    if (partner[i] >= 0 && wall_thickness[i] > kThicknessSpread * wall_t) partner[i] = -1;
    if (partner[i] >= 0) wall += local[i].area;
  }
  if (wall < kWallShare * total) return {};

  // The outer side: wall faces most of whose rays outward leave the part (a room's side of a wall looks at the
  // other walls, the floor or the roof).
  std::vector<char> candidate(n, 0);
  double candidate_area = 0;
  for (int i = 0; i < n; ++i)
    if (partner[i] >= 0 && exposed(mesh, faces, local, i, -inward)) candidate[i] = 1, candidate_area += local[i].area;

  // Skins: outer wall faces joined across edges, numbered in order of their smallest face.
  std::vector<int> skin(n, -1);
  std::vector<double> skin_area;
  for (int seed = 0; seed < n; ++seed) {
    if (!candidate[seed] || skin[seed] >= 0) continue;
    const int id = static_cast<int>(skin_area.size());
    skin_area.push_back(0);
    std::vector<int> stack = {seed};
    skin[seed] = id;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      skin_area[id] += local[i].area;
      for (int j : neighbour[i])
        if (j >= 0 && candidate[j] && skin[j] < 0) skin[j] = id, stack.push_back(j);
    }
  }
  // Where both sides of a wall are outside (a free-standing wall), the larger skin of the two is kept; a skin
  // facing itself is a tube or a beam's mantle, and such a part is no wall.
  std::vector<int> order(skin_area.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return skin_area[a] > skin_area[b]; });
  std::vector<char> kept(skin_area.size(), 0);
  double kept_area = 0, facing_itself = 0;
  for (const int s : order) {
    double facing_kept = 0;
    for (int i = 0; i < n; ++i) {
      if (skin[i] != s) continue;
      const int across = skin[partner[i]];
      if (across == s) facing_itself += local[i].area;
      else if (across >= 0 && kept[across]) facing_kept += local[i].area;
    }
    if (facing_kept > kFacingKeptShare * skin_area[s]) continue;
    kept[s] = 1;
    kept_area += skin_area[s];
  }
  if (facing_itself > kSelfFacingShare * candidate_area) return {};
  if (kept_area < kKeptShare * total || kept_area > kMostShare * total) return {};
  // A wall under a tenth of the limit is a surface modelled on both faces of a sheet: one of them is kept
  // whatever its shape.
  double thickest = 0;
  for (int i = 0; i < n; ++i)
    if (skin[i] >= 0 && kept[skin[i]]) thickest = std::max(thickest, wall_thickness[i]);
  if (thickest > kSheetShare * max_thickness && curved(mesh, faces, local, neighbour, skin, kept)) return {};
  std::vector<int> out;
  for (int i = 0; i < n; ++i)
    if (skin[i] >= 0 && kept[skin[i]]) out.push_back(faces[i]);
  if (thickness) *thickness = thickest;
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace flowfold
