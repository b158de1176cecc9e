#include "approx/approximate.h"

#include <algorithm>

#include "approx/hausdorff.h"
#include "approx/prim_tree.h"
#include "core/clock.h"
#include "core/work_clock.h"
#include "unfold/tabu.h"

namespace flowfold {

ApproximateResult unfold_by_approximation(const Mesh& mesh, const Topology& topo, const ApproximateOptions& options) {
  const auto t0 = Clock::now();
  const double w0 = WorkClock::now();  // the budget is counted work (core/work_clock.h)
  const bool timed = options.time_limit > 0.0;
  auto remaining = [&] { return timed ? options.time_limit - work_seconds_since(w0) : 0.0; };
  const std::string flow_label = flow_name(options.flow);

  ApproximateResult result;
  std::unique_ptr<Flow> flow = make_flow(options.flow, mesh, options.flow_options);

  // 1. Forward: every step is kept.
  ScheduleOptions schedule = options.schedule;
  if (options.progress && !schedule.progress) schedule.progress = options.progress;
  const ScheduleResult forward = run_schedule(*flow, mesh.positions, mesh.faces, schedule);
  const FlowHistory& history = forward.history;
  result.steps = history.steps();
  result.stop = schedule_stop_name(forward.stop);
  if (!forward.detail.empty()) result.stop += ": " + forward.detail;

  // Tabu on the shape of step k, started from `start_parent`, within `budget` seconds.
  Mesh shape = mesh;
  auto solve_step = [&](int k, const std::vector<int>& start_parent, double budget) {
    shape.positions = history.positions[k];
    TabuOptions tabu = fast_tabu_options();
    tabu.seed = options.seed + static_cast<std::uint64_t>(k);
    tabu.start_parent = start_parent;
    tabu.time_limit = budget;
    tabu.max_iterations = options.step_max_iterations;
    if (options.progress) {
      tabu.progress = [&, k](const std::string&, double, const std::string& detail) {
        options.progress(flow_label + " reverse", result.steps > 0 ? 1.0 - double(k) / result.steps : 1.0,
                         "step " + std::to_string(k) + "/" + std::to_string(result.steps) + ", " + detail);
      };
    }
    TabuResult r = tabu_unfold(shape, topo, tabu);
    result.iterations += r.iterations;
    return r;
  };
  auto step_budget = [&](int steps_left) {
    if (options.step_time_limit > 0.0) return timed ? std::min(options.step_time_limit, std::max(0.0, remaining())) : options.step_time_limit;
    if (!timed) return 0.0;
    // An even share of what is left, but never less than a sliver so a step can still succeed.
    return std::max(0.05, remaining() / std::max(1, steps_left));
  };

  // 2. The final shape, from the weighted Prim tree (faces that changed most near the leaves). It gets a
  // larger share of the budget than a reverse step: the walk back cannot start without it. Should the Prim
  // start not untangle in its share, our greedy overlap-avoiding start tree gets the same share again.
  const int n = result.steps;
  const std::vector<double> weights = area_change_weights(mesh.positions, history.positions[n], mesh.faces);
  auto first_budget = [&] {
    if (options.step_time_limit > 0.0) return step_budget(1);
    return timed ? std::max(0.05, 0.3 * remaining()) : 0.0;
  };
  TabuResult current = solve_step(n, weighted_prim_tree(topo, weights), first_budget());
  if (!current.overlap_free) current = solve_step(n, {}, first_budget());
  if (!current.overlap_free) {
    result.note = "no overlap-free net of the flowed shape (" + std::to_string(current.overlaps) + " overlaps left)";
    result.seconds = seconds_since(t0);
    return result;
  }
  result.found = true;
  int best_step = n;
  Net best = std::move(current.net);

  // 3. Reverse: walk back to the input, each step from the previous step's net.
  for (int k = n - 1; k >= 0; --k) {
    if (timed && remaining() <= 0.0) {
      result.note = "time limit reached in the reverse walk at step " + std::to_string(k);
      break;
    }
    TabuResult r = solve_step(k, best.parent, step_budget(k + 1));
    result.accumulated_overlaps += r.initial_overlaps;
    if (!r.overlap_free) {
      result.note = "step " + std::to_string(k) + " could not be made overlap-free (" + std::to_string(r.overlaps) +
                    " overlaps left)";
      break;
    }
    best_step = k;
    best = std::move(r.net);
  }

  // 4. The result: the shape actually unfolded and how far it is from the input.
  result.step = best_step;
  result.approximated = best_step > 0;
  result.net = std::move(best);
  result.net.positions = history.positions[best_step];
  result.net.method = flow_label;
  result.net.approximated = result.approximated;
  result.hausdorff = result.approximated
                         ? relative_hausdorff(mesh.positions, mesh.faces, result.net.positions, mesh.faces)
                         : 0.0;
  result.seconds = seconds_since(t0);
  return result;
}

}  // namespace flowfold
