#include "unfold/region_partition.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace flowfold {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct DualGraph {
  std::vector<Vec3> centroid;                 // per mesh face (only those in the set are filled)
  std::vector<std::array<double, 3>> cost;    // cost of the step across edge k of face f
};

// Smoothness of the hinge between f and g: 1 when coplanar, 0 when folded flat (normals opposite).
double smoothness(const Vec3& nf, const Vec3& ng) { return 0.5 * (1.0 + std::clamp(nf.dot(ng), -1.0, 1.0)); }

DualGraph build_dual(const Mesh& mesh, const Topology& topo, const std::vector<char>& in_set,
                     const std::vector<int>& faces, const RegionPartitionOptions& options) {
  DualGraph g;
  g.centroid.assign(mesh.num_faces(), Vec3::Zero());
  std::vector<Vec3> normal(mesh.num_faces(), Vec3::Zero());
  for (int f : faces) {
    g.centroid[f] = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
    const Vec3 n = face_area_vector(mesh.positions, mesh.faces[f]);
    if (n.norm() > 0.0) normal[f] = n.normalized();
  }
  g.cost.assign(mesh.num_faces(), {kInf, kInf, kInf});
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int n = topo.neighbor[f][k];
      if (n < 0 || !in_set[n]) continue;
      const double d = (g.centroid[f] - g.centroid[n]).norm();
      g.cost[f][k] = std::max(d, 1e-300) * (1.0 + options.crease_cost * (1.0 - smoothness(normal[f], normal[n])));
    }
  return g;
}

using Item = std::pair<double, int>;  // (distance, face)

// Dijkstra from `sources` (their labels in `label`), relaxing dist/label where a shorter path is found.
void grow(const Topology& topo, const DualGraph& g, const std::vector<int>& sources, std::vector<double>& dist,
          std::vector<int>& label, std::vector<int>* order) {
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (int s : sources) heap.push({dist[s], s});
  while (!heap.empty()) {
    const auto [d, f] = heap.top();
    heap.pop();
    if (d > dist[f]) continue;
    if (order) order->push_back(f);
    for (int k = 0; k < 3; ++k) {
      const double c = g.cost[f][k];
      if (c == kInf) continue;
      const int n = topo.neighbor[f][k];
      if (d + c < dist[n]) {
        dist[n] = d + c;
        label[n] = label[f];
        heap.push({dist[n], n});
      }
    }
  }
}

}  // namespace

std::vector<std::vector<int>> partition_regions(const Mesh& mesh, const Topology& topo, const std::vector<int>& faces,
                                                int count, const RegionPartitionOptions& options) {
  if (faces.empty()) return {};
  std::vector<char> in_set(mesh.num_faces(), 0);
  for (int f : faces) in_set[f] = 1;
  const DualGraph g = build_dual(mesh, topo, in_set, faces, options);
  std::vector<int> sorted = faces;
  std::sort(sorted.begin(), sorted.end());
  count = std::clamp(count, 1, static_cast<int>(faces.size()));

  // Farthest-point sampling: the first seed is the face farthest from the smallest face; each next one the face
  // farthest from all seeds so far. An unreached face (another part of the set) is infinitely far, so every part
  // gets a seed before any part gets a second.
  std::vector<double> dist(mesh.num_faces(), kInf);
  std::vector<int> label(mesh.num_faces(), -1);
  std::vector<int> seeds;
  {
    std::vector<double> probe(mesh.num_faces(), kInf);
    std::vector<int> unused(mesh.num_faces(), 0);
    probe[sorted.front()] = 0.0;
    grow(topo, g, {sorted.front()}, probe, unused, nullptr);
    int first = sorted.front();
    for (int f : sorted)
      if (probe[f] != kInf && probe[f] > probe[first]) first = f;
    seeds.push_back(first);
  }
  auto add_seed = [&](int s) {
    label[s] = static_cast<int>(seeds.size()) - 1;
    dist[s] = 0.0;
    grow(topo, g, {s}, dist, label, nullptr);
  };
  add_seed(seeds.front());
  auto farthest = [&] {
    int best = -1;
    for (int f : sorted)
      if (best < 0 || dist[f] > dist[best]) best = f;
    return best;
  };
  while (static_cast<int>(seeds.size()) < count) {
    seeds.push_back(farthest());
    add_seed(seeds.back());
  }
  for (int f = farthest(); dist[f] == kInf; f = farthest()) {  // parts of the set the seeds did not reach
    seeds.push_back(f);
    add_seed(f);
  }
  // A last multi-source pass lists each region's faces in the order reached (seed first, then outwards).
  std::fill(dist.begin(), dist.end(), kInf);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    dist[seeds[i]] = 0.0;
    label[seeds[i]] = static_cast<int>(i);
  }
  std::vector<int> order;
  grow(topo, g, seeds, dist, label, &order);
  std::vector<std::vector<int>> regions(seeds.size());
  for (int f : order) regions[label[f]].push_back(f);
  std::erase_if(regions, [](const std::vector<int>& r) { return r.empty(); });
  return regions;
}

}  // namespace flowfold
