#include "render/cutter_paths.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>

#include "render/point_index.h"

namespace flowfold {

namespace {

constexpr double kSnap = kCutterSnap;

using EdgeKey = std::pair<int, int>;  // (smaller point, larger point)
EdgeKey key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

/// What lies on the paper side of a cut edge: a point inside the face or tab it bounds, and its piece.
struct Owner {
  Vec2 inside;
  int piece = -1;
};

double signed_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % loop.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

/// The page's faces bucketed by a uniform grid of their bounding boxes, to find the piece a fold line
/// borders: its midpoint lies on a side of one of that piece's faces (a tab's hinge on the side it hangs on).
class FaceGrid {
 public:
  explicit FaceGrid(const Page& page) : page_(page) {
    for (size_t i = 0; i < page.faces.size(); ++i) {
      const auto [x0, y0, x1, y1] = box(page.faces[i]);
      for (long long cx = cell(x0); cx <= cell(x1); ++cx)
        for (long long cy = cell(y0); cy <= cell(y1); ++cy) cells_[{cx, cy}].push_back(static_cast<int>(i));
    }
  }
  /// The piece of the first face (in page order) with a side through `p`, -1 when none.
  int piece_at(const Vec2& p) const {
    auto it = cells_.find({cell(p.x()), cell(p.y())});
    if (it == cells_.end()) return -1;
    for (int i : it->second) {
      const auto& t = page_.faces[i];
      for (int k = 0; k < 3; ++k)
        if (distance_to_segment(p, t[k], t[(k + 1) % 3]) <= 1e-6)
          return static_cast<size_t>(i) < page_.face_piece.size() ? page_.face_piece[i] : -1;
    }
    return -1;
  }

 private:
  static constexpr double kGridCell = 5;  // mm
  static long long cell(double v) { return static_cast<long long>(std::floor(v / kGridCell)); }
  static std::array<double, 4> box(const std::array<Vec2, 3>& t) {
    return {std::min({t[0].x(), t[1].x(), t[2].x()}) - 1e-6, std::min({t[0].y(), t[1].y(), t[2].y()}) - 1e-6,
            std::max({t[0].x(), t[1].x(), t[2].x()}) + 1e-6, std::max({t[0].y(), t[1].y(), t[2].y()}) + 1e-6};
  }
  const Page& page_;
  std::map<std::pair<long long, long long>, std::vector<int>> cells_;
};

}  // namespace

FoldAction fold_action(const CutterOptions& options, FoldKind kind) {
  return kind == FoldKind::Mountain ? options.mountain : kind == FoldKind::Valley ? options.valley : options.tab;
}

CutterPaths cutter_paths(const Page& page, const CutterOptions& options) {
  CutterPaths out;
  if (!page.folds.empty()) {
    const FaceGrid grid(page);
    for (const FoldLine& f : page.folds)
      if (fold_action(options, f.kind) != FoldAction::Skip && (f.line.b - f.line.a).norm() > kSnap)
        out.scores.push_back({f.line, f.kind, grid.piece_at((f.line.a + f.line.b) / 2.0)});
  }

  PointIndex pts;
  std::vector<EdgeKey> edges;
  std::map<EdgeKey, int> edge_of;
  for (const Segment& s : page.cuts) {
    const int a = pts.insert(s.a), b = pts.insert(s.b);
    if (a == b) continue;
    if (edge_of.emplace(key(a, b), static_cast<int>(edges.size())).second) edges.emplace_back(a, b);
  }
  const int n = pts.size(), ne = static_cast<int>(edges.size());
  if (ne == 0) return out;

  // The paper side of each cut edge, from the faces and tabs it bounds.
  std::map<EdgeKey, Owner> owner;
  auto own = [&](const Vec2& p, const Vec2& q, const Vec2& inside, int piece) {
    const int a = pts.find(p), b = pts.find(q);
    if (a < 0 || b < 0 || a == b || !edge_of.count(key(a, b))) return;
    owner.emplace(key(a, b), Owner{inside, piece});
  };
  for (size_t i = 0; i < page.faces.size(); ++i) {
    const auto& t = page.faces[i];
    const Vec2 c = (t[0] + t[1] + t[2]) / 3.0;
    const int piece = i < page.face_piece.size() ? page.face_piece[i] : -1;
    for (int k = 0; k < 3; ++k) own(t[k], t[(k + 1) % 3], c, piece);
  }
  // A tab belongs to the piece of the face it hangs on (a piece whose every side has a tab is all tab sides).
  std::map<int, int> mesh_face_piece;
  for (size_t i = 0; i < page.face_mesh.size() && i < page.face_piece.size(); ++i)
    mesh_face_piece.emplace(page.face_mesh[i], page.face_piece[i]);
  for (const Tab& tab : page.tabs) {
    if (tab.polygon.size() < 3) continue;
    Vec2 c(0, 0);
    for (const Vec2& p : tab.polygon) c += p / static_cast<double>(tab.polygon.size());
    const auto it = mesh_face_piece.find(tab.face);
    const int piece = it == mesh_face_piece.end() ? -1 : it->second;
    for (size_t k = 0; k < tab.polygon.size(); ++k) own(tab.polygon[k], tab.polygon[(k + 1) % tab.polygon.size()], c, piece);
  }

  // Half-edges 2e (a→b) and 2e+1 (b→a); at each point its outgoing half-edges by angle, counter-clockwise.
  auto from = [&](int h) { return h % 2 == 0 ? edges[h / 2].first : edges[h / 2].second; };
  auto to = [&](int h) { return h % 2 == 0 ? edges[h / 2].second : edges[h / 2].first; };
  std::vector<std::vector<int>> outgoing(n);
  for (int h = 0; h < 2 * ne; ++h) outgoing[from(h)].push_back(h);
  std::vector<int> slot(2 * ne);
  for (auto& hs : outgoing) {
    std::vector<double> angle;
    for (int h : hs) {
      const Vec2 d = pts[to(h)] - pts[from(h)];
      angle.push_back(std::atan2(d.y(), d.x()));
    }
    std::vector<int> order(hs.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int i, int j) { return angle[i] < angle[j]; });
    std::vector<int> sorted;
    for (int i : order) sorted.push_back(hs[i]);
    hs = sorted;
    for (size_t i = 0; i < hs.size(); ++i) slot[hs[i]] = static_cast<int>(i);
  }

