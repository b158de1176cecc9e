#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "approx/policy.h"
#include "core/error.h"
#include "approx/hausdorff.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/validate.h"
#include "unfold/hard_meshes.h"
#include "net_asserts.h"
#include "unfold/segment.h"
#include "unfold/tabu.h"

using namespace flowfold;
using flowfold::test::check_is_net_of_its_shape;

namespace {
// Iteration budgets only, so the runs are reproducible whatever the machine's load.
UnfoldPolicyOptions budgeted(const std::string& method, long tabu_iterations) {
  UnfoldPolicyOptions options;
  options.method = method;
  options.tabu.time_limit = 0;
  options.tabu.max_iterations = tabu_iterations;
  options.approx_time_limit = 0;
  options.step_max_iterations = 1500;
  return options;
}
}  // namespace


TEST_CASE("segmentation of a net with overlaps: several pieces, each overlap-free, every face once") {
  const Mesh mesh = make_spiky_sphere(2, 0.5, 2.0, 7);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions tabu;
  tabu.start = StartTree::kBreadthFirst;
  tabu.max_iterations = 1;  // forced to fail
  tabu.time_limit = 0;
  const TabuResult failed = tabu_unfold(mesh, topo, tabu);
  REQUIRE(failed.overlaps > 0);
  const Net seg = segment_net(mesh, topo, failed.net);
  CHECK(seg.pieces.size() > 1);
  CHECK(seg.method == "segmentation");
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const NetPiece& p : seg.pieces)
    for (int f : p.faces) ++seen[f];
  for (int s : seen) CHECK(s == 1);
  // Corners are kept: segmentation only cuts.
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) CHECK((seg.corners[f][k] - failed.net.corners[f][k]).norm() == 0.0);
  check_is_net_of_its_shape(mesh, topo, seg);
}

TEST_CASE("auto is never worse than tabu alone on the same seed and budget") {
  for (const Mesh& mesh : {make_icosphere(2), make_bumpy_sphere(2, 0.3, 3.0), make_spiked_tetrahedron(2.0)}) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    UnfoldPolicyOptions options = budgeted("tabu", 3000);
    const UnfoldOutcome tabu = unfold_mesh(mesh, topo, options);
    options.method = "auto";
    const UnfoldOutcome automatic = unfold_mesh(mesh, topo, options);
    CHECK(automatic.overlap_free);  // always buildable
    if (tabu.overlap_free) {
      // The same Tabu run: the very same net.
      CHECK(automatic.net.parent == tabu.net.parent);
      CHECK_FALSE(automatic.approximated);
      CHECK(automatic.net.method == "tabu");
    } else {
      CHECK(automatic.net.method != "tabu");
    }
    check_is_net_of_its_shape(mesh, topo, automatic.net);
    if (!automatic.approximated) CHECK(automatic.hausdorff == 0.0);
  }
}

TEST_CASE("--exact never approximates: Tabu or segmentation") {
  const Mesh mesh = make_spiked_tetrahedron(2.0);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  UnfoldPolicyOptions options;
  options.exact = true;
  options.tabu.time_limit = 0;
  options.tabu.max_iterations = 2000;
  const UnfoldOutcome r = unfold_mesh(mesh, topo, options);
  CHECK(r.overlap_free);
  CHECK_FALSE(r.approximated);
  CHECK(r.net.method == "segmentation");
  CHECK(r.net.pieces.size() > 1);
  check_is_net_of_its_shape(mesh, topo, r.net);
}

TEST_CASE("an unknown method is a usage error; a genus-0 flow on a torus is a topology error") {
  const Mesh torus = make_torus(2.0, 0.7, 16, 8);
  const Topology topo = build_topology(torus.num_vertices(), torus.faces);
  UnfoldPolicyOptions options;
  options.method = "magic";
  CHECK_THROWS_AS(unfold_mesh(torus, topo, options), UsageError);
  options.method = "cmcf";
  CHECK_THROWS_AS(unfold_mesh(torus, topo, options), TopologyError);
}

