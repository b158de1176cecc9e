#include "layout/split_grow.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <utility>

#include "layout/geometry2d.h"
#include "layout/split_tree.h"
#include "unfold/predicates.h"

namespace flowfold {

namespace {

/// A face of the piece across one of its edges: `other` (local index), the edge's first corner in this face
/// and in the other one.
struct Across {
  int other, corner, other_corner;
};

/// Edges shared by exactly two faces of the piece (a non-manifold edge is no hinge).
std::vector<std::vector<Across>> piece_adjacency(const std::vector<int>& piece_faces, const std::vector<Triangle>& faces) {
  const int n = static_cast<int>(piece_faces.size());
  std::vector<std::tuple<int, int, int, int>> ends;  // (lower vertex, upper vertex, local face, corner)
  ends.reserve(3 * n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const int a = faces[piece_faces[i]][k], b = faces[piece_faces[i]][(k + 1) % 3];
      ends.emplace_back(std::min(a, b), std::max(a, b), i, k);
    }
  std::sort(ends.begin(), ends.end());
  std::vector<std::vector<Across>> adj(n);
  for (size_t s = 0; s < ends.size();) {
    size_t e = s;
    while (e < ends.size() && std::get<0>(ends[e]) == std::get<0>(ends[s]) && std::get<1>(ends[e]) == std::get<1>(ends[s])) ++e;
    // Two faces running the edge opposite ways (a consistently oriented pair): a hinge.
    if (e - s == 2 && faces[piece_faces[std::get<2>(ends[s])]][std::get<3>(ends[s])] !=
                          faces[piece_faces[std::get<2>(ends[s + 1])]][std::get<3>(ends[s + 1])]) {
      const int i = std::get<2>(ends[s]), ki = std::get<3>(ends[s]);
      const int j = std::get<2>(ends[s + 1]), kj = std::get<3>(ends[s + 1]);
      adj[i].push_back({j, ki, kj});
      adj[j].push_back({i, kj, ki});
    }
    s = e;
  }
  for (auto& list : adj) std::sort(list.begin(), list.end(), [](const Across& x, const Across& y) { return x.other < y.other; });
  return adj;
}

Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

/// Face `shape` (its net corners) hinged on the placed edge A→B, which is its corner `k` → corner k+1 edge
/// traversed the other way round by the face it hinges on: its two hinge corners become exactly A and B, the
/// third keeps its place relative to them. False for a degenerate hinge.
bool hinge_on(const std::array<Vec2, 3>& shape, int k, const Vec2& a, const Vec2& b, std::array<Vec2, 3>& out) {
  const Vec2 &p = shape[k], &q = shape[(k + 1) % 3], &w = shape[(k + 2) % 3];
  const Vec2 e = q - p;
  const double len2 = e.squaredNorm();
  if (len2 <= 0 || (b - a).squaredNorm() <= 0) return false;
  const double t = (w - p).dot(e) / len2, s = (e.x() * (w - p).y() - e.y() * (w - p).x()) / len2;
  out[k] = a;
  out[(k + 1) % 3] = b;
  out[(k + 2) % 3] = a + t * (b - a) + s * perp(b - a);
  return true;
}

struct Box2 {
  Vec2 lo, hi;
};
Box2 box_of(const std::array<Vec2, 3>& t) {
  return {t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2])};
}
bool boxes_meet(const Box2& x, const Box2& y) {
  return x.lo.x() <= y.hi.x() && y.lo.x() <= x.hi.x() && x.lo.y() <= y.hi.y() && y.lo.y() <= x.hi.y();
}

}  // namespace

double compactness_sum(const GrownParts& g, double scale) {
  // Outline = the faces' edges less twice each hinge inside the part (the edge both of whose corners are the
  // parent's: a hinge's corners are copied exactly).
  double sum = 0;
  for (const NetPiece& part : g.parts) {
    double outline = 0, area = 0;
    for (int f : part.faces) {
      const auto& c = g.corners[f];
      area += 0.5 * std::abs(cross2(c[0], c[1], c[2]));
      for (int k = 0; k < 3; ++k) outline += (c[(k + 1) % 3] - c[k]).norm();
      if (g.parent[f] < 0) continue;
      const auto& pc = g.corners[g.parent[f]];
      auto at_parent = [&](const Vec2& v) { return v == pc[0] || v == pc[1] || v == pc[2]; };
      for (int k = 0; k < 3; ++k)
        if (at_parent(c[k]) && at_parent(c[(k + 1) % 3])) {
          outline -= 2 * (c[(k + 1) % 3] - c[k]).norm();
          break;
        }
    }
    if (area > 0) sum += outline * scale / std::sqrt(area * scale * scale);
  }
  return sum;
}

GrownParts parts_from_cut(const Net& net, const PieceTree& t, const std::vector<char>& cut) {
  GrownParts g;
  g.parent = net.parent;
  g.corners = net.corners;
  std::vector<int> part(t.faces.size(), -1);
  for (size_t i = 0; i < t.faces.size(); ++i) {
    const int f = t.faces[i];
    if (t.parent[i] < 0 || cut[i]) {
      part[i] = static_cast<int>(g.parts.size());
      g.parts.push_back(NetPiece{f, {}});
      g.parent[f] = -1;
    } else {
      part[i] = part[t.parent[i]];
    }
    g.parts[part[i]].faces.push_back(f);
  }
  return g;
}

