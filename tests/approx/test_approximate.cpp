#include <doctest/doctest.h>

#include <cmath>

#include "approx/approximate.h"
#include "mesh/generators.h"
#include "mesh/generators_shapes.h"
#include "mesh/topology.h"
#include "net_asserts.h"
#include "unfold/hard_meshes.h"
#include "unfold/tabu.h"

using namespace flowfold;
using flowfold::test::check_is_net_of_its_shape;

namespace {

// Angle sum at every vertex of `positions` over `faces`.
std::vector<double> angle_sums(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces) {
  std::vector<double> sum(positions.size(), 0.0);
  for (const Triangle& f : faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = positions[f[k]];
      const Vec3 u = (positions[f[(k + 1) % 3]] - p).normalized(), v = (positions[f[(k + 2) % 3]] - p).normalized();
      sum[f[k]] += std::acos(std::clamp(u.dot(v), -1.0, 1.0));
    }
  return sum;
}


}  // namespace

TEST_CASE("spiked tetrahedron: Tabu fails, the ENAF approximation is one piece with non-negative deficits") {
  const Mesh mesh = make_spiked_tetrahedron(2.0);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);

  TabuOptions tabu = fast_tabu_options();
  tabu.max_iterations = 20000;
  tabu.time_limit = 0;
  const TabuResult plain = tabu_unfold(mesh, topo, tabu);
  CHECK_FALSE(plain.overlap_free);

  // The rounding flows (CCF, cMCF, IIF) do not transform this coarse spiky mesh reasonably (the paper's §5.4
  // limitation); ENAF works on the angle deficits directly and does.
  for (FlowKind kind : {FlowKind::kEnaf}) {
    CAPTURE(flow_name(kind));
    ApproximateOptions options;
    options.flow = kind;
    options.time_limit = 0;
    options.step_max_iterations = 3000;
    const ApproximateResult r = unfold_by_approximation(mesh, topo, options);
    REQUIRE(r.found);
    CHECK(r.approximated);
    CHECK(r.step > 0);
    CHECK(r.step <= r.steps);
    CHECK(r.net.pieces.size() == 1);
    CHECK(r.net.approximated);
    CHECK(r.hausdorff > 0.0);
    CHECK(r.hausdorff < 1.0);
    check_is_net_of_its_shape(mesh, topo, r.net);
    // The spike bases (the inner triangle corners of every hat) are no longer negatively curved.
    const std::vector<double> sums = angle_sums(r.net.positions, mesh.faces);
    for (int v = 4; v < mesh.num_vertices(); ++v)
      if ((v - 4) % 4 != 3) CHECK(sums[v] <= 2 * M_PI + 1e-9);
  }
}

TEST_CASE("an unfoldable input comes back exact: step 0, Hausdorff 0, the input's own positions") {
  const Mesh mesh = make_ellipsoid(2, 1.0, 0.6, 0.4);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  ApproximateOptions options;
  options.flow = FlowKind::kCcf2;
  options.time_limit = 0;
  options.step_max_iterations = 5000;
  const ApproximateResult r = unfold_by_approximation(mesh, topo, options);
  REQUIRE(r.found);
  CHECK_FALSE(r.approximated);
  CHECK(r.step == 0);
  CHECK(r.hausdorff == 0.0);
  for (int v = 0; v < mesh.num_vertices(); ++v) CHECK(r.net.positions[v] == mesh.positions[v]);
  check_is_net_of_its_shape(mesh, topo, r.net);
}

TEST_CASE("the pipeline is deterministic with iteration budgets") {
  const Mesh mesh = make_spiked_tetrahedron(2.0);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  ApproximateOptions options;
  options.flow = FlowKind::kEnaf;
  options.time_limit = 0;
  options.step_max_iterations = 2000;
  const ApproximateResult a = unfold_by_approximation(mesh, topo, options);
  const ApproximateResult b = unfold_by_approximation(mesh, topo, options);
  REQUIRE(a.found);
  REQUIRE(b.found);
  CHECK(a.step == b.step);
  CHECK(a.net.parent == b.net.parent);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      CHECK(a.net.corners[f][k].x() == b.net.corners[f][k].x());
      CHECK(a.net.corners[f][k].y() == b.net.corners[f][k].y());
    }
}

TEST_CASE("every flow on the spiked tetrahedron and hard generated meshes: the nets found verify, Hausdorff no worse") {
  // Issue 22: the flows' fixes must not cost the pipeline. The reference is bench_approx_flows (3 000 Tabu
  // iterations per step, no clock) at commit 00c9721: the Hausdorff distance of each net found (0: exact),
  // -1 where that flow found none. A net found now must verify and be at least as close.
  const std::vector<std::pair<std::string, Mesh>> meshes{
      {"spiked_tetrahedron", make_spiked_tetrahedron(2.0)},
      {"spiky_sphere", make_spiky_sphere(2, 0.5, 2.0, 7)},
      {"bumpy_sphere", make_bumpy_sphere(2, 0.3, 3.0)},
      {"capsule_cactus", make_capsule_cactus(6)},
  };
  auto reference = [](const std::string& mesh, FlowKind kind) {
    if (mesh != "spiked_tetrahedron") return 0.0;  // every flow exact on the three generated meshes
    if (kind == FlowKind::kCmcf) return 0.18927;
    if (kind == FlowKind::kEnaf) return 0.17577;
    return -1.0;  // the CCFs, IIF and AEF find none on it (the paper's §5.4 limitation of coarse spikes)
  };
  int found = 0;
  for (const auto& [name, mesh] : meshes) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    for (FlowKind kind : all_flows()) {
      CAPTURE(name);
      CAPTURE(std::string(flow_name(kind)));
      ApproximateOptions options;
      options.flow = kind;
      options.time_limit = 0;
      options.step_max_iterations = 3000;
      const ApproximateResult r = unfold_by_approximation(mesh, topo, options);
      const double before = reference(name, kind);
      if (before < 0.0) continue;  // none before: any outcome is no worse
      REQUIRE(r.found);
      ++found;
      CHECK(r.net.pieces.size() == 1);
      check_is_net_of_its_shape(mesh, topo, r.net);
      CHECK(r.hausdorff <= before + 1e-5);
      if (before == 0.0) CHECK_FALSE(r.approximated);
    }
  }
  CHECK(found == 2 + 3 * 7);
}
