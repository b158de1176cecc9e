// Angle-equalizing flow on a surface (Zhou & Shimada 2000, extended to 3D in paper §4.1). For every interior
// vertex c and neighbour p, the edge p→c is rotated about the axis through p along c's normal until it bisects
// the two angles at p beside it, scaled by t; c moves to the mean of these candidates. Rotating about c's own
// normal moves c in its tangent plane, so the shape is kept while the triangles' angles even out. A vertex
// stays within a displacement budget of its input position (FlowOptions::aef_displacement_budget): on a
// stretched mesh the angles even out only by sliding vertices far along the stretch, and across a concave crease
// a slid vertex cuts a chord; the budget bounds both, and equalising stops where a vertex reaches it.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "flow/flow_common.h"
#include "mesh/topology.h"

namespace flowfold::flow_detail {
namespace {

double signed_angle(const Vec3& from, const Vec3& to, const Vec3& axis) {
  return std::atan2(axis.dot(from.cross(to)), from.dot(to));
}

class AefFlow final : public Flow {
 public:
  AefFlow(const Mesh& mesh, const FlowOptions& options)
      : faces_(mesh.faces), topo_(build_topology(mesh.num_vertices(), mesh.faces)),
        vertex_faces_(static_cast<std::size_t>(mesh.num_vertices())), input_(mesh.positions),
        budget_(options.aef_displacement_budget > 0.0
                    ? options.aef_displacement_budget * bounding_box(mesh.positions).diagonal()
                    : 0.0) {
    boundary_ = boundary_vertices(mesh.num_vertices(), faces_);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      for (int v : faces_[f]) vertex_faces_[v].push_back(static_cast<int>(f));
    }
  }
  FlowKind kind() const override { return FlowKind::kAef; }
  double t_min() const override { return 1.0 / 64.0; }
  double t_max() const override { return 1.0; }
  double energy(const std::vector<Vec3>& positions) const override {
    double sum = 0.0;
    for (const auto& corner : corner_angles(positions, faces_)) {
      for (double a : corner) sum += (a - std::numbers::pi / 3.0) * (a - std::numbers::pi / 3.0);
    }
    return sum;
  }

  std::vector<Vec3> step(const std::vector<Vec3>& positions, double t) override {
    require_step_size(kind(), t, t_max());
    const std::vector<Vec3> normal = vertex_normals(positions, faces_, NormalWeight::kArea);
    std::vector<Vec3> sum(positions.size(), Vec3::Zero());
    std::vector<int> count(positions.size(), 0);
    for (const Edge& edge : topo_.edges) {
      if (edge.sides.size() != 2) continue;
      // The third corners of the two faces on either side of the edge.
      const int q1 = faces_[edge.sides[0][0]][(edge.sides[0][1] + 2) % 3];
      const int q2 = faces_[edge.sides[1][0]][(edge.sides[1][1] + 2) % 3];
      for (int end = 0; end < 2; ++end) {
        const int c = end == 0 ? edge.v0 : edge.v1, p = end == 0 ? edge.v1 : edge.v0;
        if (boundary_[c]) continue;
        const Vec3& n = normal[c];
        const Vec3 u = positions[c] - positions[p];
        const double a1 = signed_angle(u, positions[q1] - positions[p], n);
        const double a2 = signed_angle(u, positions[q2] - positions[p], n);
        // Equal angles on both sides: turn u onto the bisector. Skip folded configurations (same side).
        double theta = 0.0;
        if (a1 * a2 < 0.0) theta = 0.5 * (a1 + a2);
        sum[c] += positions[p] + Eigen::AngleAxisd(t * theta, n) * u;
        ++count[c];
      }
    }
    std::vector<Vec3> next = positions;
    for (std::size_t v = 0; v < positions.size(); ++v) {
      if (count[v] > 0 && normal[v].norm() > 0.0) next[v] = keep_in_budget(v, sum[v] / count[v]);
    }
    keep_rings_valid(positions, next);
    // The whole step is shortened while it raises the energy (near the bisection rule's fixed point, which is not
    // the energy's minimum, it overshoots): halving, then no move.
    const double e0 = energy(positions);
    for (int halving = 0; halving < 8 && energy(next) > e0; ++halving) {
      for (std::size_t v = 0; v < next.size(); ++v) next[v] = 0.5 * (next[v] + positions[v]);
      keep_rings_valid(positions, next);
    }
    if (energy(next) > e0) next = positions;
    return next;
  }

