// Issue 22 item 2: the rounding flows carry genus-0 shapes of several kinds (bumps, an elongated blob, a cactus
// of capsules with long arms and concave creases) to a near-sphere within the default step budget, without a
// triangle folding over or collapsing, and the CCFs descend the Willmore energy at every step as Crane,
// Pinkall, Schröder 2013 build them to.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "flow/flow.h"
#include "flow/schedule.h"
#include "flow/shape_measures.h"
#include "mesh/generators_shapes.h"
#include "mesh/operators.h"
#include "flow_metrics.h"

using namespace flowfold;

namespace {

Mesh bumpy_geodesic(int n) {
  Mesh m = make_geodesic_sphere(n);
  for (Vec3& p : m.positions) p *= 1.0 + 0.2 * std::sin(3 * p.x()) * std::sin(3 * p.y()) * std::sin(3 * p.z());
  return m;
}

struct Outcome {
  ScheduleResult result;
  int first_round_step = -1;       // first step with sphericity < 0.05
  double min_quality_ratio = 1.0;  // over every step, against the input
  double min_area_ratio = 1.0;     // smallest triangle area / its input area over every step
  double max_distortion = 1.0;     // largest quasi-conformal distortion of any step against the input
  int inverted = 0;
};

Outcome flow_to_sphere(FlowKind kind, const Mesh& m) {
  Outcome out;
  auto flow = make_flow(kind, m);
  out.result = run_schedule(*flow, m.positions, m.faces);  // the default budget and tolerance
  const FlowHistory& h = out.result.history;
  for (int n = 0; n <= h.steps(); ++n) {
    if (out.first_round_step < 0 && sphericity(h.positions[n], m.faces) < 0.05) out.first_round_step = n;
    if (n == 0) continue;
    const StepHealth health = step_health(m.positions, h.positions[n - 1], h.positions[n], m.faces);
    out.min_quality_ratio = std::min(out.min_quality_ratio, health.min_quality_ratio);
    out.min_area_ratio = std::min(out.min_area_ratio, health.min_area_ratio);
    out.inverted += health.inverted;
    for (double q : quasi_conformal_distortions(m.positions, h.positions[n], m.faces)) {
      out.max_distortion = std::max(out.max_distortion, q);
    }
  }
  return out;
}

// The three kinds of genus-0 shape, 1 280 faces each: a bumpy sphere, an elongated blob, a capsule
// cactus with arms.
std::vector<std::pair<std::string, Mesh>> genus0_shapes() {
  return {{"bumpy", bumpy_geodesic(8)}, {"blob", make_bumpy_blob(1280)}, {"cactus", make_capsule_cactus(8)}};
}

}  // namespace

TEST_CASE("CCF0/1/2 reach a near-sphere on a bumpy sphere, an elongated blob and a capsule cactus") {
  const std::vector<std::pair<std::string, Mesh>> shapes = genus0_shapes();
  for (const auto& [name, m] : shapes) {
    REQUIRE(m.num_faces() == 1280);
    REQUIRE(sphericity(m.positions, m.faces) > 0.3);
    for (FlowKind kind : {FlowKind::kCcf0, FlowKind::kCcf1, FlowKind::kCcf2}) {
      const Outcome o = flow_to_sphere(kind, m);
      const FlowHistory& h = o.result.history;
      CAPTURE(name);
      CAPTURE(std::string(flow_name(kind)));
      CAPTURE(std::string(schedule_stop_name(o.result.stop)));
      CAPTURE(o.result.detail);
      CHECK(o.result.stop != ScheduleStop::kDegenerate);
      CHECK(o.result.stop != ScheduleStop::kSolverFailed);
      CHECK(o.first_round_step > 0);
      CHECK(sphericity(h.positions.back(), m.faces) < 0.05);
      // No triangle folds or collapses; conformal in every step up to the discretisation (measured on the
      // cactus: quality ratio ≥ 0.27, distortion ≤ 7.4; on the others ≥ 0.97 and ≤ 1.1).
      CHECK(o.inverted == 0);
      CHECK(o.min_quality_ratio > 0.2);
      CHECK(o.max_distortion < 10.0);
      // The cactus's arm tips shrink to 3e-5 of their area (measured 2.9e-5 to 7e-5), as a conformal map onto
      // the sphere must; the bumpy sphere and blob keep more than 0.4.
      CHECK(o.min_area_ratio > (name == "cactus" ? 1e-5 : 0.3));
      // The Willmore energy falls at every step (the flow descends it), towards 4π of a round sphere.
      for (int n = 0; n < h.steps(); ++n) CHECK(h.energy[n + 1] <= h.energy[n] * (1.0 + 1e-9));
      CHECK(h.energy.back() < 1.1 * 4.0 * std::numbers::pi);
      CHECK(total_area(h.positions.back(), m.faces) == doctest::Approx(total_area(m.positions, m.faces)).epsilon(1e-9));
    }
  }
}