  // Components; a component with a point of odd degree cannot be a set of loops (a tile window cut it).
  std::vector<int> comp(n, -1);
  int ncomp = 0;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0) continue;
    std::vector<int> stack = {s};
    comp[s] = ncomp;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int h : outgoing[v])
        if (comp[to(h)] < 0) comp[to(h)] = ncomp, stack.push_back(to(h));
    }
    ++ncomp;
  }
  std::vector<std::vector<int>> odd(ncomp);  // points of odd degree per component, in order
  for (int v = 0; v < n; ++v)
    if (outgoing[v].size() % 2 == 1) odd[comp[v]].push_back(v);

  std::vector<bool> used(2 * ne, false);
  for (int e = 0; e < ne; ++e) {
    const int c = comp[edges[e].first];
    if (odd[c].empty()) {
      for (int start : {2 * e, 2 * e + 1}) {
        if (used[start]) continue;
        // Trace the face on the left of `start`: at each point leave by the next half-edge clockwise
        // from the one we came in on.
        std::vector<int> cycle;
        int h = start;
        do {
          used[h] = true;
          cycle.push_back(h);
          const auto& hs = outgoing[to(h)];
          const int twin = h ^ 1;
          h = hs[(slot[twin] + hs.size() - 1) % hs.size()];
        } while (h != start && cycle.size() <= static_cast<size_t>(2 * ne));
        CutterPath path;
        path.closed = true;
        for (int x : cycle) path.points.push_back(pts[from(x)]);
        // Keep the loop when the paper is on its right (it faces void): ask the first edge that knows.
        std::optional<bool> paper_left;
        for (int x : cycle) {
          auto it = owner.find(key(from(x), to(x)));
          if (it == owner.end()) continue;
          const Vec2 a = pts[from(x)], b = pts[to(x)];
          paper_left = cross(b - a, it->second.inside - a) > 0;
          path.piece = it->second.piece;
          if (path.piece >= 0) break;
        }
        const double area = signed_area(path.points);
        if (!paper_left) {
          // No face or tab bounds it (stray cut lines): keep the loop around the outside, once.
          if (area < 0) out.outer.push_back(std::move(path));
        } else if (!*paper_left) {
          (area < 0 ? out.outer : out.inner).push_back(std::move(path));
        }
      }
    } else {
      // Open component: walk from an end (odd point) with unused edges, as far as unused edges go, until
      // this edge is used too.
      while (!used[2 * e]) {
        int v = edges[e].first;
        for (int w : odd[c])
          if (std::any_of(outgoing[w].begin(), outgoing[w].end(), [&](int h) { return !used[h]; })) {
            v = w;
            break;
          }
        CutterPath path;
        path.points.push_back(pts[v]);
        for (;;) {
          auto it = std::find_if(outgoing[v].begin(), outgoing[v].end(), [&](int h) { return !used[h]; });
          if (it == outgoing[v].end()) break;
          used[*it] = used[*it ^ 1] = true;
          v = to(*it);
          path.points.push_back(pts[v]);
        }
        if (path.points.size() > 3 && (path.points.front() - path.points.back()).norm() <= kSnap) {
          path.points.pop_back();
          path.closed = true;
        }
        out.open.push_back(std::move(path));
      }
    }
  }
  return out;
}

std::vector<Segment> dash_segment(const Segment& s, const std::vector<double>& pattern) {
  const double len = (s.b - s.a).norm();
  double period = 0;
  for (double d : pattern) period += d;
  if (pattern.empty() || period <= 0 || len <= 0) return {s};
  if (pattern.size() % 2 == 1) {  // as SVG does: an odd list is repeated to make it even
    std::vector<double> even = pattern;
    even.insert(even.end(), pattern.begin(), pattern.end());
    return dash_segment(s, even);
  }
  const Vec2 u = (s.b - s.a) / len;
  std::vector<Segment> out;
  double t = 0;
  for (size_t i = 0; t < len; i = (i + 1) % pattern.size()) {
    const double t1 = std::min(len, t + pattern[i]);
    if (i % 2 == 0 && t1 > t) out.push_back({s.a + u * t, s.a + u * t1});
    t = t1;
  }
  return out;
}

double path_length(const CutterPath& path) {
  double len = 0;
  const size_t n = path.points.size();
  for (size_t i = 0; i + 1 < n; ++i) len += (path.points[i + 1] - path.points[i]).norm();
  if (path.closed && n > 1) len += (path.points.front() - path.points.back()).norm();
  return len;
}

}  // namespace flowfold
