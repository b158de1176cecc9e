#include "layout/split_compact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "layout/geometry2d.h"

namespace flowfold {

namespace {

using Fits = std::function<bool(const std::vector<Vec2>&)>;

std::vector<Vec2> hull_of(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  std::vector<Vec2> pts = a;
  pts.insert(pts.end(), b.begin(), b.end());
  return convex_hull(std::move(pts));
}

/// What every candidate partition of the piece shares: triangles in mm, tree neighbours, hinge lengths.
struct PieceGeometry {
  int n = 0;
  std::vector<std::vector<Vec2>> tri;  // mm
  std::vector<Vec2> centroid;
  std::vector<double> area, perimeter;
  std::vector<double> hinge;  // mm, the edge to the parent (0 at the root)
  std::vector<std::vector<int>> nbrs;
  std::vector<char> fits_alone;
  const PieceTree* tree = nullptr;
  const Fits* fits = nullptr;

  /// Length of the hinge between tree neighbours i and j.
  double link(int i, int j) const { return tree->parent[i] == j ? hinge[i] : hinge[j]; }
};

PieceGeometry piece_geometry(const Net& net, const PieceTree& t, double scale, const Fits& fits) {
  PieceGeometry g;
  g.n = static_cast<int>(t.faces.size());
  g.tree = &t;
  g.fits = &fits;
  g.tri.resize(g.n);
  g.centroid.resize(g.n);
  g.area.resize(g.n);
  g.perimeter.resize(g.n);
  g.hinge.assign(g.n, 0);
  g.nbrs.assign(g.n, {});
  g.fits_alone.assign(g.n, 0);
  for (int i = 0; i < g.n; ++i) {
    const auto& c = net.corners[t.faces[i]];
    g.tri[i] = {c[0] * scale, c[1] * scale, c[2] * scale};
    g.centroid[i] = (g.tri[i][0] + g.tri[i][1] + g.tri[i][2]) / 3;
    g.area[i] = 0.5 * std::abs(cross2(g.tri[i][0], g.tri[i][1], g.tri[i][2]));
    g.perimeter[i] = (g.tri[i][1] - g.tri[i][0]).norm() + (g.tri[i][2] - g.tri[i][1]).norm() +
                     (g.tri[i][0] - g.tri[i][2]).norm();
    g.fits_alone[i] = fits(convex_hull(g.tri[i]));
    if (t.parent[i] >= 0) {
      g.hinge[i] = hinge_length(net, t.faces[i], t.faces[t.parent[i]]) * scale;
      g.nbrs[i].push_back(t.parent[i]);
    }
    for (int c2 : t.children[i]) g.nbrs[i].push_back(c2);
  }
  return g;
}

/// A partition into connected parts (part id per local face) with a cached hull per part.
class Partition {
 public:
  Partition(const PieceGeometry& g, std::vector<int> part) : g_(g), part_(std::move(part)) {
    const int k = *std::max_element(part_.begin(), part_.end()) + 1;
    hull_.assign(k, {});
    dirty_.assign(k, 1);
  }

  int parts() const {
    std::vector<char> used(hull_.size(), 0);
    int k = 0;
    for (int p : part_) k += !used[p], used[p] = 1;
    return k;
  }
  /// Σ over parts of outline / sqrt(area): lower is more compact.
  double compactness_sum() const {
    std::vector<double> outline(hull_.size(), 0), area(hull_.size(), 0);
    for (int i = 0; i < g_.n; ++i) {
      outline[part_[i]] += g_.perimeter[i];
      area[part_[i]] += g_.area[i];
      const int p = g_.tree->parent[i];
      if (p >= 0 && part_[i] == part_[p]) outline[part_[i]] -= 2 * g_.hinge[i];
    }
    double sum = 0;
    for (size_t p = 0; p < area.size(); ++p)
      if (area[p] > 0) sum += outline[p] / std::sqrt(area[p]);
    return sum;
  }
  const std::vector<int>& part() const { return part_; }

  void improve() {
    merge_neighbours();
    dissolve_small();
    merge_neighbours();
    shorten_cuts();
  }

 private:
  const std::vector<Vec2>& hull(int p) {
    if (dirty_[p]) {
      std::vector<Vec2> pts;
      for (int i = 0; i < g_.n; ++i)
        if (part_[i] == p) pts.insert(pts.end(), g_.tri[i].begin(), g_.tri[i].end());
      hull_[p] = convex_hull(std::move(pts));
      dirty_[p] = 0;
    }
    return hull_[p];
  }
  bool fits(const std::vector<Vec2>& h) const { return (*g_.fits)(h); }
  std::vector<double> part_areas() const {
    std::vector<double> a(hull_.size(), 0);
    for (int i = 0; i < g_.n; ++i) a[part_[i]] += g_.area[i];
    return a;
  }
  /// Parts in increasing area (ids break ties), the ones in use only.
  std::vector<int> smallest_first() const {
    const std::vector<double> a = part_areas();
    std::vector<int> order;
    for (int p = 0; p < static_cast<int>(a.size()); ++p)
      if (a[p] > 0) order.push_back(p);
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return a[x] < a[y]; });
    return order;
  }

