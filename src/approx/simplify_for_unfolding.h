#pragma once
// The approximation route of "Mesh Simplification for Unfolding" (Bhargava et al. 2024, CGF): where one
// overlap-free piece of the exact shape is out of reach, change the shape where the net overlaps, by moving
// vertices there towards flatter positions and collapsing short edges there, until Tabu finds a single
// overlap-free piece. Works on any genus and on open surfaces (the flows of approximate.h need closed ones).
// The result is a different mesh (fewer faces), so it is returned with its net and its distance to the input.
#include <cstdint>
#include <string>

#include "core/progress.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

struct SimplifyForUnfoldingOptions {
  std::uint64_t seed = 1;
  /// The budgets are Tabu iterations and rounds, never seconds, so that the same input, options and seed give the
  /// same shape and net on any machine at any load. Tabu on the input: `first_max_iterations`, or when that is 0
  /// `first_iterations_per_face` × its faces; per round likewise (the rounds start from a tree with few overlaps).
  long first_max_iterations = 0;
  long round_max_iterations = 0;
  double first_iterations_per_face = 8.0;
  double round_iterations_per_face = 1.0;
  int max_rounds = 60;              ///< change-and-unfold rounds at most
  /// A safety net, not a budget: wall-clock seconds for the whole route (<= 0: none). When it ends a Tabu run or the
  /// rounds, the result depends on the machine's speed and load: `clock_stopped` and the note say so.
  double time_limit = 600.0;
  /// Relative Hausdorff distance (of the input's diagonal) no round may exceed: a change beyond it is tried again at
  /// half the strength (steps and collapses), three times at most, then the route stops. No vertex moves, and no
  /// edge longer is collapsed, by more than half of it in one round.
  double max_hausdorff = 0.02;
  int min_faces = 50;               ///< no collapse below this many faces
  double smooth_step = 0.1;         ///< fraction of the way to the neighbours' mean a displaced vertex moves
  double cone_step = 0.1;           ///< saddles there become cones of this height × their edges (local_edits.h)
  double collapse_fraction = 0.03;  ///< share of the candidate edges (around the overlaps) collapsed per round
  int hausdorff_samples = 20000;    ///< per surface (approx/hausdorff.h)
  ProgressCallback progress;        ///< stage "simplify", detail "round r: overlaps, faces"
};

struct SimplifyForUnfoldingResult {
  bool found = false;          ///< net is one overlap-free piece per component
  bool approximated = false;   ///< the shape was changed (false: the input unfolded as it is)
  int faces_before = 0, faces_after = 0;
  /// Symmetric Hausdorff distance of `mesh` to the input over the input's bounding-box diagonal (0 when unchanged);
  /// not box-aligned as the flows' distance is (the shape is not rescaled).
  double hausdorff = 0.0;
  int rounds = 0;              ///< change-and-unfold rounds made
  int overlaps = 0;            ///< overlaps left in `net` (0 when found)
  long iterations = 0;         ///< Tabu iterations in all
  double seconds = 0.0;
  /// The safety net (options.time_limit, counted work: core/work_clock.h) ended a Tabu run or the rounds.
  bool clock_stopped = false;
  std::string note;            ///< why it stopped without a net, or that the clock stopped it, for the summary
  /// The shape unfolded: the input's surviving faces (face_id, face_polygon, face_material and corner UVs kept: a
  /// moved vertex keeps its UV, a collapsed edge's faces take the kept vertex's) and vertices (moved ones at their
  /// new positions). When !found, the state with fewest overlaps seen.
  Mesh mesh;
  Net net;                     ///< a net of `mesh` (positions = mesh.positions); method "simplify"
};

/// Runs the route on `mesh` (validated, manifold, consistently oriented; any genus, open or closed).
SimplifyForUnfoldingResult simplify_for_unfolding(const Mesh& mesh, const SimplifyForUnfoldingOptions& options);

}  // namespace flowfold
