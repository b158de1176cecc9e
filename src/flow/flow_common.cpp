#include "flow/flow_common.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace flowfold::flow_detail {

Placement placement_of(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces) {
  Placement p;
  for (const Triangle& t : faces) {
    const double a = face_area(positions, t);
    p.area += a;
    p.centroid += a * (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
  }
  if (p.area > 0.0) p.centroid /= p.area;
  return p;
}

std::vector<Vec3> placed_like(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces,
                              const Placement& target) {
  const Placement now = placement_of(positions, faces);
  if (!(now.area > 0.0) || !std::isfinite(now.area) || !(target.area > 0.0)) return positions;
  const double s = std::sqrt(target.area / now.area);
  std::vector<Vec3> out(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) out[i] = (positions[i] - now.centroid) * s + target.centroid;
  return out;
}

std::vector<Vec3> normalized(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces) {
  return placed_like(positions, faces, Placement{Vec3::Zero(), 1.0});
}

void SymmetricSolver::factorize(const SparseMatrix& A) {
  // The symbolic analysis depends on the pattern only; redo it if the pattern (size, count) changed.
  if (!analyzed_ || A.rows() != rows_ || A.nonZeros() != nonzeros_) {
    ldlt_.analyzePattern(A);
    analyzed_ = true;
    rows_ = A.rows();
    nonzeros_ = A.nonZeros();
  }
  ldlt_.factorize(A);
  if (ldlt_.info() != Eigen::Success) throw SolverError("sparse LDLT factorisation failed");
}

Eigen::MatrixXd SymmetricSolver::solve(const Eigen::MatrixXd& b) const {
  Eigen::MatrixXd x = ldlt_.solve(b);
  if (ldlt_.info() != Eigen::Success) throw SolverError("sparse LDLT solve failed");
  return x;
}

void require_step_size(FlowKind kind, double t, double t_max) {
  if (t > 0.0 && t <= t_max * (1.0 + 1e-12)) return;
  throw UsageError(std::string(flow_name(kind)) + ": step size " + std::to_string(t) + " outside (0, " +
                   std::to_string(t_max) + "], the flow's stable range (paper §4.2)");
}

Eigen::MatrixXd to_matrix(const std::vector<Vec3>& positions) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(positions.size()), 3);
  for (std::size_t i = 0; i < positions.size(); ++i) X.row(static_cast<Eigen::Index>(i)) = positions[i].transpose();
  return X;
}

std::vector<Vec3> to_positions(const Eigen::MatrixXd& X) {
  std::vector<Vec3> p(static_cast<std::size_t>(X.rows()));
  for (Eigen::Index i = 0; i < X.rows(); ++i) p[static_cast<std::size_t>(i)] = X.row(i).transpose();
  return p;
}

}  // namespace flowfold::flow_detail