TEST_CASE("cMCF reaches a near-sphere on a bumpy sphere and an elongated blob") {
  const std::vector<std::pair<std::string, Mesh>> shapes{{"bumpy", bumpy_geodesic(8)},
                                                         {"blob", make_bumpy_blob(1280)}};
  for (const auto& [name, m] : shapes) {
    const Outcome o = flow_to_sphere(FlowKind::kCmcf, m);
    const FlowHistory& h = o.result.history;
    CAPTURE(name);
    CAPTURE(std::string(schedule_stop_name(o.result.stop)));
    CHECK(o.result.stop != ScheduleStop::kDegenerate);
    CHECK(o.first_round_step > 0);
    CHECK(sphericity(h.positions.back(), m.faces) < 0.05);
    CHECK(o.inverted == 0);
    CHECK(o.min_quality_ratio > 0.5);
    CHECK(o.min_area_ratio > 0.2);
    // cMCF is conformal only in the limit (measured ≤ 1.42 here).
    CHECK(o.max_distortion < 2.0);
    // It does not descend the Willmore energy at every step, but it ends near a round sphere's 4π.
    CHECK(h.energy.back() < h.energy.front());
    CHECK(h.energy.back() < 1.05 * 4.0 * std::numbers::pi);
  }
}

TEST_CASE("IIF inflates a bumpy sphere, an elongated blob and a capsule cactus to a near-sphere") {
  // Solved at the scale of the unit sphere (area 4π), where t < 1 is the paper's explicit-Euler bound; at unit
  // area the same steps grew the shape 8π times less and the schedule ended at 0.051 (blob) and 0.094 (cactus).
  // Measured at 1 280 faces: sphere at step 16, 15 and 22; smallest area ratio 0.90, 0.94, 0.12.
  const std::vector<std::pair<std::string, Mesh>> shapes = genus0_shapes();
  for (const auto& [name, m] : shapes) {
    const Outcome o = flow_to_sphere(FlowKind::kIif, m);
    const FlowHistory& h = o.result.history;
    CAPTURE(name);
    CAPTURE(std::string(schedule_stop_name(o.result.stop)));
    CAPTURE(o.result.detail);
    CHECK(o.result.stop == ScheduleStop::kConverged);
    CHECK(o.first_round_step > 0);
    CHECK(o.first_round_step < h.steps() + 1);
    CHECK(sphericity(h.positions.back(), m.faces) < 0.05);
    CHECK(o.inverted == 0);
    CHECK(o.min_area_ratio > 0.05);
    CHECK(o.min_quality_ratio > 0.2);
    // The paper gives the balloon no energy; measured, its Willmore energy falls at every step, to near 4π.
    for (int n = 0; n < h.steps(); ++n) CHECK(h.energy[n + 1] <= h.energy[n] * (1.0 + 1e-9));
    CHECK(h.energy.back() < 1.05 * 4.0 * std::numbers::pi);
    CHECK(total_area(h.positions.back(), m.faces) == doctest::Approx(total_area(m.positions, m.faces)).epsilon(1e-9));
  }
}

TEST_CASE("cMCF on a capsule cactus: the arms drawn in to a near-sphere, no triangle folds") {
  // With the input's cotan weights, negative across its obtuse triangles, step 10 folded triangles over; with the
  // intrinsic Delaunay stiffness the schedule runs its course. With the barycentric mass it ended at 0.0525,
  // never below 0.05: the lumped third of the incident area is not the area for which the cotan formula gives
  // the mean curvature normal, so a round sphere was no discrete fixed point where the arms' triangles shrank;
  // the mixed Voronoi mass (Meyer et al. 2003) is. Measured: below 0.05 from step 26, 0.0455 at step 40.
  const Mesh m = make_capsule_cactus(8);
  const Outcome o = flow_to_sphere(FlowKind::kCmcf, m);
  const FlowHistory& h = o.result.history;
  CAPTURE(std::string(schedule_stop_name(o.result.stop)));
  CHECK(o.result.stop != ScheduleStop::kDegenerate);
  CHECK(o.result.stop != ScheduleStop::kSolverFailed);
  CHECK(o.inverted == 0);
  CHECK(o.first_round_step > 0);
  CHECK(sphericity(h.positions.back(), m.faces) < 0.05);
  // The arms' tips shrink to 1e-3 of their area, as a conformal map onto the sphere must; none collapses.
  CHECK(o.min_area_ratio > 1e-4);
  CHECK(o.min_quality_ratio > 0.05);
  // Kazhdan et al.: the flow tends to a conformal map onto the sphere, whose Willmore energy is 4π.
  CHECK(h.energy.back() < 1.05 * 4.0 * std::numbers::pi);
}

