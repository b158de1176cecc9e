// Flow benchmark (a program, not a timed test): per flow and shape, the steps and seconds the schedule takes to
// reach a near-sphere (sphericity below 0.05, flow/shape_measures.h), the sphericity it ends at, the worst
// triangle on the way (smallest quality and area ratio against the input, largest quasi-conformal distortion)
// and why it stopped. Seconds are the median of --runs runs (setup included). AEF, which keeps the shape,
// reports its largest vertex displacement relative to the diagonal instead of reaching the sphere.
// Usage: bench_flow [--quick] [--trace] [--flow NAME] [--shape blob|cactus|bumpy] [--faces N] [--steps BUDGET] [--runs N] [--tolerance T] [--aef-budget B]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "approx/hausdorff.h"
#include "flow/flow.h"
#include "flow/schedule.h"
#include "flow/shape_measures.h"
#include "mesh/generators_shapes.h"
#include "mesh/operators.h"

using namespace flowfold;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Mesh make_shape(const std::string& shape, int faces) {
  const int n = std::max(1, static_cast<int>(std::lround(std::sqrt(faces / 20.0))));
  if (shape == "cactus") return make_capsule_cactus(n);
  if (shape == "bumpy") {
    Mesh m = make_geodesic_sphere(n);
    for (Vec3& p : m.positions) p *= 1.0 + 0.2 * std::sin(3 * p.x()) * std::sin(3 * p.y()) * std::sin(3 * p.z());
    return m;
  }
  return make_bumpy_blob(faces);
}

struct Run {
  double seconds = 0.0;          // whole schedule, setup included
  double seconds_to_sphere = -1;  // to the first step below 0.05 (-1: never)
  int steps_to_sphere = -1;
  ScheduleResult result;
};

Run run_once(FlowKind kind, const Mesh& mesh, const ScheduleOptions& base, const FlowOptions& flow_options) {
  Run run;
  std::vector<double> at;  // seconds at each recorded step
  ScheduleOptions options = base;
  const auto t0 = std::chrono::steady_clock::now();
  options.progress = [&](const std::string&, double, const std::string&) { at.push_back(seconds_since(t0)); };
  auto flow = make_flow(kind, mesh, flow_options);
  run.result = run_schedule(*flow, mesh.positions, mesh.faces, options);
  run.seconds = seconds_since(t0);
  const FlowHistory& h = run.result.history;
  for (int n = 0; n <= h.steps(); ++n) {
    if (sphericity(h.positions[n], mesh.faces) < 0.05) {
      run.steps_to_sphere = n;
      run.seconds_to_sphere = n == 0 ? 0.0 : at[static_cast<std::size_t>(n - 1)];
      break;
    }
  }
  return run;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{2000, 20000};
  std::vector<std::string> shapes{"bumpy", "blob", "cactus"};
  std::string only;
  int runs = 3;
  bool trace = false;
  ScheduleOptions options;
  FlowOptions flow_options;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) sizes = {2000};
    if (!std::strcmp(argv[i], "--trace")) trace = true;
    if (!std::strcmp(argv[i], "--flow") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--shape") && i + 1 < argc) shapes = {argv[++i]};
    if (!std::strcmp(argv[i], "--faces") && i + 1 < argc) sizes = {std::atoi(argv[++i])};
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) options.max_steps = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    if (!std::strcmp(argv[i], "--tolerance") && i + 1 < argc) options.energy_tolerance = std::atof(argv[++i]);
    // AEF's displacement budget as a fraction of the diagonal (0: unbounded, the flow before the budget).
    if (!std::strcmp(argv[i], "--aef-budget") && i + 1 < argc) flow_options.aef_displacement_budget = std::atof(argv[++i]);
  }
  std::printf("%-6s %-7s %6s %6s %9s %9s %8s %10s %10s %8s %9s %s\n", "flow", "shape", "faces", "steps", "to_sphere",
              "sphere_s", "total_s", "sphericity", "min_qual", "min_area", "qc_max", "stop [aef: surface deviation, energy left]");
  for (const std::string& shape : shapes) {
    for (int target : sizes) {
      const Mesh mesh = make_shape(shape, target);
      for (FlowKind kind : all_flows()) {
        if (!only.empty() && only != flow_name(kind)) continue;
        std::vector<double> total, to_sphere;
        Run last;
        for (int r = 0; r < runs; ++r) {
          last = run_once(kind, mesh, options, flow_options);
          total.push_back(last.seconds);
          to_sphere.push_back(last.seconds_to_sphere);
        }
        const FlowHistory& h = last.result.history;
        if (trace) {
          if (!last.result.detail.empty()) std::printf("  stopped: %s\n", last.result.detail.c_str());
          // Per step: t, energy, sphericity, smallest area ratio against the input.
          for (int n = 0; n <= h.steps(); ++n) {
            const StepHealth health = step_health(mesh.positions, h.positions[n == 0 ? 0 : n - 1], h.positions[n], mesh.faces);
            std::printf("  step %2d t %.3e energy %.6g sphericity %.4f min_area %.2e min_qual %.2e displacement %.4f\n", n,
                        n == 0 ? 0.0 : h.step_size[n - 1], h.energy[n], sphericity(h.positions[n], mesh.faces),
                        health.min_area_ratio, health.min_quality_ratio,
                        relative_displacement(mesh.positions, h.positions[n]));
          }
        }
        double min_quality = 1.0, min_area = 1.0, qc_max = 1.0;
        for (int n = 1; n <= h.steps(); ++n) {
          const StepHealth health = step_health(mesh.positions, h.positions[n - 1], h.positions[n], mesh.faces);
          min_quality = std::min(min_quality, health.min_quality_ratio);
          min_area = std::min(min_area, health.min_area_ratio);
          for (double q : quasi_conformal_distortions(mesh.positions, h.positions[n], mesh.faces)) qc_max = std::max(qc_max, q);
        }
        const double final_measure = kind == FlowKind::kAef
                                         ? relative_displacement(mesh.positions, h.positions.back())
                                         : sphericity(h.positions.back(), mesh.faces);
        // AEF moves vertices along the surface as it evens the angles: how far the surface itself moved is the
        // Hausdorff distance between input and result over the input's diagonal (no alignment: same placement).
        std::string deviation;
        if (kind == FlowKind::kAef) {
          const double d = hausdorff_distance(mesh.positions, mesh.faces, h.positions.back(), mesh.faces) /
                           bounding_box(mesh.positions).diagonal();
          // How far the angles evened out: the angle energy left, over the input's.
          char buf[64];
          std::snprintf(buf, sizeof buf, " %.4f energy %.3f", d, h.energy.back() / h.energy.front());
          deviation = buf;
        }
        std::printf("%-6s %-7s %6d %6d %9d %9.3f %8.3f %10.4f %10.2e %8.1e %9.3g %s%s\n", flow_name(kind), shape.c_str(),
                    mesh.num_faces(), h.steps(), last.steps_to_sphere, median(to_sphere), median(total), final_measure,
                    min_quality, min_area, qc_max, schedule_stop_name(last.result.stop), deviation.c_str());
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