TEST_CASE("auto approximates only the piece Tabu failed on; the open piece keeps its exact net") {
  // An open cylinder (Tabu unfolds it) beside the spiked tetrahedron (Tabu does not): on the whole model CCF2
  // could not run (open surface); per piece it runs on the closed spiked tetrahedron.
  const Mesh mesh = side_by_side(make_open_cylinder(0.5, 1.0, 12, 3), make_spiked_tetrahedron(2.0), {6, 0, 0});
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  UnfoldPolicyOptions options = budgeted("tabu", 2000);
  const UnfoldOutcome tabu = unfold_mesh(mesh, topo, options);
  REQUIRE_FALSE(tabu.overlap_free);
  REQUIRE(tabu.net.pieces.size() == 2);
  options.method = "auto";
  const UnfoldOutcome r = unfold_mesh(mesh, topo, options);
  REQUIRE(r.overlap_free);
  CHECK(r.approximated);
  check_is_net_of_its_shape(mesh, topo, r.net);
  // The cylinder (piece 1, vertices and faces first): the very same net and positions as Tabu's.
  const int cylinder_faces = 12 * 3 * 2;
  for (int f = 0; f < cylinder_faces; ++f) {
    CHECK(r.net.parent[f] == tabu.net.parent[f]);
    CHECK(r.net.corners[f] == tabu.net.corners[f]);
    for (int v : mesh.faces[f]) CHECK(r.net.positions[v] == mesh.positions[v]);
  }
  bool ccf2_ran_on_piece = false;
  for (const std::string& note : r.notes) {
    INFO(note);
    CHECK(note.find("needs a closed surface") == std::string::npos);
    if (note.rfind("piece 2", 0) == 0 && note.find("ccf2") != std::string::npos) ccf2_ran_on_piece = true;
  }
  CHECK(ccf2_ran_on_piece);
  // The distance reported is the whole model's to the input.
  CHECK(r.hausdorff > 0.0);
  CHECK(r.hausdorff == doctest::Approx(relative_hausdorff(mesh.positions, mesh.faces, r.net.positions, mesh.faces)));
  CHECK(r.net.approximation.hausdorff == r.hausdorff);
}

TEST_CASE("a Möbius strip, cut into an orientable strip by the validation, unfolds into a valid net") {
  Mesh mesh = make_mobius_strip(24);
  const MeshReport report = validate_mesh(mesh, {});
  REQUIRE(report.orientation_cuts >= 1);
  REQUIRE(report.unfoldable());
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const UnfoldOutcome r = unfold_mesh(mesh, topo, budgeted("auto", 20000));
  REQUIRE(r.overlap_free);
  CHECK_FALSE(r.approximated);
  // Every piece is a tree over the faces' remaining hinges: no hinge across a cut edge (check_net checks each
  // parent is a dual neighbour in `topo`, which has none across the cuts).
  check_is_net_of_its_shape(mesh, topo, r.net);
  int faces = 0;
  for (const auto& piece : r.net.pieces) faces += static_cast<int>(piece.faces.size());
  CHECK(faces == mesh.num_faces());
}

namespace {
// A closed fan of six faces around one vertex whose angles there add up to about 570° (the ring zigzags up and
// down): every unfold tree of it is a path that lays the fan out flat around the vertex, so it always
// overlaps itself. No net of it exists; only segmentation helps.
Mesh make_saddle_fan() {
  Mesh mesh;
  mesh.positions.emplace_back(0, 0, 0);
  for (int i = 0; i < 6; ++i) {
    const double a = 2 * std::numbers::pi * i / 6;
    mesh.positions.emplace_back(std::cos(a), std::sin(a), i % 2 ? 0.8 : -0.8);
  }
  for (int i = 0; i < 6; ++i) mesh.add_face(0, 1 + i, 1 + (i + 1) % 6);
  return mesh;
}
}  // namespace

TEST_CASE("auto on a piece whose overlaps are forced: the flows' Tabu steps stop by the size cap, not after seconds") {
  const Mesh mesh = make_saddle_fan();
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  UnfoldPolicyOptions options = budgeted("auto", 2000);
  options.approx_time_limit = 30;  // timed, as the CLI runs: Tabu's stall rule would wait its floor per step
  options.step_max_iterations = 0;
  const UnfoldOutcome r = unfold_mesh(mesh, topo, options);
  REQUIRE(r.overlap_free);
  CHECK(r.net.method == "segmentation");
  CHECK(r.net.pieces.size() >= 2);
  check_is_net_of_its_shape(mesh, topo, r.net);
  // Each flow step's Tabu ran at most step_iterations_per_face × 6 iterations. Before the cap each waited for
  // the stall rule's 2 s of wall clock, millions of iterations on 6 faces; counted, not timed, so a loaded
  // machine cannot fail it.
  CHECK(r.iterations < 200000);
  bool flow_tried = false;
  for (const std::string& note : r.notes) flow_tried = flow_tried || note.rfind("aef", 0) == 0;
  CHECK(flow_tried);
  // Same pieces as segmenting Tabu's net right away (--exact): the flows could not help, and cost nothing.
  const UnfoldOutcome exact = [&] {
    UnfoldPolicyOptions e = budgeted("auto", 2000);
    e.exact = true;
    return unfold_mesh(mesh, topo, e);
  }();
  CHECK(exact.net.pieces.size() == r.net.pieces.size());
}