void dissolve_across(GrownParts& g, const NetPiece& piece, const std::vector<Triangle>& faces, double scale,
                     const std::function<bool(const std::vector<Vec2>&)>& fits) {
  const std::vector<int>& pf = piece.faces;
  const int n = static_cast<int>(pf.size());
  const std::vector<std::vector<Across>> adj = piece_adjacency(pf, faces);
  std::vector<int> local(*std::max_element(pf.begin(), pf.end()) + 1, -1);
  for (int i = 0; i < n; ++i) local[pf[i]] = i;
  const int k = static_cast<int>(g.parts.size());
  std::vector<int> part_of(n, -1);
  std::vector<double> area(k, 0);
  for (int p = 0; p < k; ++p)
    for (int f : g.parts[p].faces) {
      part_of[local[f]] = p;
      const auto& c = g.corners[f];
      area[p] += 0.5 * std::abs(cross2(c[0], c[1], c[2]));
    }
  std::vector<std::vector<Vec2>> hull(k);
  std::vector<char> dirty(k, 1), dead(k, 0);
  auto hull_of = [&](int p) -> const std::vector<Vec2>& {
    if (dirty[p]) {
      std::vector<Vec2> pts;
      for (int f : g.parts[p].faces)
        for (const Vec2& c : g.corners[f]) pts.push_back(c * scale);
      hull[p] = convex_hull(std::move(pts));
      dirty[p] = 0;
    }
    return hull[p];
  };
  // Children per face within its part (a part is a tree: a face's parent is in its part).
  std::vector<int> kids(n, 0);
  for (int f : pf)
    if (g.parent[f] >= 0) ++kids[local[g.parent[f]]];
  std::vector<int> order(k);
  for (int p = 0; p < k; ++p) order[p] = p;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] < area[b]; });
  int alive = k;
  for (int p : order) {
    if (alive <= 1) break;
    // What a failed attempt puts back: the part, and per move the face's hinge, corners and new part.
    const NetPiece saved = g.parts[p];
    struct Move {
      int face, old_parent, to, new_root, new_root_parent;
      std::array<Vec2, 3> old_corners;
    };
    std::vector<Move> moves;
    // Passes over the part's faces until it empties or nothing moves; at most 16, which bounds the work on a
    // large part that will not empty (each pass tests its leaves against their neighbours' faces).
    for (int pass = 0, progress = 1; progress && pass < 16 && !g.parts[p].faces.empty(); ++pass) {
      progress = 0;
      const std::vector<int> members = g.parts[p].faces;
      for (auto it = members.rbegin(); it != members.rend(); ++it) {
        const int f = *it;
        if (kids[local[f]] + (g.parent[f] >= 0) > 1) continue;  // not a leaf of the part's tree
        for (const Across& x : adj[local[f]]) {
          const int q = part_of[x.other];
          if (q == p || dead[q]) continue;
          const auto& co = g.corners[pf[x.other]];
          std::array<Vec2, 3> t;
          if (!hinge_on(g.corners[f], x.corner, co[(x.other_corner + 1) % 3], co[x.other_corner], t)) continue;
          std::vector<Vec2> h = hull_of(q);
          for (const Vec2& c : t) h.push_back(c * scale);
          h = convex_hull(std::move(h));
          if (!fits(h)) continue;
          const Box2 b = box_of(t);
          bool clear = true;
          for (int m : g.parts[q].faces)
            if (boxes_meet(b, box_of(g.corners[m])) && triangles_overlap(t, g.corners[m])) {
              clear = false;
              break;
            }
          if (!clear) continue;
          Move mv{f, g.parent[f], q, -1, -1, g.corners[f]};
          auto& pfaces = g.parts[p].faces;
          pfaces.erase(std::find(pfaces.begin(), pfaces.end(), f));
          if (g.parent[f] >= 0) {
            --kids[local[g.parent[f]]];
          } else if (kids[local[f]] == 1) {  // the root leaves: its one child roots the part
            const int child = *std::find_if(pfaces.begin(), pfaces.end(), [&](int h) { return g.parent[h] == f; });
            mv.new_root = child;
            mv.new_root_parent = f;
            g.parent[child] = -1;
            --kids[local[f]];
            g.parts[p].root = child;
          }
          g.parent[f] = pf[x.other];
          ++kids[x.other];
          g.corners[f] = t;
          g.parts[q].faces.push_back(f);
          part_of[local[f]] = q;
          hull[q] = std::move(h);
          moves.push_back(mv);
          progress = 1;
          break;
        }
      }
    }
    if (g.parts[p].faces.empty()) {
      dead[p] = 1;
      --alive;
      continue;
    }
    for (auto it = moves.rbegin(); it != moves.rend(); ++it) {
      g.parts[it->to].faces.pop_back();
      dirty[it->to] = 1;
      --kids[local[g.parent[it->face]]];
      if (it->old_parent >= 0) ++kids[local[it->old_parent]];
      g.parent[it->face] = it->old_parent;
      g.corners[it->face] = it->old_corners;
      part_of[local[it->face]] = p;
      if (it->new_root >= 0) g.parent[it->new_root] = it->new_root_parent, ++kids[local[it->face]];
    }
    g.parts[p] = saved;
  }
  std::vector<NetPiece> kept;
  for (int p = 0; p < k; ++p)
    if (!dead[p]) kept.push_back(std::move(g.parts[p]));
  g.parts = std::move(kept);
}