TEST_CASE("AEF evens the angles of a bumpy sphere, a blob and a cactus without a fold, the shape kept") {
  // Zhou & Shimada's candidate mean can fall outside a non-convex ring: on the cactus's stretched arms step 7
  // turned triangles over. A move that lowers the worst quality of its ring is now taken back, and a step that
  // would raise the energy is halved (the bisection rule overshoots near its fixed point: on the bumpy sphere
  // the energy rose again after step 12 and the vertices kept sliding). Issue 22: AEF keeps the shape, no vertex
  // displaced by 1 % of the diagonal; the seed paper: it "aims to preserve the appearance of the mesh".
  const std::vector<std::pair<std::string, Mesh>> shapes = genus0_shapes();
  for (const auto& [name, m] : shapes) {
    const Outcome o = flow_to_sphere(FlowKind::kAef, m);
    const FlowHistory& h = o.result.history;
    CAPTURE(name);
    CAPTURE(std::string(schedule_stop_name(o.result.stop)));
    CAPTURE(o.result.detail);
    CHECK(o.result.stop != ScheduleStop::kDegenerate);
    CHECK(o.inverted == 0);
    // The energy, Σ over corners (θ − 60°)², falls at every step; the worst triangle never gets worse.
    for (int n = 0; n < h.steps(); ++n) CHECK(h.energy[n + 1] <= h.energy[n] * (1.0 + 1e-12));
    CHECK(h.energy.back() < 0.95 * h.energy.front());  // at 2 000 faces (bench_flow) 0.64, 0.83, 0.92 of the input's
    auto worst_quality = [&](const std::vector<Vec3>& x) {
      double q = 1.0;
      for (const Triangle& t : m.faces) q = std::min(q, triangle_quality(x[t[0]], x[t[1]], x[t[2]]));
      return q;
    };
    CHECK(worst_quality(h.positions.back()) >= worst_quality(m.positions));
    CHECK(o.min_quality_ratio > 0.4);
    // Every vertex stays within the displacement budget (0.8 % of the diagonal) at every step, and so does the
    // surface (Hausdorff input -> result, same placement). Without the budget the blob's and the cactus's
    // vertices slid 3.5 % and 6.8 % and the cactus's surface moved 2.3 % (its creases cut by chords).
    const double diagonal = bounding_box(m.positions).diagonal();
    for (int n = 1; n <= h.steps(); ++n) CHECK(relative_displacement(m.positions, h.positions[n]) < 0.008 + 1e-9);
    const double surface = test::hausdorff(m.positions, h.positions.back(), m.faces) / diagonal;
    const double slide = relative_displacement(m.positions, h.positions.back());
    CAPTURE(surface);
    CAPTURE(slide);
    CHECK(slide < 0.01);
    CHECK(surface < 0.01);
    CHECK(surface < slide);
  }
}

TEST_CASE("AEF's displacement budget is what holds the vertices: without it they slide farther and the angles even out more") {
  const Mesh m = make_bumpy_blob(1280);
  FlowOptions unbounded;
  unbounded.aef_displacement_budget = 0.0;
  auto free_flow = make_flow(FlowKind::kAef, m, unbounded);
  auto kept_flow = make_flow(FlowKind::kAef, m);
  const ScheduleResult free_run = run_schedule(*free_flow, m.positions, m.faces);
  const ScheduleResult kept_run = run_schedule(*kept_flow, m.positions, m.faces);
  const double free_slide = relative_displacement(m.positions, free_run.history.positions.back());
  const double kept_slide = relative_displacement(m.positions, kept_run.history.positions.back());
  CAPTURE(free_slide);
  CAPTURE(kept_slide);
  CHECK(free_slide > 0.01);
  CHECK(kept_slide < 0.008 + 1e-9);
  CHECK(free_run.history.energy.back() < kept_run.history.energy.back());
}
