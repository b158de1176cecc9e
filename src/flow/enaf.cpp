// Edge normal alignment flow (paper §4.1). Per interior edge: the face-based edge normal (area-weighted mean of
// its two face normals) is rotated towards the vertex-based edge normal (mass-weighted mean of its two vertex
// normals) by slerp(I, R, t) — the local step. The positions are then recovered as-rigid-as-possibly
// (Sorkine & Alexa 2007) with those rotations fixed — the global step: each edge's cell is its two faces, and
//   min Σ_e Σ_{f ∋ e} Σ_{ab ∈ f} w_ab |(x_a − x_b) − R_e (p_a − p_b)|²
// is a Poisson problem with the (prefactored, clamped) cotan weights of the input.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "flow/flow_common.h"
#include "mesh/topology.h"

namespace flowfold::flow_detail {
namespace {

class EnafFlow final : public Flow {
 public:
  explicit EnafFlow(const Mesh& mesh) : faces_(mesh.faces), topo_(build_topology(mesh.num_vertices(), mesh.faces)) {
    boundary_ = boundary_vertices(mesh.num_vertices(), faces_);
    // Per-face half cotan weights of the input, clamped positive so the global matrix stays definite.
    const double floor = 1e-2;
    weight_.resize(faces_.size());
    std::vector<Eigen::Triplet<double>> triplets;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      const Triangle& t = faces_[f];
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        const Vec3& o = mesh.positions[t[(k + 2) % 3]];
        const Vec3 u = mesh.positions[a] - o, v = mesh.positions[b] - o;
        const double s = u.cross(v).norm();
        const double cot = s > 1e-300 ? u.dot(v) / s : 0.0;
        const double w = 0.5 * std::max(std::isfinite(cot) ? cot : 0.0, floor);
        weight_[f][k] = w;
        triplets.emplace_back(a, a, w);
        triplets.emplace_back(b, b, w);
        triplets.emplace_back(a, b, -w);
        triplets.emplace_back(b, a, -w);
      }
    }
    const int n = mesh.num_vertices();
    for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 1e-10);
    SparseMatrix K(n, n);
    K.setFromTriplets(triplets.begin(), triplets.end());
    solver_.factorize(K);
  }
  FlowKind kind() const override { return FlowKind::kEnaf; }
  double t_min() const override { return 1.0 / 64.0; }
  double t_max() const override { return 1.0; }
  double energy(const std::vector<Vec3>& positions) const override {
    const Eigen::VectorXd d = angle_deficits(positions, faces_, boundary_);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      if (!boundary_[static_cast<std::size_t>(i)]) sum += d[i] * d[i];
    }
    return sum;
  }

  std::vector<Vec3> step(const std::vector<Vec3>& positions, double t) override {
    require_step_size(kind(), t, t_max());
    const std::vector<Vec3> fn = face_normals(positions, faces_);
    const std::vector<double> fa = face_areas(positions, faces_);
    const std::vector<Vec3> vn = vertex_normals(positions, faces_, NormalWeight::kArea);
    const Eigen::VectorXd m = mass_diagonal(positions, faces_);
    // Local step: one rotation per edge.
    std::vector<Eigen::Matrix3d> rotation(topo_.edges.size(), Eigen::Matrix3d::Identity());
    for (std::size_t e = 0; e < topo_.edges.size(); ++e) {
      const Edge& edge = topo_.edges[e];
      if (edge.sides.size() != 2) continue;
      const int f1 = edge.sides[0][0], f2 = edge.sides[1][0];
      const Vec3 face_based = fa[f1] * fn[f1] + fa[f2] * fn[f2];
      const Vec3 vertex_based = m[edge.v0] * vn[edge.v0] + m[edge.v1] * vn[edge.v1];
      if (!(face_based.norm() > 0.0) || !(vertex_based.norm() > 0.0)) continue;
      const Eigen::Quaterniond full = Eigen::Quaterniond::FromTwoVectors(face_based, vertex_based);
      rotation[e] = Eigen::Quaterniond::Identity().slerp(t, full).toRotationMatrix();
    }
    // Global step. Each face lies in the cells of its three edges; the matrix counts each face edge three
    // times, so the right-hand side is divided by 3 to match the prefactored single-count matrix.
    const int n = static_cast<int>(positions.size());
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      const Triangle& t3 = faces_[f];
      Eigen::Matrix3d R_sum = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) R_sum += rotation[static_cast<std::size_t>(topo_.face_edge[f][k])];
      for (int k = 0; k < 3; ++k) {
        const int a = t3[k], b = t3[(k + 1) % 3];
        const Vec3 d = weight_[f][k] * (R_sum * (positions[a] - positions[b])) / 3.0;
        rhs.row(a) += d.transpose();
        rhs.row(b) -= d.transpose();
      }
    }
    const std::vector<Vec3> next = to_positions(solver_.solve(rhs));
    return placed_like(next, faces_, Placement{placement_of(positions, faces_).centroid,
                                              placement_of(next, faces_).area});
  }

 private:
  std::vector<Triangle> faces_;
  Topology topo_;
  std::vector<bool> boundary_;
  std::vector<std::array<double, 3>> weight_;
  SymmetricSolver solver_;
};

}  // namespace

std::unique_ptr<Flow> make_enaf(const Mesh& mesh, const FlowOptions&) { return std::make_unique<EnafFlow>(mesh); }

}  // namespace flowfold::flow_detail
