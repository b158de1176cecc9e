// `flowfold transform IN --flow ccf2 [--steps N] [--out-dir DIR | --out OUT.obj]`: runs one surface flow with
// the doubling schedule and writes the final shape (--out) or every recorded step (--out-dir, step_000.obj is
// the input). Prints one line per step: t, energy, min/max triangle area ratio vs the input, max
// quasi-conformal distortion vs the input, sphericity (the relative spread of the vertex distances to the
// centroid: below 0.05 is a near-sphere). See docs/cli.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/output_paths.h"
#include "flow/flow.h"
#include "flow/schedule.h"
#include "flow/shape_measures.h"
#include "mesh/obj_writer.h"
#include "mesh/operators.h"
#include "mesh/validate.h"

namespace flowfold::cli {
namespace {

struct TransformArgs {
  std::string path;
  std::string flow = "ccf2";
  int steps = ScheduleOptions{}.max_steps;
  double tolerance = ScheduleOptions{}.energy_tolerance;
  double t_min = 0.0, t_max = 0.0;
  std::string out_dir, out;
};

struct StepStats {
  double area_min = 1.0, area_max = 1.0, qc_max = 1.0;
};

StepStats step_stats(const std::vector<Vec3>& input, const std::vector<Vec3>& now, const std::vector<Triangle>& faces) {
  StepStats s;
  bool first = true;
  for (const Triangle& t : faces) {
    const double a0 = face_area(input, t);
    if (!(a0 > 0.0)) continue;
    const double r = face_area(now, t) / a0;
    s.area_min = first ? r : std::min(s.area_min, r);
    s.area_max = first ? r : std::max(s.area_max, r);
    first = false;
    const double q = quasi_conformal_distortion(input[t[0]], input[t[1]], input[t[2]], now[t[0]], now[t[1]], now[t[2]]);
    s.qc_max = std::max(s.qc_max, q);
  }
  return s;
}

std::string step_file(const std::string& dir, int n) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%03d.obj", n);
  return (std::filesystem::path(dir) / name).string();
}

int run_transform(const TransformArgs& args, const GlobalOptions& global) {
  const std::optional<FlowKind> kind = flow_from_name(args.flow);
  if (!kind) {
    throw UsageError("unknown flow '" + args.flow + "' (choose ccf0, ccf1, ccf2, cmcf, iif, enaf or aef)");
  }
  if (args.steps < 1 || args.steps > 100000) throw UsageError("--steps must be between 1 and 100000");
  if (!(args.tolerance >= 0.0) || !std::isfinite(args.tolerance)) throw UsageError("--tolerance must be >= 0");
  if (!(args.t_min >= 0.0) || !(args.t_max >= 0.0) || !std::isfinite(args.t_min) || !std::isfinite(args.t_max)) {
    throw UsageError("--t-min and --t-max must be positive numbers");
  }
  check_outputs({args.path}, {{"--out", args.out}});
  LoadOptions load;
  load.limits = global.limits;
  Mesh mesh = load_valid_mesh(args.path, load);
  if (mesh.source_path.empty()) mesh.source_path = args.path;
  std::unique_ptr<Flow> flow = make_flow(*kind, mesh);
  if (args.t_max > flow->t_max() * (1.0 + 1e-12)) {
    throw UsageError("--t-max " + std::to_string(args.t_max) + " is above " + args.flow + "'s limit " +
                     std::to_string(flow->t_max()));
  }
  if (!args.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.out_dir, ec);
    if (ec || !std::filesystem::is_directory(args.out_dir)) {
      throw OutputError(args.out_dir, "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()));
    }
  }

  ScheduleOptions options;
  options.max_steps = args.steps;
  options.energy_tolerance = args.tolerance;
  options.t_min = args.t_min;
  options.t_max = args.t_max;
  const bool show_progress = !global.quiet && isatty(fileno(stderr));
  if (show_progress) {
    options.progress = [](const std::string& stage, double fraction, const std::string& detail) {
      std::fprintf(stderr, "\r%s %3.0f%% %s   ", stage.c_str(), 100.0 * fraction, detail.c_str());
    };
  }
  const ScheduleResult result = run_schedule(*flow, mesh.positions, mesh.faces, options);
  if (show_progress) std::fprintf(stderr, "\r%*s\r", 60, "");
  const FlowHistory& h = result.history;

  std::printf("# %s on %s: %d faces, t_min %.6g, t_max %.6g\n", args.flow.c_str(), args.path.c_str(),
              mesh.num_faces(), args.t_min > 0 ? args.t_min : flow->t_min(),
              args.t_max > 0 ? args.t_max : flow->t_max());
  std::printf("%-5s %-12s %-14s %-12s %-12s %-12s %-10s\n", "step", "t", "energy", "area_min", "area_max", "qc_max",
              "sphericity");
  for (int n = 0; n <= h.steps(); ++n) {
    const StepStats s = step_stats(mesh.positions, h.positions[n], mesh.faces);
    std::printf("%-5d %-12.6g %-14.8g %-12.6g %-12.6g %-12.6g %-10.4g\n", n, n == 0 ? 0.0 : h.step_size[n - 1],
                h.energy[n], s.area_min, s.area_max, s.qc_max, sphericity(h.positions[n], mesh.faces));
  }
  std::printf("# stopped: %s%s%s\n", schedule_stop_name(result.stop), result.detail.empty() ? "" : ": ",
              result.detail.c_str());

  const std::string comment = "flowfold transform --flow " + args.flow;
  if (!args.out_dir.empty()) {
    for (int n = 0; n <= h.steps(); ++n) {
      write_obj(step_file(args.out_dir, n), mesh, h.positions[n],
                comment + " step " + std::to_string(n) + (n == 0 ? " (input)" : ""));
    }
  }
  if (!args.out.empty()) write_obj(args.out, mesh, h.positions.back(), comment + " final");
  std::fflush(stdout);
  return kExitOk;
}

std::function<int()> setup_transform(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<TransformArgs>();
  CLI::App* cmd = app.add_subcommand("transform", "Run a surface flow on a model and write its steps as OBJ");
  cmd->add_option("IN", args->path, "Model: glTF/GLB, OBJ, STL, PLY or OFF")->required();
  cmd->add_option("--flow", args->flow, "ccf0, ccf1, ccf2 (conformal curvature flows), cmcf, iif, enaf or aef")
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "Step budget")->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "Stop when the energy's relative change at t_max is below this")
      ->capture_default_str();
  cmd->add_option("--t-min", args->t_min, "First step size (default: the flow's own)");
  cmd->add_option("--t-max", args->t_max, "Largest step size (default and upper limit: the flow's own)");
  auto* dir = cmd->add_option("--out-dir", args->out_dir, "Write every step as DIR/step_000.obj, step_001.obj, ...");
  auto* out = cmd->add_option("--out", args->out, "Write the final shape as this OBJ file");
  dir->excludes(out);
  out->excludes(dir);
  return [args, &global]() { return run_transform(*args, global); };
}

const Registrar reg("transform", setup_transform);

}  // namespace
}  // namespace flowfold::cli
