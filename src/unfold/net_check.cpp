#include "unfold/net_check.h"

#include <cmath>

#include "unfold/overlap_index.h"
#include "unfold/placement.h"
#include "unfold/predicates.h"

namespace flowfold {

namespace {

void problem(NetCheck& c, std::vector<int>& per_kind, int kind, const std::string& text) {
  c.ok = false;
  if (per_kind[kind]++ < 5) c.problems.push_back(text);
}

}  // namespace

NetCheck check_net(const Mesh& mesh, const Topology& topo, const Net& net, const NetCheckOptions& options) {
  NetCheck c;
  std::vector<int> per_kind(8, 0);
  const int n = mesh.num_faces();
  if (net.num_faces() != n || static_cast<int>(net.corners.size()) != n ||
      static_cast<int>(net.positions.size()) != mesh.num_vertices()) {
    problem(c, per_kind, 0, "net and mesh sizes differ");
    return c;
  }
  std::vector<int> piece(n, -1), rank(n, -1);
  for (size_t p = 0; p < net.pieces.size(); ++p) {
    const auto& faces = net.pieces[p].faces;
    for (size_t i = 0; i < faces.size(); ++i) {
      const int f = faces[i];
      if (f < 0 || f >= n) {
        problem(c, per_kind, 1, "face index out of range");
        continue;
      }
      if (piece[f] >= 0) problem(c, per_kind, 1, "face " + std::to_string(f) + " listed twice");
      piece[f] = static_cast<int>(p);
      rank[f] = static_cast<int>(i);
    }
    if (faces.empty() || net.pieces[p].root != faces[0] || net.parent[faces[0]] != -1)
      problem(c, per_kind, 2, "piece " + std::to_string(p) + " does not start at its root");
  }
  for (int f = 0; f < n; ++f)
    if (piece[f] < 0) problem(c, per_kind, 1, "face " + std::to_string(f) + " in no piece");
  if (!c.ok) return c;

  const double s = net.scale;
  for (int f = 0; f < n; ++f) {
    const auto& uv = net.corners[f];
    const Triangle& t = mesh.faces[f];
    for (int k = 0; k < 3; ++k) {
      const double l3 = s * (net.positions[t[(k + 1) % 3]] - net.positions[t[k]]).norm();
      const double l2 = (uv[(k + 1) % 3] - uv[k]).norm();
      const double err = l3 > 0.0 ? std::abs(l2 - l3) / l3 : std::abs(l2);
      c.max_length_error = std::max(c.max_length_error, err);
      // A flat face's triangles are laid in its plane, so their lengths may change by the flattening the net states,
      // and a face hinged on such an edge takes that edge's length with it.
      const double tol = std::max(options.length_tolerance, net.flat_length_error * (1 + 1e-6) + 1e-12);
      if (!(err <= tol))
        problem(c, per_kind, 3, "face " + std::to_string(f) + " edge " + std::to_string(k) + " has the wrong length");
    }
    if (face_area(net.positions, t) > 0.0 && orient2d(uv[0], uv[1], uv[2]) <= 0) {
      ++c.mirrored;
      problem(c, per_kind, 4, "face " + std::to_string(f) + " is mirrored or flat in 2D");
    }
    const int p = net.parent[f];
    if (p < 0) {
      if (net.pieces[piece[f]].root != f) problem(c, per_kind, 2, "face " + std::to_string(f) + " is a second root");
      continue;
    }
    if (p >= n || piece[p] != piece[f] || rank[p] >= rank[f]) {
      problem(c, per_kind, 2, "face " + std::to_string(f) + " comes before its parent or is in another piece");
      continue;
    }
    const int k = shared_edge(topo, f, p);
    if (k < 0) {
      problem(c, per_kind, 5, "face " + std::to_string(f) + " shares no edge with its parent in 3D");
      continue;
    }
    const int kp = topo.neighbor_edge[f][k];
    const auto& puv = net.corners[p];
    const double len = std::max((uv[(k + 1) % 3] - uv[k]).norm(), 1e-300);
    const double d = std::max((uv[k] - puv[(kp + 1) % 3]).norm(), (uv[(k + 1) % 3] - puv[kp]).norm());
    if (!(d <= options.length_tolerance * len))
      problem(c, per_kind, 5, "face " + std::to_string(f) + " does not share its hinge with its parent in 2D");
  }
  if (options.count_overlaps) {
    c.overlaps = count_overlaps_brute_force(net.corners, piece);
    if (c.overlaps != net.overlaps)
      problem(c, per_kind, 6,
              "net says " + std::to_string(net.overlaps) + " overlaps, brute force counts " + std::to_string(c.overlaps));
  }
  return c;
}

}  // namespace flowfold