 private:
  // The candidate pulled back onto the ball of radius budget_ about the vertex's input position. The ball is
  // convex and the current position is inside it, so the halvings below (points between the two) stay inside.
  Vec3 keep_in_budget(std::size_t v, const Vec3& candidate) const {
    const Vec3 offset = candidate - input_[v];
    const double length = offset.norm();
    if (budget_ <= 0.0 || length <= budget_) return candidate;
    return input_[v] + offset * (budget_ / length);
  }

  // Angle equalising is a smoothing of the triangles, so a vertex move that worsens its worst incident triangle
  // or turns one over is not the flow's intent: Zhou & Shimada's candidate mean can fall outside a non-convex
  // ring (the cactus's stretched arms) and fold it. Such moves are halved, then taken back, the acceptance rule
  // of "smart" smoothing (Freitag 1997): a vertex moves only if, with every neighbour at its new place, no
  // triangle of its ring turns over and the ring's smallest quality does not fall. Changing a move changes the
  // neighbours' rings, so the faces around it are measured again and their vertices checked again, until stable.
  void keep_rings_valid(const std::vector<Vec3>& before, std::vector<Vec3>& next) const {
    const std::size_t nf = faces_.size(), nv = before.size();
    std::vector<double> q_before(nf), q_after(nf);
    std::vector<Vec3> n_before(nf);
    std::vector<char> turned(nf, 0);
    auto measure = [&](std::size_t f) {
      q_after[f] = triangle_quality_of(next, faces_[f]);
      turned[f] = face_area_vector(next, faces_[f]).dot(n_before[f]) <= 0.0;
    };
    std::vector<double> ring_before(nv, 1.0);
    for (std::size_t f = 0; f < nf; ++f) {
      q_before[f] = triangle_quality_of(before, faces_[f]);
      n_before[f] = face_area_vector(before, faces_[f]);
      for (int v : faces_[f]) ring_before[v] = std::min(ring_before[v], q_before[f]);
      measure(f);
    }
    constexpr int kHalvings = 4;
    std::vector<int> halvings(nv, 0);
    std::vector<int> check;  // vertices whose ring changed
    for (std::size_t v = 0; v < nv; ++v) {
      if (next[v] != before[v]) check.push_back(static_cast<int>(v));
    }
    std::vector<char> face_dirty(nf, 0), vertex_queued(nv, 0);
    while (!check.empty()) {
      std::vector<int> dirty_faces;
      for (int v : check) {
        if (next[v] == before[v]) continue;
        double ring = 1.0;
        bool folded = false;
        for (int f : vertex_faces_[v]) {
          ring = std::min(ring, q_after[f]);
          folded = folded || turned[f];
        }
        if (!folded && ring >= ring_before[v]) continue;
        // Half the move; after a few halvings, none.
        next[v] = ++halvings[v] > kHalvings ? before[v] : Vec3(0.5 * (next[v] + before[v]));
        for (int f : vertex_faces_[v]) {
          if (!face_dirty[f]) dirty_faces.push_back(f);
          face_dirty[f] = 1;
        }
      }
      std::vector<int> again;
      for (int f : dirty_faces) {
        face_dirty[f] = 0;
        measure(static_cast<std::size_t>(f));
        for (int v : faces_[f]) {
          if (!vertex_queued[v]) again.push_back(v);
          vertex_queued[v] = 1;
        }
      }
      for (int v : again) vertex_queued[v] = 0;
      std::sort(again.begin(), again.end());  // a fixed order: deterministic
      check = std::move(again);
    }
  }

  static double triangle_quality_of(const std::vector<Vec3>& x, const Triangle& t) {
    const Vec3 &a = x[t[0]], &b = x[t[1]], &c = x[t[2]];
    const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    return sum > 0.0 ? 2.0 * std::sqrt(3.0) * (b - a).cross(c - a).norm() / sum : 0.0;
  }

  std::vector<Triangle> faces_;
  Topology topo_;
  std::vector<std::vector<int>> vertex_faces_;  // #V: the faces around each vertex
  std::vector<bool> boundary_;
  std::vector<Vec3> input_;  // #V: the input positions the budget is measured from
  double budget_;            // model units; 0: no bound
};

}  // namespace

std::unique_ptr<Flow> make_aef(const Mesh& mesh, const FlowOptions& options) {
  return std::make_unique<AefFlow>(mesh, options);
}

}  // namespace flowfold::flow_detail
