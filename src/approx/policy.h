#pragma once
// What `flowfold unfold --method ...` does for a user: pick the route that gives a buildable result.
//   tabu       Tabu Unfolding of the input only (may leave overlaps; with `exact`, segmented instead).
//   ccf0..aef  the approximation pipeline with that flow only (no net when it fails: the evaluation needs
//              to see the failure).
//   auto       Tabu on the input; if it fails in its budget, the approximation pipeline with CCF2 (the
//              paper's recommendation), then the other flows while the approximation budget lasts, keeping
//              the closest approximation. With `exact`, or when every route fails: segmentation into
//              overlap-free pieces, so the user always gets something to build.
#include <cstdint>
#include <string>
#include <vector>

#include "core/progress.h"
#include "mesh/topology.h"
#include "unfold/flat_regions.h"
#include "unfold/net.h"
#include "unfold/seam_polish.h"
#include "unfold/tabu.h"

namespace flowfold {

struct UnfoldPolicyOptions {
  std::string method = "auto";       ///< auto, tabu, ccf0, ccf1, ccf2, cmcf, iif, enaf, aef
  bool exact = false;                ///< never approximate; segment when Tabu fails
  /// The Tabu run on the input: seed, budget (time_limit, max_iterations), start tree, our additions.
  /// Its seed also seeds the approximation routes.
  TabuOptions tabu = fast_tabu_options();
  double approx_time_limit = 60.0;   ///< seconds for all approximation attempts together (<= 0: no limit)
  long step_max_iterations = 0;      ///< Tabu iterations per reverse step (0: none; set for reproducible runs)
  /// Whatever the time budget, a flow step's Tabu on a piece of n faces stops after this × n iterations (0: no
  /// cap; with step_max_iterations the smaller wins). Tabu's stall rule gives up after stall_factor · n
  /// iterations without a gain, but only after stall_min_work: on a piece of a few faces whose
  /// overlaps are forced (a fan whose angles add up to more than 2π) that floor, when it was 2 s of wall
  /// clock, was millions of iterations per step. Pieces of thousands of faces never reach the cap within their time share.
  long step_iterations_per_face = 1000;
  /// Keep the model's flat faces whole (unfold/flat_regions.h): Tabu never cuts inside one, and only a piece that
  /// has no such net within the budget is unfolded again with its flat faces free (the notes say so).
  bool keep_flat_faces = true;
  FlatRegionOptions flat;
  /// After Tabu, move seams of its overlap-free pieces onto sharp edges and shorten them (unfold/seam_polish.h).
  bool polish_seams = true;
  /// What polishing charges for a cut ending at a smooth vertex, a slit no glue tab fits (SeamPolishOptions::end_cost).
  double cut_end_cost = SeamPolishOptions{}.end_cost;
  /// What polishing charges for a cut edge too short for a glue tab (SeamPolishOptions::short_cut_cost).
  double short_cut_cost = SeamPolishOptions{}.short_cut_cost;
  ProgressCallback progress;
};

/// The methods accepted by UnfoldPolicyOptions::method.
const std::vector<std::string>& unfold_methods();

/// How one piece of Tabu's net was finished (auto, tabu and --exact routes), for the summary.
struct PieceOutcome {
  int faces = 0;
  std::string route = "tabu";  ///< "tabu" (as Tabu left it), a flow name, or "segmentation"
  bool overlap_free = true;    ///< false only for a piece the tabu route left with overlaps
  bool approximated = false;   ///< the flow unfolded an approximation of the piece
  double hausdorff = 0.0;      ///< that approximation's relative Hausdorff distance to the piece (its diagonal)
  int segments = 0;            ///< pieces segmentation cut it into (route "segmentation")
};

struct UnfoldOutcome {
  Net net;                           ///< net.method names the route: "tabu", a flow name, or "segmentation"
  bool overlap_free = false;         ///< every piece of `net` is overlap-free
  bool approximated = false;         ///< `net.positions` is an approximation of the input
  std::string flow;                  ///< the approximating flow, when approximated
  int step = 0, steps = 0;           ///< the flow step unfolded and the flow's step count
  double hausdorff = 0.0;            ///< relative Hausdorff distance of the unfolded shape to the input
  long iterations = 0;
  long accumulated_overlaps = 0;     ///< overlaps resolved in the reverse walk (approximation routes)
  double seconds = 0.0;
  std::vector<std::string> notes;    ///< what was tried and why it was skipped or failed (per piece), for --verbose
  std::vector<PieceOutcome> pieces;  ///< one per piece of Tabu's net, in its order; empty for a single-flow method
  int flat_faces_cut = 0;            ///< pieces Tabu unfolded only once their flat faces were free to be cut
  SeamPolishResult polish;           ///< what seam polishing did (auto and tabu routes)
};

/// Unfolds `mesh` (validated; topo = build_topology of it) by the chosen route.
/// \throw UsageError for an unknown method; TopologyError when an explicitly chosen flow cannot run.
UnfoldOutcome unfold_mesh(const Mesh& mesh, const Topology& topo, const UnfoldPolicyOptions& options);

}  // namespace flowfold
