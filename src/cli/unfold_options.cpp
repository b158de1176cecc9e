#include "cli/unfold_options.h"

#include <cmath>

#include "core/error.h"

namespace flowfold::cli {

void add_unfold_options(CLI::App* cmd, UnfoldCliOptions& o) {
  cmd->add_option("--method", o.method,
                  "auto (Tabu, then approximations, then segmentation), tabu, tabu-plain (the paper's Tabu), "
                  "or one flow's approximation pipeline: ccf0, ccf1, ccf2, cmcf, iif, enaf, aef")
      ->capture_default_str();
  cmd->add_flag("--exact", o.exact, "Never approximate the model: when Tabu fails, cut the net into pieces");
  cmd->add_option("--seed", o.seed, "Random seed: same input, options and seed give the same net")
      ->capture_default_str();
  cmd->add_option("--time-limit", o.time_limit, "Seconds of Tabu on the model before giving up, counted as work, not on the wall clock, so any "
                  "machine gives the same output (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--max-iterations", o.max_iterations,
                  "Tabu iterations before giving up (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--approx-time-limit", o.approx_time_limit,
                  "Seconds of Tabu work for the approximation routes together, counted as --time-limit (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--step-iterations", o.step_max_iterations,
                  "Tabu iterations per step of the way back through a flow (0 = no limit)")
      ->capture_default_str();
  cmd->add_option("--start", o.start, "Start tree: greedy (default), steepest (Steepest Edge) or bfs")
      ->capture_default_str();
  cmd->add_option("--flat-faces", o.flat_faces,
                  "keep: no cut inside a flat face of the model unless no net allows it; cut: every triangle free")
      ->capture_default_str();
  cmd->add_option("--flat-tolerance", o.flat_tolerance,
                  "Degrees: triangles within this angle of one plane form one flat face")
      ->capture_default_str();
  cmd->add_flag("!--no-polish", o.polish_seams, "Skip seam polishing (moving cuts onto sharp edges after Tabu)");
  cmd->add_flag("--simplify-to-unfold", o.simplify_to_unfold,
                "When the net comes out in pieces, simplify the shape (within 2 % of its diagonal) until one piece unfolds");
}

UnfoldPolicyOptions to_policy_options(const UnfoldCliOptions& o) {
  UnfoldPolicyOptions p;
  p.method = o.method;
  p.tabu = fast_tabu_options();
  if (o.method == "tabu-plain") {
    p.method = "tabu";
    p.tabu = TabuOptions{};
  } else if (std::find(unfold_methods().begin(), unfold_methods().end(), o.method) == unfold_methods().end()) {
    throw UsageError("unknown --method '" + o.method + "' (auto, tabu, tabu-plain, ccf0, ccf1, ccf2, cmcf, iif, enaf, aef)");
  }
  if (o.start == "greedy")
    p.tabu.start = StartTree::kGreedy;
  else if (o.start == "steepest")
    p.tabu.start = StartTree::kSteepestEdge;
  else if (o.start == "bfs")
    p.tabu.start = StartTree::kBreadthFirst;
  else
    throw UsageError("unknown --start '" + o.start + "' (greedy, steepest, bfs)");
  if (!std::isfinite(o.time_limit) || o.time_limit < 0) throw UsageError("--time-limit must be >= 0 seconds");
  if (!std::isfinite(o.approx_time_limit) || o.approx_time_limit < 0)
    throw UsageError("--approx-time-limit must be >= 0 seconds");
  if (o.max_iterations < 0) throw UsageError("--max-iterations must be >= 0");
  if (o.step_max_iterations < 0) throw UsageError("--step-iterations must be >= 0");
  if (o.time_limit == 0 && o.max_iterations == 0)
    throw UsageError("no budget: give --time-limit or --max-iterations a positive value");
  if (o.exact && o.method != "auto" && o.method != "tabu" && o.method != "tabu-plain")
    throw UsageError("--exact forbids approximation, so it cannot go with --method " + o.method);
  if (o.exact && o.simplify_to_unfold) throw UsageError("--exact forbids approximation, so it cannot go with --simplify-to-unfold");
  if (o.flat_faces != "keep" && o.flat_faces != "cut")
    throw UsageError("unknown --flat-faces '" + o.flat_faces + "' (keep, cut)");
  p.keep_flat_faces = o.flat_faces == "keep";
  if (!std::isfinite(o.flat_tolerance) || o.flat_tolerance < 0 || o.flat_tolerance > 10)
    throw UsageError("--flat-tolerance must be between 0 and 10 degrees");
  p.flat.angle_deg = o.flat_tolerance;
  p.polish_seams = o.polish_seams;
  p.exact = o.exact;
  p.tabu.seed = o.seed;
  p.tabu.time_limit = o.time_limit;
  p.tabu.max_iterations = o.max_iterations;
  p.approx_time_limit = o.approx_time_limit;
  p.step_max_iterations = o.step_max_iterations;
  return p;
}

}  // namespace flowfold::cli
