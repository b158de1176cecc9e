#include "unfold/flat_regions.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace flowfold {

namespace {

constexpr double kPi = 3.14159265358979323846;

double longest_edge(const Mesh& mesh, int f) {
  double l = 0.0;
  for (int k = 0; k < 3; ++k) l = std::max(l, (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm());
  return l;
}

// Whether face f lies within `angle` of the plane (normal, origin): its normal within the angle of the plane's.
// A near-degenerate sliver (altitude below 1/1000 of its longest edge), whose normal float rounding can turn any
// way, is tested by distance instead: every corner within sin(angle) × its longest edge of the plane, and no edge
// shortened by more than 1 − cos(angle) when projected onto it (so a sliver standing across the plane, the riser
// of a tiny step, stays out). Either way projecting f onto the plane changes no length by more than that.
bool face_in_plane(const Mesh& mesh, int f, const Vec3& normal, const Vec3& origin, double cos_angle) {
  const Vec3 n = face_area_vector(mesh.positions, mesh.faces[f]);
  const double l = longest_edge(mesh, f);
  const double twice_area = n.norm();
  if (twice_area > 1e-3 * l * l) return n.dot(normal) >= cos_angle * twice_area;
  const double tol = std::sqrt(std::max(0.0, 1.0 - cos_angle * cos_angle)) * l;
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(normal.dot(mesh.corner(f, k) - origin)) <= tol)) return false;
    const Vec3 e = mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k);
    const double len = e.norm(), across = normal.dot(e);
    if (len > 0.0 && !(std::sqrt(std::max(0.0, len * len - across * across)) >= cos_angle * len)) return false;
  }
  return true;
}

// Units of growth: an input polygon that is planar within its tolerance is one unit, any other triangle its own.
struct Units {
  std::vector<int> unit;                 // per face
  std::vector<std::vector<int>> faces;   // per unit
  std::vector<Vec3> normal, origin;      // per unit: area-weighted normal, area-weighted centroid
  std::vector<double> area;
};

Units make_units(const Mesh& mesh, double polygon_cos) {
  const int n = mesh.num_faces();
  Units u;
  u.unit.assign(n, -1);
  const bool polygons = static_cast<int>(mesh.face_polygon.size()) == n;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (polygons)  // faces of one polygon together, in face order
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return mesh.face_polygon[a] < mesh.face_polygon[b]; });
  auto add_unit = [&](const std::vector<int>& faces) {
    Vec3 nsum = Vec3::Zero(), csum = Vec3::Zero();
    double asum = 0.0;
    for (int f : faces) {
      const Vec3 a = face_area_vector(mesh.positions, mesh.faces[f]);
      nsum += a;
      const double area = 0.5 * a.norm();
      csum += area * (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
      asum += area;
    }
    const int id = static_cast<int>(u.faces.size());
    for (int f : faces) u.unit[f] = id;
    u.faces.push_back(faces);
    const double len = nsum.norm();
    u.normal.push_back(len > 0.0 && std::isfinite(len) ? Vec3(nsum / len) : Vec3(0, 0, 1));
    u.origin.push_back(asum > 0.0 ? Vec3(csum / asum) : Vec3(mesh.corner(faces[0], 0)));
    u.area.push_back(asum);
  };
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (polygons && j < order.size() && mesh.face_polygon[order[j]] == mesh.face_polygon[order[i]]) ++j;
    std::vector<int> faces(order.begin() + static_cast<long>(i), order.begin() + static_cast<long>(j));
    bool planar = faces.size() > 1;
    if (planar) {
      add_unit(faces);  // tentatively, for its plane
      const int id = static_cast<int>(u.faces.size()) - 1;
      for (int f : faces) planar = planar && face_in_plane(mesh, f, u.normal[id], u.origin[id], polygon_cos);
      if (!planar) {  // undo: every triangle alone
        u.faces.pop_back(), u.normal.pop_back(), u.origin.pop_back(), u.area.pop_back();
        for (int f : faces) u.unit[f] = -1;
      }
    }
    if (!planar)
      for (int f : faces) add_unit({f});
    i = j;
  }
  return u;
}

