#include "unfold/flat_region_split.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace flowfold {

namespace {

Vec2 centroid(const Corners2& c) { return (c[0] + c[1] + c[2]) / 3.0; }

double twice_area(const Corners2& c) {
  const Vec2 u = c[1] - c[0], v = c[2] - c[0];
  return std::abs(u.x() * v.y() - u.y() * v.x());
}

// The region's longest axis in its plane frame: the major axis of its faces' area-weighted centroids.
Vec2 longest_axis(const FlatRegions& flat, const FlatRegion& r) {
  double a = 0, sx = 0, sy = 0;
  for (int f : r.faces) {
    const double w = twice_area(flat.canonical[f]);
    const Vec2 c = centroid(flat.canonical[f]);
    a += w, sx += w * c.x(), sy += w * c.y();
  }
  if (!(a > 0.0)) return Vec2(1, 0);
  const Vec2 mean(sx / a, sy / a);
  double xx = 0, xy = 0, yy = 0;
  for (int f : r.faces) {
    const double w = twice_area(flat.canonical[f]);
    const Vec2 d = centroid(flat.canonical[f]) - mean;
    xx += w * d.x() * d.x(), xy += w * d.x() * d.y(), yy += w * d.y() * d.y();
  }
  const double theta = 0.5 * std::atan2(2.0 * xy, xx - yy);
  return Vec2(std::cos(theta), std::sin(theta));
}

// The centroids (vertex means, plane frame) of the region's holes: its boundary loops but the one enclosing the
// largest area. Boundary edges are chained at their end vertices in face order, so the loops are deterministic.
std::vector<Vec2> hole_centres(const Topology& topo, const FlatRegions& flat, int region) {
  struct Half {
    int from, to;
    Vec2 a;
  };
  std::vector<Half> halves;
  std::multimap<int, int> starting;  // vertex -> half-edges leaving it
  for (int f : flat.regions[region].faces)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor[f][k];
      if (g >= 0 && flat.region[g] == region) continue;
      starting.emplace(flat.faces[f][k], static_cast<int>(halves.size()));
      halves.push_back({flat.faces[f][k], flat.faces[f][(k + 1) % 3], flat.canonical[f][k]});
    }
  std::vector<char> used(halves.size(), 0);
  std::vector<std::pair<double, Vec2>> loops;  // |area|, centre
  for (size_t s = 0; s < halves.size(); ++s) {
    if (used[s]) continue;
    Vec2 sum = Vec2::Zero();
    double area = 0.0;
    int count = 0;
    const Vec2 origin = halves[s].a;
    for (int h = static_cast<int>(s); h >= 0;) {
      used[h] = 1;
      sum += halves[h].a;
      ++count;
      int next = -1;
      for (auto [it, end] = starting.equal_range(halves[h].to); it != end; ++it)
        if (!used[it->second]) {
          next = it->second;
          break;
        }
      const Vec2 b = next >= 0 ? halves[next].a : origin;
      const Vec2 p = halves[h].a - origin, q = b - origin;
      area += p.x() * q.y() - p.y() * q.x();
      h = next;
    }
    loops.emplace_back(std::abs(area), sum / count);
  }
  std::vector<Vec2> holes;
  if (loops.size() < 2) return holes;
  size_t outer = 0;
  for (size_t i = 1; i < loops.size(); ++i)
    if (loops[i].first > loops[outer].first) outer = i;
  for (size_t i = 0; i < loops.size(); ++i)
    if (i != outer) holes.push_back(loops[i].second);
  return holes;
}

// Where the seam crosses: the centre of the hole nearest the overlapping faces, else their centroid.
Vec2 seam_point(const Topology& topo, const FlatRegions& flat, const RegionCut& cut) {
  Vec2 focus = Vec2::Zero();
  for (int f : cut.faces) focus += centroid(flat.canonical[f]);
  focus /= static_cast<double>(std::max<size_t>(1, cut.faces.size()));
  double best = std::numeric_limits<double>::infinity();
  Vec2 point = focus;
  for (const Vec2& h : hole_centres(topo, flat, cut.region))
    if ((h - focus).norm() < best) best = (h - focus).norm(), point = h;
  return point;
}

}  // namespace

FlatRegions split_regions_once(const Topology& topo, const FlatRegions& flat, const std::vector<RegionCut>& cuts) {
  FlatRegions out = flat;
  for (const RegionCut& cut : cuts) {
    const FlatRegion r = flat.regions[cut.region];
    const Vec2 axis = longest_axis(flat, r);
    const Vec2 point = seam_point(topo, flat, cut);
    std::vector<int> side(flat.num_faces(), -1);  // faces of the region: 0 or 1
    for (int f : r.faces) {
      side[f] = (centroid(flat.canonical[f]) - point).dot(axis) >= 0.0 ? 1 : 0;
      out.region[f] = -1;
      out.locked[f] = {0, 0, 0};
    }
    // The parts: breadth-first over inner edges between faces of one side, locking each part's spanning tree.
    std::vector<char> seen(flat.num_faces(), 0);
    bool first = true;
    for (int seed : r.faces) {
      if (seen[seed]) continue;
      seen[seed] = 1;
      std::vector<int> part{seed};
      for (size_t head = 0; head < part.size(); ++head) {
        const int f = part[head];
        for (int k = 0; k < 3; ++k) {
          const int g = topo.neighbor[f][k];
          if (g < 0 || flat.region[g] != cut.region || side[g] != side[f] || seen[g]) continue;
          seen[g] = 1;
          out.locked[f][k] = 1;
          out.locked[g][topo.neighbor_edge[f][k]] = 1;
          part.push_back(g);
        }
      }
      if (part.size() < 2) continue;
      FlatRegion piece;
      piece.normal = r.normal;
      piece.origin = r.origin;
      piece.faces = part;
      for (int f : part) piece.area += 0.5 * twice_area(flat.canonical[f]);
      // The first part keeps the region's id, so regions that are not cut keep theirs.
      const int id = first ? cut.region : static_cast<int>(out.regions.size());
      for (int f : part) out.region[f] = id;
      if (first)
        out.regions[id] = std::move(piece);
      else
        out.regions.push_back(std::move(piece));
      first = false;
    }
    if (first) out.regions[cut.region].faces.clear();  // every part a lone triangle: the id stays, empty
  }
  // A region id left with no face would break the placer's bookkeeping only if a face named it; none does.
  return out;
}

int seam_edges_opened(const Topology& topo, const FlatRegions& before, const FlatRegions& after) {
  int opened = 0;
  for (int f = 0; f < before.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor[f][k];
      if (g > f && before.same_region(f, g) && !after.same_region(f, g)) ++opened;
    }
  return opened;
}

}  // namespace flowfold
