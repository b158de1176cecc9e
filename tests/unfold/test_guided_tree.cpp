#include <doctest/doctest.h>

#include "mesh/decimate.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/load.h"
#include "mesh/validate.h"
#include "mesh/topology.h"
#include "unfold/guided_tree.h"
#include "unfold/hard_meshes.h"
#include "unfold/multilevel_start.h"
#include "unfold/net_check.h"
#include "unfold/net_json.h"
#include "unfold/overlap_index.h"
#include "unfold/placement.h"
#include "unfold/tabu.h"
#include "support/test_models.h"

using namespace flowfold;

namespace {

// Each face once, each parent a dual neighbour, one root per component, no cycle.
void check_spanning_forest(const Mesh& mesh, const Topology& topo, const std::vector<int>& parent) {
  REQUIRE(static_cast<int>(parent.size()) == mesh.num_faces());
  std::vector<int> component;
  const int components = face_components(topo, component);
  int roots = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (parent[f] < 0) {
      ++roots;
      continue;
    }
    CHECK(shared_edge(topo, f, parent[f]) >= 0);
    int steps = 0;  // the walk up ends at a root within n steps
    for (int g = f; parent[g] >= 0 && steps <= mesh.num_faces(); g = parent[g]) ++steps;
    CHECK(steps <= mesh.num_faces());
  }
  CHECK(roots == components);
}

TabuOptions counted_options(long max_iterations) {
  TabuOptions opt = fast_tabu_options();
  opt.time_limit = 0;
  opt.max_iterations = max_iterations;
  return opt;
}

// Tabu with the multilevel start from min_faces: it is taken, and the net is overlap-free, checked by brute force.
TabuResult solved_with_multilevel(const Mesh& mesh, const Topology& topo, long min_faces, long max_iterations) {
  TabuOptions opt = counted_options(max_iterations);
  opt.multilevel_min_faces = min_faces;
  const TabuResult r = tabu_unfold(mesh, topo, opt);
  CHECK(r.multilevel);
  CHECK(r.overlap_free);
  const NetCheck check = check_net(mesh, topo, r.net);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  CHECK(check.mirrored == 0);
  return r;
}

}  // namespace

TEST_CASE("nearest_coarse_faces maps a mesh onto itself face for face") {
  for (const Mesh& mesh : {make_bumpy_sphere(2, 0.35, 6.0), make_torus(2.0, 0.7, 16, 8), make_grid(6, 5)}) {
    const std::vector<int> nearest = nearest_coarse_faces(mesh, mesh);
    for (int f = 0; f < mesh.num_faces(); ++f) CHECK(nearest[f] == f);
  }
}

TEST_CASE("nearest_coarse_faces on a decimated sphere: a near face that faces the same way") {
  const Mesh fine = make_bumpy_sphere(3, 0.35, 6.0);
  DecimateOptions d;
  d.target_faces = fine.num_faces() / 4;
  const Mesh coarse = decimate_mesh(fine, d);
  const std::vector<int> nearest = nearest_coarse_faces(fine, coarse);
  double edge = 0.0;
  for (int f = 0; f < coarse.num_faces(); ++f) edge += (coarse.corner(f, 1) - coarse.corner(f, 0)).norm();
  edge /= coarse.num_faces();
  for (int f = 0; f < fine.num_faces(); ++f) {
    const int c = nearest[f];
    REQUIRE(c >= 0);
    const Vec3 nf = (fine.corner(f, 1) - fine.corner(f, 0)).cross(fine.corner(f, 2) - fine.corner(f, 0));
    const Vec3 nc = (coarse.corner(c, 1) - coarse.corner(c, 0)).cross(coarse.corner(c, 2) - coarse.corner(c, 0));
    CHECK(nf.dot(nc) > 0.0);
    const Vec3 pf = (fine.corner(f, 0) + fine.corner(f, 1) + fine.corner(f, 2)) / 3.0;
    const Vec3 pc = (coarse.corner(c, 0) + coarse.corner(c, 1) + coarse.corner(c, 2)) / 3.0;
    CHECK((pf - pc).norm() < 2.0 * edge);
  }
}