void lock_spanning_trees(const Topology& topo, FlatRegions& flat) {
  std::vector<char> seen(flat.region.size(), 0);
  for (const FlatRegion& r : flat.regions) {
    // Breadth-first from the seed over the region's inner edges (region.faces is in that order already).
    seen[r.faces[0]] = 1;
    for (int f : r.faces)
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g < 0 || !flat.same_region(f, g) || seen[g]) continue;
        seen[g] = 1;
        flat.locked[f][k] = 1;
        flat.locked[g][topo.neighbor_edge[f][k]] = 1;
      }
  }
}

void project_regions(const Mesh& mesh, FlatRegions& flat) {
  for (const FlatRegion& r : flat.regions) {
    const Vec3 u = r.normal.unitOrthogonal();
    const Vec3 w = r.normal.cross(u);  // (u, w, normal) right-handed: CCW seen from outside stays CCW
    for (int f : r.faces)
      for (int k = 0; k < 3; ++k) {
        const Vec3 d = mesh.corner(f, k) - r.origin;
        flat.canonical[f][k] = Vec2(u.dot(d), w.dot(d));
      }
    for (int f : r.faces)
      for (int k = 0; k < 3; ++k) {
        const double l3 = (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm();
        const double l2 = (flat.canonical[f][(k + 1) % 3] - flat.canonical[f][k]).norm();
        if (l3 > 0.0) flat.max_length_error = std::max(flat.max_length_error, std::abs(l2 - l3) / l3);
      }
  }
}

int find_root(std::vector<int>& up, int x) {
  while (up[x] != x) x = up[x] = up[up[x]];
  return x;
}

}  // namespace

FlatRegions find_flat_regions(const Mesh& mesh, const Topology& topo, const FlatRegionOptions& options) {
  const int n = mesh.num_faces();
  const double face_cos = std::cos(options.angle_deg * kPi / 180.0);
  const double polygon_cos = std::cos(options.polygon_angle_deg * kPi / 180.0);
  const Units units = make_units(mesh, polygon_cos);
  const int nu = static_cast<int>(units.faces.size());
  // Seeds largest first: the big triangles of a flat face carry its most accurate plane.
  std::vector<int> seeds(nu);
  std::iota(seeds.begin(), seeds.end(), 0);
  std::stable_sort(seeds.begin(), seeds.end(), [&](int a, int b) { return units.area[a] > units.area[b]; });

  FlatRegions flat;
  flat.region.assign(n, -1);
  flat.faces = mesh.faces;
  flat.locked.assign(n, {0, 0, 0});
  flat.canonical.assign(n, Corners2{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
  std::vector<int> taken(nu, 0);
  std::vector<int> queue;
  for (int seed : seeds) {
    if (taken[seed]) continue;
    taken[seed] = 1;
    FlatRegion r;
    r.normal = units.normal[seed];
    r.origin = units.origin[seed];
    queue.assign(units.faces[seed].begin(), units.faces[seed].end());
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g < 0) continue;
        const int ug = units.unit[g];
        if (taken[ug]) continue;
        const double cos_angle = units.faces[ug].size() > 1 ? polygon_cos : face_cos;
        bool fits = true;
        for (int h : units.faces[ug]) fits = fits && face_in_plane(mesh, h, r.normal, r.origin, cos_angle);
        if (!fits) continue;
        taken[ug] = 1;
        queue.insert(queue.end(), units.faces[ug].begin(), units.faces[ug].end());
      }
    }
    if (queue.size() < 2) continue;
    r.faces = queue;
    for (int f : r.faces) r.area += 0.5 * face_area_vector(mesh.positions, mesh.faces[f]).norm();
    const int id = static_cast<int>(flat.regions.size());
    for (int f : r.faces) flat.region[f] = id;
    flat.regions.push_back(std::move(r));
  }
  lock_spanning_trees(topo, flat);
  project_regions(mesh, flat);
  return flat;
}

