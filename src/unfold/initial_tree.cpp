#include "unfold/initial_tree.h"

#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "unfold/overlap_index.h"
#include "unfold/placement.h"

namespace flowfold {

namespace {

int find_root(std::vector<int>& up, int x) {
  while (up[x] != x) {
    up[x] = up[up[x]];
    x = up[x];
  }
  return x;
}

}  // namespace

std::vector<GreedyOrder> component_orders(const Mesh& mesh, const Topology& topo, GreedyOrder order) {
  std::vector<int> component;
  const int count = face_components(topo, component);
  return component_orders(component_counts(mesh.faces, topo, component, count), order);
}

std::vector<GreedyOrder> component_orders(const std::vector<ComponentCounts>& counts, GreedyOrder order) {
  if (order != GreedyOrder::kByTopology) return std::vector<GreedyOrder>(counts.size(), order);
  std::vector<GreedyOrder> orders(counts.size());
  for (size_t c = 0; c < counts.size(); ++c)
    orders[c] = counts[c].euler() == 2 ? GreedyOrder::kAcross : GreedyOrder::kSweep;
  return orders;
}

std::vector<int> greedy_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction, GreedyOrder order) {
  return greedy_tree(mesh, topo, direction, component_orders(mesh, topo, order));
}

Vec3 random_direction(Rng& rng) {
  for (;;) {
    const Vec3 d(rng.normal(), rng.normal(), rng.normal());
    const double len = d.norm();
    if (len > 1e-12) return d / len;
  }
}

std::vector<int> spanning_forest(const Topology& topo, const std::vector<char>& preferred) {
  const int n = static_cast<int>(topo.face_edge.size());
  std::vector<int> up(n);
  std::iota(up.begin(), up.end(), 0);
  std::vector<char> in_tree(topo.num_edges(), 0);
  for (int pass = 0; pass < 2; ++pass)
    for (int e = 0; e < topo.num_edges(); ++e) {
      const auto& sides = topo.edges[e].sides;
      if (sides.size() != 2 || (preferred[e] != 0) != (pass == 0)) continue;
      const int a = find_root(up, sides[0][0]), b = find_root(up, sides[1][0]);
      if (a == b) continue;  // would close a cycle (or the two sides are one face)
      up[std::max(a, b)] = std::min(a, b);
      in_tree[e] = 1;
    }
  // Orient from each component's smallest face, breadth-first.
  std::vector<int> parent(n, -1);
  std::vector<char> seen(n, 0);
  std::vector<int> queue;
  queue.reserve(n);
  for (int r = 0; r < n; ++r) {
    if (seen[r]) continue;
    seen[r] = 1;
    queue.assign(1, r);
    for (size_t h = 0; h < queue.size(); ++h) {
      const int f = queue[h];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g < 0 || seen[g] || !in_tree[topo.face_edge[f][k]]) continue;
        seen[g] = 1;
        parent[g] = f;
        queue.push_back(g);
      }
    }
  }
  return parent;
}

std::vector<int> greedy_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction,
                             const std::vector<GreedyOrder>& orders) {
  const int n = mesh.num_faces();
  std::vector<int> component;
  const int num_components = face_components(topo, component);
  if (static_cast<int>(orders.size()) != num_components)
    throw std::invalid_argument("greedy_tree: one order per component expected");
  double cell = mean_edge_length(mesh);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  std::vector<Corners2> corners(n, Corners2{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
  OverlapIndex index({}, corners, component, cell);
  std::vector<int> parent(n, -1);
  std::vector<char> placed(n, 0);

  // (key, sequence, face, edge of face towards its would-be parent); min-heaps, the sequence breaks ties.
  using Entry = std::tuple<double, long, int, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open, deferred;
  long seq = 0;
  // The key of placing f's neighbour across edge k (smallest first).
  auto hinge_key = [&](int f, int k) {
    if (orders[component[f]] == GreedyOrder::kSweep) {
      const int g = topo.neighbor[f][k];
      return -direction.dot(mesh.corner(g, 0) + mesh.corner(g, 1) + mesh.corner(g, 2));  // highest centroid
    }
    const Vec3 e = mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k);
    const double len = e.norm();
    return len > 0.0 ? std::abs(direction.dot(e)) / len : 1.0;  // |cos| to the direction
  };
  auto accept = [&](int g, int k, const Corners2& c) {
    placed[g] = 1;
    parent[g] = k >= 0 ? topo.neighbor[g][k] : -1;
    corners[g] = c;
    index.add(g, c);
    for (int j = 0; j < 3; ++j) {
      const int h = topo.neighbor[g][j];
      if (h >= 0 && !placed[h]) open.emplace(hinge_key(g, j), seq++, h, topo.neighbor_edge[g][j]);
    }
  };
  auto place = [&](int g, int k) { return place_child_face(mesh, topo, g, k, corners[topo.neighbor[g][k]]); };
  for (int r = 0; r < n; ++r) {
    if (placed[r]) continue;
    accept(r, -1, place_root_face(mesh, r));
    for (;;) {
      while (!open.empty()) {
        const auto [key, s, g, k] = open.top();
        open.pop();
        if (placed[g]) continue;
        const Corners2 c = place(g, k);
        const int cnt = index.count_at(g, c);
        if (cnt == 0)
          accept(g, k, c);
        else
          deferred.emplace(static_cast<double>(cnt), s, g, k);
      }
      if (deferred.empty()) break;
      const auto [cnt, s, g, k] = deferred.top();
      deferred.pop();
      if (placed[g]) continue;
      const Corners2 c = place(g, k);
      const int now = index.count_at(g, c);  // counts only grow as faces are added
      if (now > cnt)
        deferred.emplace(static_cast<double>(now), s, g, k);
      else
        accept(g, k, c);
    }
  }
  return parent;
}

std::vector<int> steepest_edge_tree(const Mesh& mesh, const Topology& topo, const Vec3& direction) {
  const int nv = mesh.num_vertices();
  std::vector<double> height(nv);
  for (int v = 0; v < nv; ++v) height[v] = direction.dot(mesh.positions[v]);
  int top = -1;
  for (int v = 0; v < nv; ++v)
    if (top < 0 || height[v] > height[top]) top = v;
  // Steepest incident edge per vertex: largest rise per unit length.
  std::vector<int> steepest(nv, -1);
  std::vector<double> best(nv, -2.0);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int a = topo.edges[e].v0, b = topo.edges[e].v1;
    const double len = (mesh.positions[b] - mesh.positions[a]).norm();
    if (!(len > 0.0)) continue;
    const double slope = (height[b] - height[a]) / len;
    if (slope > best[a]) best[a] = slope, steepest[a] = e;
    if (-slope > best[b]) best[b] = -slope, steepest[b] = e;
  }
  std::vector<char> uncut(topo.num_edges(), 1);
  for (int v = 0; v < nv; ++v)
    if (v != top && steepest[v] >= 0) uncut[steepest[v]] = 0;
  return spanning_forest(topo, uncut);
}

}  // namespace flowfold
