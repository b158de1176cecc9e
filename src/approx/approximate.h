#pragma once
// The paper's approximation pipeline (§4.2–4.4): flow the mesh into an easier shape, keeping every step;
// unfold the final shape from a weighted Prim tree; walk back through the steps, re-running Tabu from the
// previous net at each; when a step cannot be made overlap-free, return the last overlap-free step's shape
// and net as an unfoldable approximation of the input, with its distance to the input.
#include <cstdint>
#include <string>

#include "core/progress.h"
#include "flow/flow.h"
#include "flow/schedule.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

struct ApproximateOptions {
  FlowKind flow = FlowKind::kCcf2;
  FlowOptions flow_options;
  ScheduleOptions schedule;
  std::uint64_t seed = 1;
  double time_limit = 60.0;       ///< seconds of Tabu work (core/work_clock.h) for the whole pipeline; <= 0: none
  double step_time_limit = 0.0;   ///< seconds of Tabu per reverse step; <= 0: an even share of what is left
  long step_max_iterations = 0;   ///< Tabu iterations per step (0: none)
  ProgressCallback progress;
};

struct ApproximateResult {
  bool found = false;            ///< an overlap-free one-piece-per-component net of some step was found
  bool approximated = false;     ///< found, but of an intermediate shape rather than the input
  int step = 0;                  ///< the step unfolded: 0 is the input, `steps` the flow's final shape
  int steps = 0;                 ///< steps the flow took
  double hausdorff = 0.0;        ///< relative symmetric Hausdorff distance of the unfolded shape to the input
  long accumulated_overlaps = 0; ///< overlaps Tabu had to resolve over the reverse walk (paper Fig. 13)
  long iterations = 0;           ///< Tabu iterations in all
  double seconds = 0.0;
  std::string stop;              ///< why the forward schedule stopped
  std::string note;              ///< why the pipeline failed or stopped early, for the summary
  Net net;                       ///< positions = the unfolded shape; method = the flow's name
};

/// Runs the pipeline on `mesh` (validated, consistently oriented; topo = build_topology of it).
/// \throw TopologyError when the flow cannot run on this surface (e.g. a genus-0-only flow on a torus).
ApproximateResult unfold_by_approximation(const Mesh& mesh, const Topology& topo, const ApproximateOptions& options);

}  // namespace flowfold
