// Angle-equalizing flow on a surface (Zhou & Shimada 2000, extended to 3D in paper §4.1). For every interior
// vertex c and neighbour p, the edge p→c is rotated about the axis through p along c's normal until it bisects
// the two angles at p beside it, scaled by t; c moves to the mean of these candidates. Rotating about c's own
// normal moves c in its tangent plane, so the shape is kept while the triangles' angles even out.
#include <Eigen/Geometry>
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
  explicit AefFlow(const Mesh& mesh) : faces_(mesh.faces), topo_(build_topology(mesh.num_vertices(), mesh.faces)) {
    boundary_ = boundary_vertices(mesh.num_vertices(), faces_);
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
      if (count[v] > 0 && normal[v].norm() > 0.0) next[v] = sum[v] / count[v];
    }
    return next;
  }

 private:
  std::vector<Triangle> faces_;
  Topology topo_;
  std::vector<bool> boundary_;
};

}  // namespace

std::unique_ptr<Flow> make_aef(const Mesh& mesh, const FlowOptions&) { return std::make_unique<AefFlow>(mesh); }

}  // namespace flowfold::flow_detail