  /// Joins two neighbouring parts whose union still fits, smallest part first, longest shared cut first.
  void merge_neighbours() {
    for (bool changed = true; changed;) {
      changed = false;
      const int k = static_cast<int>(hull_.size());
      std::vector<std::vector<std::pair<int, double>>> adj(k);
      for (int i = 0; i < g_.n; ++i) {
        const int p = g_.tree->parent[i];
        if (p < 0 || part_[i] == part_[p]) continue;
        adj[part_[i]].push_back({part_[p], g_.hinge[i]});
        adj[part_[p]].push_back({part_[i], g_.hinge[i]});
      }
      for (int a : smallest_first()) {
        std::vector<std::pair<int, double>> shared;  // neighbour part, total shared length
        for (const auto& [b, len] : adj[a]) {
          auto it = std::find_if(shared.begin(), shared.end(), [&](const auto& s) { return s.first == b; });
          if (it == shared.end()) shared.push_back({b, len});
          else it->second += len;
        }
        std::stable_sort(shared.begin(), shared.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
        for (const auto& [b, len] : shared) {
          std::vector<Vec2> h = hull_of(hull(a), hull(b));
          if (!fits(h)) continue;
          for (int& p : part_) if (p == a) p = b;
          hull_[b] = std::move(h);
          hull_[a].clear();
          changed = true;
          break;
        }
        if (changed) break;
      }
    }
  }

  /// Hands a small part's faces, leaves first, to the neighbours they fit; kept only when the part empties.
  void dissolve_small() {
    for (int a : smallest_first()) {
      if (parts() <= 1) return;
      const std::vector<int> saved_part = part_;
      std::vector<std::pair<int, std::vector<Vec2>>> saved_hulls;
      int left = 0;
      for (int p : part_) left += p == a;
      for (bool progress = true; progress && left > 0;) {
        progress = false;
        for (int f = 0; f < g_.n; ++f) {
          if (part_[f] != a) continue;
          int in_a = 0;
          for (int j : g_.nbrs[f]) in_a += part_[j] == a;
          if (in_a > 1) continue;  // not a leaf of the part: moving it would split the part
          for (int j : g_.nbrs[f]) {
            const int q = part_[j];
            if (q == a) continue;
            std::vector<Vec2> h = hull_of(hull(q), g_.tri[f]);
            if (!fits(h)) continue;
            saved_hulls.push_back({q, hull_[q]});
            hull_[q] = std::move(h);
            part_[f] = q;
            --left;
            progress = true;
            break;
          }
        }
      }
      if (left == 0) {
        hull_[a].clear();
      } else {
        part_ = saved_part;
        for (auto it = saved_hulls.rbegin(); it != saved_hulls.rend(); ++it) hull_[it->first] = std::move(it->second);
      }
    }
  }

  /// Moves a face at a part's edge across to the neighbour it shares more cut length with, where it fits:
  /// each move shortens the cut, so this ends; a part of one face moved away is one part fewer.
  void shorten_cuts() {
    for (int round = 0; round < 20; ++round) {
      bool moved = false;
      for (int f = 0; f < g_.n; ++f) {
        const int a = part_[f];
        double in_a = 0;
        int deg_a = 0;
        for (int j : g_.nbrs[f])
          if (part_[j] == a) in_a += g_.link(f, j), ++deg_a;
        if (deg_a > 1) continue;
        int best = -1;
        double best_gain = 1e-9;
        for (int j : g_.nbrs[f]) {
          const int q = part_[j];
          if (q == a) continue;
          double in_q = 0;
          for (int k : g_.nbrs[f])
            if (part_[k] == q) in_q += g_.link(f, k);
          if (in_q - in_a > best_gain) best = q, best_gain = in_q - in_a;
        }
        if (best < 0) continue;
        std::vector<Vec2> h = hull_of(hull(best), g_.tri[f]);
        if (!fits(h)) continue;
        hull_[best] = std::move(h);
        part_[f] = best;
        dirty_[a] = 1;
        moved = true;
      }
      if (!moved) return;
    }
  }

  const PieceGeometry& g_;
  std::vector<int> part_;
  std::vector<std::vector<Vec2>> hull_;
  std::vector<char> dirty_;
};

/// Part ids of a cut: a face is in its parent's part unless it was cut off.
std::vector<int> parts_of_cut(const PieceTree& t, const std::vector<char>& cut) {
  const int n = static_cast<int>(t.faces.size());
  std::vector<int> part(n, -1);
  int next = 0;
  for (int i = 0; i < n; ++i) part[i] = t.parent[i] < 0 || cut[i] ? next++ : part[t.parent[i]];
  return part;
}

}  // namespace

CompactCut compact_split(const Net& net, const PieceTree& tree, double scale, const Fits& fits,
                                const std::vector<char>& bottom_up_cut, const std::vector<char>& largest_first_cut,
                                int& too_large) {
  const PieceGeometry g = piece_geometry(net, tree, scale, fits);
  for (char f : g.fits_alone) too_large += !f;
  // Both child orders of the bottom-up rule; the caller's (smallest first) comes first and wins ties.
  std::vector<std::vector<int>> candidates = {parts_of_cut(tree, bottom_up_cut), parts_of_cut(tree, largest_first_cut)};
  std::vector<int> best;
  std::pair<int, double> best_score{0, 0};
  for (std::vector<int>& c : candidates) {
    Partition p(g, std::move(c));
    p.improve();
    const std::pair<int, double> score{p.parts(), p.compactness_sum()};
    if (best.empty() || score.first < best_score.first ||
        (score.first == best_score.first && score.second < best_score.second - 1e-9)) {
      best = p.part();
      best_score = score;
    }
  }
  CompactCut r;
  r.cut.assign(g.n, 0);
  for (int i = 0; i < g.n; ++i) r.cut[i] = tree.parent[i] >= 0 && best[i] != best[tree.parent[i]];
  r.parts = best_score.first;
  r.compactness_sum = best_score.second;
  return r;
}

}  // namespace flowfold