TEST_CASE("coarse_net_point puts corners on their 2D corners and the centroid on the 2D centroid") {
  const Mesh mesh = make_bumpy_sphere(1, 0.35, 6.0);
  const Net net = make_net(mesh, build_topology(mesh.num_vertices(), mesh.faces), std::vector<int>(mesh.num_faces(), -1));
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Corners2& c = net.corners[f];
    for (int k = 0; k < 3; ++k) CHECK((coarse_net_point(mesh, net.corners, f, mesh.corner(f, k)) - c[k]).norm() < 1e-12);
    const Vec3 centroid = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
    CHECK((coarse_net_point(mesh, net.corners, f, centroid) - (c[0] + c[1] + c[2]) / 3.0).norm() < 1e-12);
    // A point off the face lands on the nearest point of the face (here: above the centroid).
    const Vec3 n = (mesh.corner(f, 1) - mesh.corner(f, 0)).cross(mesh.corner(f, 2) - mesh.corner(f, 0)).normalized();
    CHECK((coarse_net_point(mesh, net.corners, f, centroid + 0.3 * n) - (c[0] + c[1] + c[2]) / 3.0).norm() < 1e-12);
  }
}

// (Not on meshes with flat vertices, such as the torus's top and bottom rings: there a cut edge can close up in
// the plane, both ways of hinging a face put it on its target, and the faces touching along it in the last bits
// count as overlaps.)
TEST_CASE("guided along a mesh's own overlap-free net, the growth gives that net back") {
  for (const Mesh& mesh : {make_bumpy_sphere(2, 0.35, 6.0), make_spiky_sphere(2, 0.25, 0.8, 2)}) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    const TabuResult solved = tabu_unfold(mesh, topo, counted_options(20000));
    REQUIRE(solved.overlap_free);
    std::vector<int> self(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) self[f] = f;
    const std::vector<int> parent = guided_tree(mesh, topo, mesh, solved.net.corners, self);
    check_spanning_forest(mesh, topo, parent);
    // Every hinge of the net puts the child exactly on its target, a cut edge elsewhere: the same tree up to
    // its root, so the same net (pairs of faces hinged either way round).
    int same_hinges = 0;
    for (int f = 0; f < mesh.num_faces(); ++f)
      if (parent[f] >= 0) same_hinges += solved.net.parent[f] == parent[f] || solved.net.parent[parent[f]] == f;
    CHECK(same_hinges == mesh.num_faces() - 1);
    const Net net = make_net(mesh, topo, parent);
    CHECK(count_overlaps_brute_force(net.corners, std::vector<int>(mesh.num_faces(), 0)) == 0);
  }
}

TEST_CASE("guided_tree grows one tree per component") {
  const Mesh two = side_by_side(make_bumpy_sphere(1, 0.3, 5.0), make_torus(2.0, 0.7, 12, 6), Vec3(10.0, 0.0, 0.0));
  const Topology topo = build_topology(two.num_vertices(), two.faces);
  const Net flat = make_net(two, topo, std::vector<int>(two.num_faces(), -1));  // every face a root: a poor guide
  std::vector<int> self(two.num_faces());
  for (int f = 0; f < two.num_faces(); ++f) self[f] = f;
  check_spanning_forest(two, topo, guided_tree(two, topo, two, flat.corners, self));
}