GrownParts grow_parts(const Net& net, const NetPiece& piece, const std::vector<Triangle>& faces,
                      const std::vector<Vec3>& positions, double scale, double radius_mm,
                      const std::function<bool(const std::vector<Vec2>&)>& fits) {
  const std::vector<int>& pf = piece.faces;
  const int n = static_cast<int>(pf.size());
  const std::vector<std::vector<Across>> adj = piece_adjacency(pf, faces);
  std::vector<Vec3> c3(n);
  for (int i = 0; i < n; ++i)
    c3[i] = (positions[faces[pf[i]][0]] + positions[faces[pf[i]][1]] + positions[faces[pf[i]][2]]) / 3;
  const double radius = radius_mm / (scale * net.scale);  // model units: corners = net.scale × positions

  GrownParts g;
  g.parent.assign(net.num_faces(), -1);
  g.corners = net.corners;
  std::vector<int> part_of(n, -1);
  auto to_mm = [&](const std::array<Vec2, 3>& t) { return std::vector<Vec2>{t[0] * scale, t[1] * scale, t[2] * scale}; };

  for (int start = 0; start < n; ++start) {
    while (part_of[start] < 0) {
      // What is left of the piece around `start`, its middle, and its face farthest from that middle.
      std::vector<int> comp = {start};
      std::vector<char> seen(n, 0);
      seen[start] = 1;
      for (size_t q = 0; q < comp.size(); ++q)
        for (const Across& x : adj[comp[q]])
          if (part_of[x.other] < 0 && !seen[x.other]) seen[x.other] = 1, comp.push_back(x.other);
      Vec3 mid = Vec3::Zero();
      for (int i : comp) mid += c3[i];
      mid /= static_cast<double>(comp.size());
      int seed = comp[0];
      double far = -1;
      for (int i : comp)
        if ((c3[i] - mid).squaredNorm() > far * (1 + 1e-12)) far = (c3[i] - mid).squaredNorm(), seed = i;
      const double d = std::sqrt(far);
      const Vec3 anchor = d > 0 ? Vec3(c3[seed] + (mid - c3[seed]) * (std::min(radius, d) / d)) : c3[seed];

      const int id = static_cast<int>(g.parts.size());
      g.parts.push_back(NetPiece{pf[seed], {pf[seed]}});
      part_of[seed] = id;
      std::vector<Vec2> hull = convex_hull(to_mm(g.corners[pf[seed]]));
      if (!fits(hull)) continue;  // too large on its own: a part of one face
      std::vector<int> members = {seed};
      std::vector<Box2> boxes = {box_of(g.corners[pf[seed]])};
      // (distance, face, placed face, corner of face, corner of placed face): nearest to the anchor first.
      using Item = std::tuple<double, int, int, int, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> frontier;
      auto push_around = [&](int i) {
        for (const Across& x : adj[i])
          if (part_of[x.other] < 0) frontier.push({(c3[x.other] - anchor).norm(), x.other, i, x.other_corner, x.corner});
      };
      push_around(seed);
      while (!frontier.empty()) {
        const auto [dist, j, i, kj, ki] = frontier.top();
        frontier.pop();
        if (part_of[j] >= 0) continue;
        // The placed face i holds the edge from its corner ki to ki+1; j runs it the other way.
        std::array<Vec2, 3> t;
        const auto& ci = g.corners[pf[i]];
        if (!hinge_on(net.corners[pf[j]], kj, ci[(ki + 1) % 3], ci[ki], t)) continue;
        std::vector<Vec2> h = hull;
        for (const Vec2& c : t) h.push_back(c * scale);
        h = convex_hull(std::move(h));
        if (!fits(h)) continue;
        const Box2 b = box_of(t);
        bool clear = true;
        for (size_t m = 0; m < members.size() && clear; ++m)
          if (boxes_meet(b, boxes[m]) && triangles_overlap(t, g.corners[pf[members[m]]])) clear = false;
        if (!clear) continue;
        part_of[j] = id;
        g.corners[pf[j]] = t;
        g.parent[pf[j]] = pf[i];
        g.parts[id].faces.push_back(pf[j]);
        members.push_back(j);
        boxes.push_back(b);
        hull = std::move(h);
        push_around(j);
      }
    }
  }
  g.compactness_sum = compactness_sum(g, scale);
  return g;
}

}  // namespace flowfold
