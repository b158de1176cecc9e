// Cut ends: where a cut path ends at a smooth vertex its two sides meet on the sheet with no room for a glue
// tab (a slit). Seam polishing charges such ends, so cut paths run on and end at corners or on the boundary.
#include <doctest/doctest.h>

#include <string>

#include "approx/policy.h"
#include "mesh/generators.h"
#include "mesh/generators_shapes.h"
#include "mesh/validate.h"
#include "net_asserts.h"
#include "support/test_models.h"
#include "unfold/cut_ends.h"
#include "unfold/cut_figures.h"
#include "unfold/net_json.h"

using namespace flowfold;
using flowfold::test::check_is_net_of_its_shape;

namespace {

UnfoldPolicyOptions with_end_cost(std::uint64_t seed, double end_cost) {
  UnfoldPolicyOptions o = test::by_iterations(seed, 50000);
  o.cut_end_cost = end_cost;
  return o;
}

struct Ends {
  int tight = 0;
  double cut_length = 0;
  std::string json;
};

Ends unfold_ends(const Mesh& mesh, std::uint64_t seed, double end_cost) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const UnfoldOutcome out = unfold_mesh(mesh, topo, with_end_cost(seed, end_cost));
  REQUIRE(out.overlap_free);
  check_is_net_of_its_shape(mesh, topo, out.net);
  CHECK(out.polish.cost_after <= out.polish.cost_before);
  const CutFigures figures = cut_figures(mesh, topo, out.net);
  return {cut_ends_of(mesh, topo, figures).tight_ends(), figures.cut_length, net_to_json(mesh, out.net)};
}

}  // namespace

TEST_CASE("cut ends: free at sharp corners and on boundaries, charged at smooth vertices") {
  const Mesh cube = make_cube(1.0);
  const CutEnds at_cube = cut_end_weights(cube, build_topology(cube.num_vertices(), cube.faces), 2.0);
  for (double w : at_cube.weight) CHECK(w == 0.0);  // a 90° deficit leaves room for a tab

  const Mesh sphere = make_icosphere(2);  // 162 vertices, deficits 4π/162 ≈ 4.4° on average
  const CutEnds at_sphere = cut_end_weights(sphere, build_topology(sphere.num_vertices(), sphere.faces), 2.0);
  for (double w : at_sphere.weight) {
    CHECK(w > 2.0 * 0.7);
    CHECK(w <= 2.0);
  }

  const Mesh tube = make_open_cylinder(1.0, 2.0, 12, 4);  // zero deficit inside, rims open
  const Topology topo = build_topology(tube.num_vertices(), tube.faces);
  const CutEnds at_tube = cut_end_weights(tube, topo, 1.0);
  int rim = 0;
  for (const Edge& e : topo.edges)
    if (e.sides.size() == 1) {
      CHECK(at_tube.weight[e.v0] == 0.0);
      ++rim;
    }
  CHECK(rim == 24);
  CHECK(at_tube.weight[12 * 2 + 3] == doctest::Approx(1.0));  // a vertex of the middle ring
}

TEST_CASE("cut ends: polishing that charges them leaves fewer slits, nets verified and reproducible") {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("bumpy blob", make_bumpy_blob(1000));
  meshes.emplace_back("geodesic sphere", make_geodesic_sphere(8));
  const std::string bunny = test::fetched_model("bunny/bunny.obj");
  if (!bunny.empty()) meshes.emplace_back("bunny", load_valid_mesh(bunny));
  int fewer = 0, runs = 0;
  for (const auto& [name, mesh] : meshes) {
    CAPTURE(name);
    const std::uint64_t seeds = name == "bunny" ? 1 : 2;  // the bunny's runs take the longest
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const Ends free_ends = unfold_ends(mesh, seed, 0.0);
      const Ends charged = unfold_ends(mesh, seed, 4.0);
      MESSAGE(name << " seed " << seed << ": slits " << free_ends.tight << " -> " << charged.tight << ", cut length "
                   << free_ends.cut_length << " -> " << charged.cut_length);
      CHECK(charged.tight <= free_ends.tight);
      fewer += charged.tight * 2 <= free_ends.tight;  // at least halved
      ++runs;
      if (seed == 1) CHECK(unfold_ends(mesh, seed, 4.0).json == charged.json);
    }
  }
  CHECK(fewer == runs);
}
