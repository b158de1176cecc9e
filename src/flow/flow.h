#pragma once
// The seven surface flows of the paper (§4.1) behind one interface. A flow is built once from the input mesh
// (it keeps what can be prefactored: cMCF's input stiffness L₀ and λ_max, ENAF's factored ARAP matrix, the
// symbolic analyses of every sparse LDLT) and then advances any vertex set of that mesh by a step size t.
// Positions are #V, connectivity is always the input's faces.
//   ccf0/1/2  conformal curvature flow (Crane, Pinkall, Schröder 2013), curvature filter k = 0, 1, 2  (ccf.cpp)
//   cmcf      (M_n − t L₀) V_{n+1} = M_n V_n (Kazhdan, Solomon, Ben-Chen 2012)                     (cmcf.cpp)
//   iif       V_{n+1} = V_n − L_n⁻¹ (t M_n N_n), L_n of the current shape                          (iif.cpp)
//   enaf      edge normal alignment by slerp, positions by an ARAP global solve                   (enaf.cpp)
//   aef       angle equalizing: edges turned about the vertex normal, per-vertex means, a move kept
//             only if its ring neither folds nor loses quality and the energy falls, every vertex
//             within a displacement budget of its input position                                  (aef.cpp)
//
// Scale: the rounding flows (CCF*, cMCF, IIF) solve their equations on a copy centred at the origin and scaled
// to unit area (IIF, whose step is not scale-free: to area 4π, a unit sphere's), then map the result back so
// every step keeps the input's total area and area-weighted centroid. ENAF and AEF work in model units.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

enum class FlowKind { kCcf0, kCcf1, kCcf2, kCmcf, kIif, kEnaf, kAef };

/// "ccf0", "ccf1", "ccf2", "cmcf", "iif", "enaf", "aef".
const char* flow_name(FlowKind kind);
/// The kind for a name above (case-sensitive), or nullopt.
std::optional<FlowKind> flow_from_name(const std::string& name);
/// Every kind, in the order above.
const std::vector<FlowKind>& all_flows();
/// cMCF and IIF are defined for closed genus-0 surfaces only; CCF needs a closed surface (any genus).
bool flow_needs_genus0(FlowKind kind);
bool flow_needs_closed(FlowKind kind);

struct FlowOptions {
  /// CCFk curvature filter strength σ in v ← v − (I + σ(−Δ)^k)⁻¹ v, for the unit-area surface; ≤ 0 picks
  /// the default (k = 1: 1/(24π), k = 2: 1/(24π)²), which halves the l = 2 spherical harmonic.
  double ccf_sigma = 0.0;
  /// CCF inverse power iterations for the smallest eigenvector of the Dirac-type operator.
  int ccf_power_iterations = 12;
  /// AEF keeps the shape (seed paper §4.1: it "aims to preserve the appearance of the mesh, while only changing
  /// the quality of its triangles"): no vertex ends farther than this fraction of the input's bounding-box
  /// diagonal from its input position. Every point of the flowed surface is then within it of the input surface
  /// (a point of a triangle is the same convex combination of corners that each moved at most that far). ≤ 0: no
  /// bound. Without it the 2 000-face blob's vertices slid 2.7 % and the cactus's surface moved 1.85 %.
  double aef_displacement_budget = 0.008;
};

/// A surface flow. Not thread-safe (it may cache a factorisation between steps).
class Flow {
 public:
  virtual ~Flow() = default;
  virtual FlowKind kind() const = 0;
  /// The step-size range the flow is meant for: t_min > 0 is the schedule's first step, t_max its cap
  /// (CCF, IIF: t < 1; cMCF: t < 1/(2 λ_max(−L₀)) on the unit-area input; ENAF, AEF: t ≤ 1).
  virtual double t_min() const = 0;
  virtual double t_max() const = 0;
  /// The flow's energy (CCF/cMCF/IIF: Willmore energy Σ H² A; ENAF: Σ angle deficit²; AEF: Σ over corners
  /// (θ − π/3)²). It falls overall, not at every step for every flow (cMCF's Willmore energy rises on some
  /// steps; CCF, IIF and AEF descend theirs); docs/approximation.md says which flow descends which.
  virtual double energy(const std::vector<Vec3>& positions) const = 0;
  /// One step of size t from `positions`, 0 < t ≤ t_max() (\throw UsageError otherwise). May return non-finite or degenerate positions on a hopeless
  /// input; the schedule checks every step. \throw SolverError when a factorisation fails.
  virtual std::vector<Vec3> step(const std::vector<Vec3>& positions, double t) = 0;
};

/// Builds a flow for `mesh` (its faces and, for flows that prefactor the input, its positions).
/// \throw TopologyError when the flow cannot run on this surface (open, not genus 0, no faces,
///        non-manifold edges), naming mesh.source_path.
std::unique_ptr<Flow> make_flow(FlowKind kind, const Mesh& mesh, const FlowOptions& options = {});

}  // namespace flowfold