FlatRegions without_regions(const FlatRegions& flat, const std::vector<int>& regions) {
  FlatRegions out = flat;
  for (int r : regions)
    for (int f : flat.regions[r].faces) {
      out.region[f] = -1;
      out.locked[f] = {0, 0, 0};
    }
  return out;
}

std::vector<int> with_locked_edges(const Topology& topo, const FlatRegions& flat, const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  bool holds = true;
  for (int f = 0; f < n && holds; ++f)
    for (int k = 0; k < 3 && holds; ++k)
      if (flat.locked[f][k]) {
        const int g = topo.neighbor[f][k];
        holds = parent[f] == g || parent[g] == f;
      }
  if (holds) return parent;
  std::vector<int> up(n);
  std::iota(up.begin(), up.end(), 0);
  std::vector<std::array<char, 3>> kept(n, {0, 0, 0});
  auto keep = [&](int f, int k) {
    const int g = topo.neighbor[f][k];
    const int a = find_root(up, f), b = find_root(up, g);
    if (a == b) return;
    up[a] = b;
    kept[f][k] = 1;
    kept[g][topo.neighbor_edge[f][k]] = 1;
  };
  for (int f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k)
      if (flat.locked[f][k] && topo.neighbor[f][k] > f) keep(f, k);
  for (int f = 0; f < n; ++f)
    if (parent[f] >= 0) keep(f, shared_edge(topo, f, parent[f]));
  // Orient the kept edges away from the old roots (breadth-first, edges in order).
  std::vector<int> out(n, -1);
  std::vector<char> seen(n, 0);
  std::vector<int> queue;
  for (int r = 0; r < n; ++r) {
    if (parent[r] >= 0 || seen[r]) continue;
    seen[r] = 1;
    queue.assign(1, r);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (!kept[f][k] || seen[g]) continue;
        seen[g] = 1;
        out[g] = f;
        queue.push_back(g);
      }
    }
  }
  return out;
}

FlatPlacer::FlatPlacer(std::shared_ptr<const FlatRegions> flat) : flat_(std::move(flat)) {
  if (!active()) return;
  stamp_.assign(flat_->regions.size(), 0);
  frame_.resize(flat_->regions.size());
}

Corners2 FlatPlacer::place(int f, int k, const Corners2& hinged) {
  if (!active()) return hinged;
  const int r = flat_->region[f];
  if (r < 0) return hinged;
  const Corners2& canon = flat_->canonical[f];
  const Triangle& t = flat_->faces[f];
  Frame& fr = frame_[r];
  if (stamp_[r] != now_) {  // the region's entry: its frame maps the canonical hinge onto the placed one
    stamp_[r] = now_;
    const int a = k >= 0 ? k : 0, b = (a + 1) % 3;
    const Vec2 d = canon[b] - canon[a], e = hinged[b] - hinged[a];
    const double dd = d.norm() * e.norm();
    fr.c = dd > 0.0 ? d.dot(e) / dd : 1.0;
    fr.s = dd > 0.0 ? (d.x() * e.y() - d.y() * e.x()) / dd : 0.0;
    fr.t = hinged[a] - Vec2(fr.c * canon[a].x() - fr.s * canon[a].y(), fr.s * canon[a].x() + fr.c * canon[a].y());
    fr.va = t[a], fr.vb = t[b];
    fr.pa = hinged[a], fr.pb = hinged[b];
  }
  Corners2 out;
  for (int j = 0; j < 3; ++j) {
    const int v = t[j];
    if (v == fr.va) out[j] = fr.pa;
    else if (v == fr.vb) out[j] = fr.pb;
    else out[j] = fr.t + Vec2(fr.c * canon[j].x() - fr.s * canon[j].y(), fr.s * canon[j].x() + fr.c * canon[j].y());
  }
  return out;
}

}  // namespace flowfold
