#pragma once
// Internal helpers shared by the flow implementations (not part of the public interface).
#include <Eigen/SparseCholesky>
#include <memory>
#include <vector>

#include "flow/flow.h"
#include "mesh/operators.h"

namespace flowfold::flow_detail {

/// Area-weighted centroid and total area of a vertex set over `faces`.
struct Placement {
  Vec3 centroid = Vec3::Zero();
  double area = 0.0;
};
Placement placement_of(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces);

/// The positions moved to centroid 0 and scaled to unit area (unchanged when the area is 0).
std::vector<Vec3> normalized(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces);
/// The positions moved and scaled so their placement becomes `target` (unchanged when the area is 0).
std::vector<Vec3> placed_like(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces,
                              const Placement& target);

/// A sparse LDLT whose symbolic analysis is done once for a fixed pattern.
/// \throw SolverError when the numeric factorisation fails.
class SymmetricSolver {
 public:
  void factorize(const SparseMatrix& A);
  Eigen::MatrixXd solve(const Eigen::MatrixXd& b) const;

 private:
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
  bool analyzed_ = false;
  Eigen::Index rows_ = 0, nonzeros_ = 0;
};

/// The paper's §4.2 step bounds, enforced by every flow's step(): 0 < t ≤ t_max.
/// \throw UsageError naming the flow and its limit otherwise.
void require_step_size(FlowKind kind, double t, double t_max);

Eigen::MatrixXd to_matrix(const std::vector<Vec3>& positions);
std::vector<Vec3> to_positions(const Eigen::MatrixXd& X);

std::unique_ptr<Flow> make_ccf(int k, const Mesh& mesh, const FlowOptions& options);
std::unique_ptr<Flow> make_cmcf(const Mesh& mesh, const FlowOptions& options);
std::unique_ptr<Flow> make_iif(const Mesh& mesh, const FlowOptions& options);
std::unique_ptr<Flow> make_enaf(const Mesh& mesh, const FlowOptions& options);
std::unique_ptr<Flow> make_aef(const Mesh& mesh, const FlowOptions& options);

}  // namespace flowfold::flow_detail
