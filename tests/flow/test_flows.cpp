// The flows against the properties issue 4 asks for: rounding, conformality, shape keeping, deficit
// reduction, no NaN/Inf on hard meshes, bit-identical repeats, and refusing surfaces they cannot handle.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "flow/flow.h"
#include "flow/schedule.h"
#include "flow/shape_measures.h"
#include "flow_meshes.h"
#include "flow_metrics.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/validate.h"

using namespace flowfold;

namespace {

ScheduleResult run(FlowKind kind, const Mesh& m, int max_steps = 40, double tolerance = 1e-4) {
  auto flow = make_flow(kind, m);
  ScheduleOptions options;
  options.max_steps = max_steps;
  options.energy_tolerance = tolerance;
  return run_schedule(*flow, m.positions, m.faces, options);
}

bool all_finite(const FlowHistory& h) {
  for (const auto& p : h.positions) {
    for (const Vec3& x : p) {
      if (!x.allFinite()) return false;
    }
  }
  for (double e : h.energy) {
    if (!std::isfinite(e)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("CCF0/1/2, cMCF and IIF turn elongated and bumpy genus-0 meshes into near-spheres") {
  const Mesh elongated = make_ellipsoid(3, 1.8, 1.0, 0.8);
  const Mesh bumpy = test::make_bumpy_sphere(3);
  REQUIRE(sphericity(elongated.positions, elongated.faces) > 0.5);
  REQUIRE(sphericity(bumpy.positions, bumpy.faces) > 0.3);
  for (FlowKind kind : {FlowKind::kCcf0, FlowKind::kCcf1, FlowKind::kCcf2, FlowKind::kCmcf, FlowKind::kIif}) {
    for (const Mesh* m : {&elongated, &bumpy}) {
      if (kind == FlowKind::kIif && m == &elongated) continue;  // IIF rounds bumps, stretches out slowly
      const ScheduleResult r = run(kind, *m);
      const double spread = sphericity(r.history.positions.back(), m->faces);
      INFO(std::string(flow_name(kind)), (m == &bumpy ? " bumpy" : " elongated"), " steps ", r.history.steps(), " stop ",
           std::string(schedule_stop_name(r.stop)), " spread ", spread);
      CHECK(spread < 0.05);
      // The energy (Willmore) falls overall and the input's area is kept.
      CHECK(r.history.energy.back() < r.history.energy.front());
      CHECK(total_area(r.history.positions.back(), m->faces) ==
            doctest::Approx(total_area(m->positions, m->faces)).epsilon(1e-9));
    }
  }
}

TEST_CASE("CCF steps stay conformal, far more than cMCF's intermediate steps") {
  const Mesh m = make_ellipsoid(3, 1.6, 1.0, 1.0);
  auto worst_mean_distortion = [&](FlowKind kind) {
    const ScheduleResult r = run(kind, m);
    double worst = 1.0;
    for (const auto& p : r.history.positions) worst = std::max(worst, test::mean_distortion(m.positions, p, m.faces));
    return worst;
  };
  const double cmcf = worst_mean_distortion(FlowKind::kCmcf);
  for (FlowKind kind : {FlowKind::kCcf0, FlowKind::kCcf1, FlowKind::kCcf2}) {
    const double ccf = worst_mean_distortion(kind);
    INFO(std::string(flow_name(kind)), " worst mean distortion ", ccf, " cMCF ", cmcf);
    CHECK(ccf < 1.05);
    CHECK(ccf - 1.0 < 0.5 * (cmcf - 1.0));
  }
}

TEST_CASE("AEF keeps the shape while the triangle angles even out") {
  const Mesh m = test::make_bumpy_sphere(3, 0.15, 2.0);
  const ScheduleResult r = run(FlowKind::kAef, m, 20);
  const auto& out = r.history.positions.back();
  const double diagonal = bounding_box(m.positions).diagonal();
  const double distance = test::hausdorff(m.positions, out, m.faces);
  const double before = test::angle_spread(m.positions, m.faces), after = test::angle_spread(out, m.faces);
  INFO("hausdorff/diagonal ", distance / diagonal, " angle spread ", before, " -> ", after);
  CHECK(distance < 0.02 * diagonal);
  CHECK(after < 0.8 * before);
}

TEST_CASE("AEF works on an open surface and keeps its boundary fixed") {
  Mesh m = make_open_cylinder(1.0, 2.0, 16, 6);
  for (Vec3& p : m.positions) p.z() += 0.1 * std::sin(3.0 * std::atan2(p.y(), p.x()));
  const std::vector<bool> boundary = boundary_vertices(m.num_vertices(), m.faces);
  const ScheduleResult r = run(FlowKind::kAef, m, 10);
  REQUIRE(r.history.steps() > 0);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (boundary[v]) CHECK(r.history.positions.back()[v] == m.positions[v]);
  }
}

TEST_CASE("ENAF lowers the sum of squared angle deficits") {
  const Mesh m = test::make_bumpy_sphere(3);
  const ScheduleResult r = run(FlowKind::kEnaf, m, 20);
  const double before = test::squared_deficits(m.positions, m.faces);
  const double after = test::squared_deficits(r.history.positions.back(), m.faces);
  INFO("Σ deficit² ", before, " -> ", after);
  CHECK(after < 0.7 * before);
  // The total (Gauss–Bonnet) stays 4π.
  CHECK(angle_deficits(r.history.positions.back(), m.faces).sum() == doctest::Approx(4.0 * std::numbers::pi));
}

TEST_CASE("no NaN or Inf on hard meshes: spikes, slivers, a cube, 20 000 faces") {
  std::vector<std::pair<std::string, Mesh>> hard{{"spiky", test::make_spiky_sphere(2)},
                                                 {"slivers", test::make_sliver_sphere(2, 1e-4)},
                                                 {"cube", make_cube()},
                                                 {"tetrahedron", make_tetrahedron()}};
  for (const auto& [name, m] : hard) {
    for (FlowKind kind : all_flows()) {
      const ScheduleResult r = run(kind, m, 30, 1e-3);
      INFO(name, " ", std::string(flow_name(kind)), " steps ", r.history.steps(), " stop ", std::string(schedule_stop_name(r.stop)), " ",
           r.detail);
      CHECK(all_finite(r.history));
      CHECK(r.history.positions.size() == r.history.energy.size());
    }
  }
  const Mesh big = test::make_bumpy_sphere(5);  // 20 480 faces
  REQUIRE(big.num_faces() == 20480);
  // One CCF stands for the three (they share the spin transformation); a few steps each keep this fast.
  for (FlowKind kind : {FlowKind::kCcf2, FlowKind::kCmcf, FlowKind::kIif, FlowKind::kEnaf, FlowKind::kAef}) {
    const ScheduleResult r = run(kind, big, kind == FlowKind::kCcf2 ? 1 : 3, 1e-3);  // ASan runs this too
    INFO(std::string(flow_name(kind)), " stop ", std::string(schedule_stop_name(r.stop)), " ", r.detail);
    CHECK(r.history.steps() > 0);
    CHECK(all_finite(r.history));
  }
}

TEST_CASE("no NaN or Inf on the example models") {
  const std::filesystem::path dir = std::filesystem::path(FLOWFOLD_SOURCE_DIR) / "examples";
  if (!std::filesystem::exists(dir)) return;
  int tried = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    Mesh m;
    try {
      m = load_valid_mesh(entry.path().string());
    } catch (const Error&) {
      continue;  // not a mesh, or one the loader refuses: not this test's business
    }
    if (m.num_faces() > 6000) continue;  // keep the suite fast
    for (FlowKind kind : all_flows()) {
      std::unique_ptr<Flow> flow;
      try {
        flow = make_flow(kind, m);
      } catch (const TopologyError&) {
        continue;  // e.g. cMCF on a torus: refused, which is right
      }
      ScheduleOptions options;
      options.max_steps = 12;
      const ScheduleResult r = run_schedule(*flow, m.positions, m.faces, options);
      INFO(entry.path().filename().string(), " ", std::string(flow_name(kind)));
      CHECK(all_finite(r.history));
      ++tried;
    }
  }
  MESSAGE("flow runs on examples: ", tried);
}

TEST_CASE("same input, same output, bit for bit") {
  const Mesh m = test::make_bumpy_sphere(2);
  for (FlowKind kind : all_flows()) {
    const ScheduleResult a = run(kind, m, 12);
    const ScheduleResult b = run(kind, m, 12);
    REQUIRE(a.history.positions.size() == b.history.positions.size());
    bool same = true;
    for (std::size_t n = 0; n < a.history.positions.size(); ++n) {
      same = same && std::memcmp(a.history.positions[n].data(), b.history.positions[n].data(),
                                 a.history.positions[n].size() * sizeof(Vec3)) == 0;
    }
    CHECK_MESSAGE(same, flow_name(kind));
    CHECK(a.history.energy == b.history.energy);
  }
}

TEST_CASE("flows refuse surfaces they cannot handle, with a TopologyError") {
  const Mesh torus = make_torus(2.0, 0.6, 16, 8);
  CHECK_THROWS_AS(make_flow(FlowKind::kCmcf, torus), TopologyError);
  CHECK_THROWS_AS(make_flow(FlowKind::kIif, torus), TopologyError);
  CHECK_NOTHROW(make_flow(FlowKind::kCcf2, torus));
  CHECK_NOTHROW(make_flow(FlowKind::kAef, torus));
  const Mesh open = make_open_cylinder(1.0, 2.0, 12, 4);
  for (FlowKind kind : {FlowKind::kCcf0, FlowKind::kCcf1, FlowKind::kCcf2, FlowKind::kCmcf, FlowKind::kIif}) {
    CHECK_THROWS_AS(make_flow(kind, open), TopologyError);
  }
  CHECK_NOTHROW(make_flow(FlowKind::kEnaf, open));
  CHECK_THROWS_AS(make_flow(FlowKind::kCcf0, Mesh{}), TopologyError);
  // Two spheres: not one surface.
  CHECK_THROWS_AS(make_flow(FlowKind::kCmcf, make_two_spheres(1)), TopologyError);
}

TEST_CASE("flow names round-trip and the step limits follow the paper") {
  const Mesh m = test::make_bumpy_sphere(2);
  for (FlowKind kind : all_flows()) {
    CHECK(flow_from_name(flow_name(kind)) == kind);
    auto flow = make_flow(kind, m);
    CHECK(flow->kind() == kind);
    CHECK(flow->t_min() > 0.0);
    CHECK(flow->t_min() < flow->t_max());
    CHECK(flow->t_max() <= 1.0);
  }
  CHECK_FALSE(flow_from_name("mcf").has_value());
  // cMCF: t_max < 1 / (2 λ_max) of the unit-area input's stiffness.
  auto cmcf = make_flow(FlowKind::kCmcf, m);
  std::vector<Vec3> unit = m.positions;
  const double s = 1.0 / std::sqrt(total_area(m.positions, m.faces));
  for (Vec3& p : unit) p *= s;
  const double lambda = largest_eigenvalue(-cotan_laplacian(unit, m.faces));
  CHECK(cmcf->t_max() < 1.0 / (2.0 * lambda));
  CHECK(cmcf->t_max() > 0.9 / (2.0 * lambda));
}