TEST_CASE("the multilevel start: taken on a large closed sphere only, its nets valid and repeatable") {
  const Mesh bumpy = make_bumpy_sphere(3, 0.35, 6.0);  // 1 280 faces
  const Topology topo = build_topology(bumpy.num_vertices(), bumpy.faces);
  const TabuResult a = solved_with_multilevel(bumpy, topo, 1000, 20000);
  TabuOptions opt = counted_options(20000);
  opt.multilevel_min_faces = 1000;
  const TabuResult b = tabu_unfold(bumpy, topo, opt);
  CHECK(net_to_json(bumpy, a.net) == net_to_json(bumpy, b.net));
  CHECK(a.iterations == b.iterations);

  // The start tree itself is a spanning tree of the sphere.
  TabuOptions coarse = counted_options(20000);
  check_spanning_forest(bumpy, topo, multilevel_start_tree(bumpy, topo, coarse));

  // Below the size, on a torus (a handle), or where Steepest Edge already unfolds the sphere: not taken.
  opt.multilevel_min_faces = 2000;
  CHECK_FALSE(tabu_unfold(bumpy, topo, opt).multilevel);
  opt.multilevel_min_faces = 1000;
  const Mesh torus = make_torus(2.0, 0.7, 40, 16);
  CHECK_FALSE(tabu_unfold(torus, build_topology(torus.num_vertices(), torus.faces), opt).multilevel);
  const Mesh round = make_icosphere(3);
  const TabuResult convex = tabu_unfold(round, build_topology(round.num_vertices(), round.faces), opt);
  CHECK_FALSE(convex.multilevel);
  CHECK(convex.overlap_free);
}

TEST_CASE("the multilevel start per piece: a large sphere beside a torus takes it, the torus does not") {
  const Mesh torus = make_torus(2.0, 0.7, 12, 6);
  const Mesh two = side_by_side(torus, make_bumpy_sphere(3, 0.35, 6.0), Vec3(10.0, 0.0, 0.0));
  const int torus_faces = torus.num_faces();  // faces 0..143: the torus
  const Topology topo = build_topology(two.num_vertices(), two.faces);

  std::vector<int> sphere_faces;
  for (int f = torus_faces; f < two.num_faces(); ++f) sphere_faces.push_back(f);
  const std::vector<int> piece = multilevel_piece_tree(two, sphere_faces, counted_options(20000));
  REQUIRE(piece.size() == sphere_faces.size());
  int roots = 0;
  for (size_t i = 0; i < piece.size(); ++i) {
    if (piece[i] < 0) {
      ++roots;
      continue;
    }
    CHECK(piece[i] >= torus_faces);  // mesh face indices of the sphere
    CHECK(shared_edge(topo, sphere_faces[i], piece[i]) >= 0);
  }
  CHECK(roots == 1);

  CHECK(solved_with_multilevel(two, topo, 1000, 20000).net.pieces.size() == 2);
}

TEST_CASE("the multilevel start on a scanned model: the Stanford bunny (when FLOWFOLD_TEST_MODELS is set)") {
  const std::string path = test::fetched_model("bunny/bunny.obj");
  if (path.empty()) {
    MESSAGE("FLOWFOLD_TEST_MODELS not set or without the bunny: skipped");
    return;
  }
  Mesh mesh = load_mesh(path);
  REQUIRE(validate_mesh(mesh, {}).unfoldable());
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);  // one closed sphere of 3 674 faces
  solved_with_multilevel(mesh, topo, 3000, 40000);
}

TEST_CASE("multilevel_any_topology: a closed genus-4 piece takes the multilevel start, and the net is verified") {
  const Mesh mesh = make_genus4_plate();  // 1 028 faces, Euler characteristic -6
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions opt = counted_options(20000);
  opt.multilevel_min_faces = 1000;
  const TabuResult spheres_only = tabu_unfold(mesh, topo, opt);
  CHECK_FALSE(spheres_only.multilevel);  // the default rule: closed spheres only
  opt.multilevel_any_topology = true;
  const TabuResult r = tabu_unfold(mesh, topo, opt);
  CHECK(r.multilevel);
  CHECK(r.overlap_free);
  const NetCheck check = check_net(mesh, topo, r.net);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  const TabuResult again = tabu_unfold(mesh, topo, opt);  // deterministic on an iteration budget
  CHECK(again.net.parent == r.net.parent);
}
