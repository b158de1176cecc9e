#include "unfold/placement.h"

#include <cmath>
#include <stdexcept>

#include "unfold/flat_regions.h"

namespace flowfold {

namespace {

// Coordinates of corner `c` in the frame of the directed edge a→b: along = t·|ab|, across = h·|ab| (left).
// Returned as the dimensionless (t, h) so the 2D image scales with the 2D hinge exactly as in 3D.
std::array<double, 2> edge_frame(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return {0.0, 0.0};  // degenerate face: collapse it onto the hinge instead of making NaNs
  return {ab.dot(ac) / len2, ab.cross(ac).norm() / len2};
}

}  // namespace

Corners2 place_root_face(const Mesh& mesh, int f) {
  const Vec3 a = mesh.corner(f, 0), b = mesh.corner(f, 1), c = mesh.corner(f, 2);
  const double len = (b - a).norm();
  const auto th = edge_frame(a, b, c);
  Corners2 out;
  out[0] = Vec2(0.0, 0.0);
  out[1] = Vec2(len, 0.0);
  out[2] = Vec2(th[0] * len, th[1] * len);
  return out;
}

EdgeFrame face_edge_frame(const Mesh& mesh, int f, int k) {
  return edge_frame(mesh.corner(f, k), mesh.corner(f, (k + 1) % 3), mesh.corner(f, (k + 2) % 3));
}

Corners2 place_child_face(const Mesh& mesh, const Topology& topo, int f, int k, const Corners2& g_corners) {
  return place_child_on_hinge(topo, f, k, face_edge_frame(mesh, f, k), g_corners);
}

Corners2 place_child_on_hinge(const Topology& topo, int f, int k, const EdgeFrame& th, const Corners2& g_corners) {
  const int kg = topo.neighbor_edge[f][k];
  // f's edge k runs p→q; in g (consistently oriented) the same edge runs q→p, as g's edge kg.
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  Corners2 out;
  out[k] = g_corners[(kg + 1) % 3];
  out[k1] = g_corners[kg];
  const Vec2 e = out[k1] - out[k];
  const Vec2 left(-e.y(), e.x());
  out[k2] = out[k] + th[0] * e + th[1] * left;
  return out;
}

int shared_edge(const Topology& topo, int f, int g) {
  for (int k = 0; k < 3; ++k)
    if (topo.neighbor[f][k] == g) return k;
  return -1;
}

std::vector<int> breadth_first_tree(const Mesh& mesh, const Topology& topo) {
  const int n = mesh.num_faces();
  std::vector<int> parent(n, -1);
  std::vector<char> seen(n, 0);
  std::vector<int> queue;
  queue.reserve(n);
  for (int root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = 1;
    queue.clear();
    queue.push_back(root);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int f = queue[head];
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g < 0 || seen[g]) continue;
        seen[g] = 1;
        parent[g] = f;
        queue.push_back(g);
      }
    }
  }
  return parent;
}

Net make_net(const Mesh& mesh, const Topology& topo, const std::vector<int>& parent,
             std::shared_ptr<const FlatRegions> flat) {
  const int n = mesh.num_faces();
  if (static_cast<int>(parent.size()) != n) throw std::invalid_argument("make_net: parent has the wrong size");
  std::vector<std::vector<int>> children(n);
  std::vector<int> roots;
  for (int f = 0; f < n; ++f) {
    const int p = parent[f];
    if (p < 0) {
      roots.push_back(f);
      continue;
    }
    if (p >= n || shared_edge(topo, f, p) < 0)
      throw std::invalid_argument("make_net: parent is not a dual neighbour");
    children[p].push_back(f);
  }
  Net net;
  net.positions = mesh.positions;
  net.parent = parent;
  net.corners.assign(n, Corners2{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()});
  std::vector<char> placed(n, 0);
  int num_placed = 0;
  FlatPlacer placer(std::move(flat));
  placer.begin();  // one traversal: every region lies in one piece
  for (int root : roots) {
    NetPiece piece;
    piece.root = root;
    net.corners[root] = placer.place(root, -1, place_root_face(mesh, root));
    placed[root] = 1;
    piece.faces.push_back(root);
    for (size_t head = 0; head < piece.faces.size(); ++head) {
      const int f = piece.faces[head];
      for (int c : children[f]) {
        const int k = shared_edge(topo, c, f);
        net.corners[c] = placer.place(c, k, place_child_face(mesh, topo, c, k, net.corners[f]));
        placed[c] = 1;
        piece.faces.push_back(c);
      }
    }
    num_placed += static_cast<int>(piece.faces.size());
    net.pieces.push_back(std::move(piece));
  }
  if (num_placed != n) throw std::invalid_argument("make_net: parent has a cycle");
  return net;
}

}  // namespace flowfold
