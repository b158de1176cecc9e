// Validation: genus and components, non-manifold and non-orientable surfaces, repairs.
#include <doctest/doctest.h>

#include "core/error.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/load.h"
#include "mesh/validate.h"
#include "mesh_test_util.h"

using namespace flowfold;
using flowfold::test::data_path;

namespace {
MeshReport check(Mesh m) { return validate_mesh(m, {}); }
}  // namespace

TEST_CASE("genus and components: sphere, torus, double torus, open cylinder, two spheres") {
  struct Case {
    const char* name;
    Mesh mesh;
    int components, genus, boundary_loops, euler;
  };
  std::vector<Case> cases;
  cases.push_back({"sphere", make_icosphere(2), 1, 0, 0, 2});
  cases.push_back({"torus", make_torus(2, 0.5, 16, 8), 1, 1, 0, 0});
  cases.push_back({"double torus", make_double_torus(), 1, 2, 0, -2});
  cases.push_back({"open cylinder", make_open_cylinder(1, 2, 12, 3), 1, 0, 2, 0});
  cases.push_back({"two spheres", make_two_spheres(1), 2, 0, 0, 2});
  for (Case& c : cases) {
    CAPTURE(c.name);
    MeshReport r = check(c.mesh);
    REQUIRE(static_cast<int>(r.components.size()) == c.components);
    for (const ComponentReport& comp : r.components) {
      CHECK(comp.genus == c.genus);
      CHECK(comp.boundary_loops == c.boundary_loops);
      CHECK(comp.euler == c.euler);
      CHECK(comp.orientable);
    }
    CHECK(r.unfoldable());
    CHECK(r.flipped_faces == 0);  // generators are outward already
    CHECK(r.non_manifold_edges == 0);
    CHECK(r.non_manifold_vertices == 0);
  }
}

TEST_CASE("a non-manifold edge (three sheets on one edge) is split: one consistent pair stays hinged, the fin comes apart") {
  // fin.obj: faces 0 and 1 meet at edge 0-1 with opposite directions (one sheet, normals both +z); face 2
  // stands up from the same edge.
  const Mesh input = load_mesh(data_path("topology/fin.obj"));
  Mesh fin = input;
  MeshReport r = validate_mesh(fin, {});
  CHECK(r.non_manifold_edges == 1);
  CHECK(r.first_non_manifold_edge == std::array<int, 2>{0, 1});
  CHECK(r.non_manifold_edges_left == 0);
  CHECK(r.non_manifold_vertices_left == 0);
  CHECK(r.split_vertices == 2);  // the fin's own copies of the edge's two ends
  CHECK(fin.num_vertices() == input.num_vertices() + 2);
  CHECK(r.unfoldable());
  REQUIRE(r.components.size() == 2);
  CHECK(r.components[0].faces == 2);  // faces 0 and 1, still hinged at the edge
  CHECK(r.components[0].boundary_loops == 1);
  CHECK(r.components[1].faces == 1);  // the fin
  for (int k = 0; k < 3; ++k) CHECK(fin.corner(2, k) == input.corner(2, k));
  REQUIRE(fin.num_faces() == input.num_faces());
  const MeshReport again = validate_mesh(fin, {});
  CHECK(again.non_manifold_edges == 0);
  CHECK(again.split_vertices == 0);
}

TEST_CASE("two cubes sharing an edge come apart at it, each keeping its hinges there") {
  // Cube 2 is cube 1 moved by (1, 1, 0): they share the edge x = y = 1 (4 faces on it, 2 per cube).
  const Mesh cube = make_cube(1.0);
  Mesh two = side_by_side(cube, cube, Vec3(1.0, 1.0, 0.0));
  const int nv = cube.num_vertices();
  // Weld the shared edge: vertices of cube 2 that land on cube 1's.
  std::vector<int> remap(two.num_vertices());
  for (int v = 0; v < two.num_vertices(); ++v) {
    remap[v] = v;
    for (int w = 0; w < nv && v >= nv; ++w)
      if ((two.positions[v] - two.positions[w]).norm() < 1e-12) remap[v] = w;
  }
  for (Triangle& t : two.faces)
    for (int& v : t) v = remap[v];
  MeshReport r = validate_mesh(two, {});
  CHECK(r.non_manifold_edges >= 1);
  CHECK(r.split_vertices == 2);
  CHECK(r.unfoldable());
  REQUIRE(r.components.size() == 2);
  for (const ComponentReport& c : r.components) {
    CHECK(c.faces == 12);
    CHECK(c.boundary_loops == 0);  // each cube closed: its two faces at the edge still hinge
    CHECK(c.genus == 0);
  }
}

TEST_CASE("a bow-tie vertex (two fans touching at a point) is split into one vertex per fan") {
  const Mesh input = load_mesh(data_path("topology/bowtie.obj"));
  for (bool repair : {true, false}) {
    CAPTURE(repair);
    Mesh bow = input;
    MeshReport r = validate_mesh(bow, {repair});
    CHECK(r.non_manifold_edges == 0);
    CHECK(r.non_manifold_vertices == 1);
    CHECK(r.first_non_manifold_vertex == 0);
    CHECK(r.split_vertices == 1);
    CHECK(r.unfoldable());
    CHECK(r.problem().empty());
    // The two tetrahedra are now separate closed genus-0 components.
    REQUIRE(r.components.size() == 2);
    for (const ComponentReport& c : r.components) {
      CHECK(c.euler == 2);
      CHECK(c.genus == 0);
      CHECK(c.boundary_loops == 0);
    }
    CHECK(r.vertices == input.num_vertices() + 1);
    CHECK(bow.num_vertices() == input.num_vertices() + (repair ? 1 : 0));
  }
  // The repaired surface is the same: every face keeps its corner positions (up to the orientation repair,
  // which swaps corners 1 and 2), and validation is idempotent.
  Mesh bow = input;
  validate_mesh(bow, {});
  REQUIRE(bow.num_faces() == input.num_faces());
  for (int f = 0; f < bow.num_faces(); ++f) {
    CHECK(bow.corner(f, 0) == input.corner(f, 0));
    const bool same = bow.corner(f, 1) == input.corner(f, 1) && bow.corner(f, 2) == input.corner(f, 2);
    const bool flipped = bow.corner(f, 1) == input.corner(f, 2) && bow.corner(f, 2) == input.corner(f, 1);
    CHECK((same || flipped));
  }
  const MeshReport again = validate_mesh(bow, {});
  CHECK(again.non_manifold_vertices == 0);
  CHECK(again.split_vertices == 0);
}

TEST_CASE("NaN and infinite coordinates are reported, not repaired") {
  for (const char* f : {"topology/nan.obj", "topology/inf.off"}) {
    CAPTURE(f);
    Mesh m = load_mesh(data_path(f));
    MeshReport r = validate_mesh(m, {});
    CHECK(r.non_finite_vertices == 1);
    CHECK_FALSE(r.unfoldable());
    CHECK(r.problem().find("NaN") != std::string::npos);
  }
}

TEST_CASE("repairs: inconsistent and inside-out orientation, degenerate and duplicate faces") {
  const double volume_ref = 6 * 8.0 / 3.0;  // the regular tetrahedron on alternate corners of [-1, 1]^3
  for (const char* f : {"topology/flipped.obj", "topology/inside_out.obj"}) {
    CAPTURE(f);
    Mesh m = load_mesh(data_path(f));
    MeshReport r = validate_mesh(m, {});
    CHECK(r.flipped_faces >= 1);
    CHECK(r.unfoldable());
    CHECK(test::signed_volume6(m) == doctest::Approx(volume_ref));  // now outward
    MeshReport again = validate_mesh(m, {});
    CHECK(again.flipped_faces == 0);  // idempotent
  }
  Mesh d = load_mesh(data_path("topology/degenerate.obj"));
  MeshReport r = validate_mesh(d, {});
  CHECK(r.degenerate_faces == 2);
  CHECK(r.first_degenerate_face == 4);
  CHECK(r.unused_vertices == 1);  // the fifth vertex only the degenerate faces used
  CHECK(d.num_faces() == 4);
  CHECK(d.num_vertices() == 4);
  CHECK(r.unfoldable());
  Mesh dup = load_mesh(data_path("topology/duplicate.obj"));
  r = validate_mesh(dup, {});
  CHECK(r.duplicate_faces == 2);
  CHECK(r.first_duplicate_face == 4);
  // Kept faces keep their input ids.
  CHECK(dup.face_id == std::vector<int>{0, 1, 2, 3});
  CHECK(r.unfoldable());
  // Report-only leaves the mesh alone.
  Mesh untouched = load_mesh(data_path("topology/duplicate.obj"));
  MeshReport ro = validate_mesh(untouched, {false});
  CHECK(ro.duplicate_faces == 2);
  CHECK(untouched.num_faces() == 6);
}

TEST_CASE("report numbers agree with an independent count on a torus") {
  Mesh t = make_torus(3, 1, 20, 8);
  MeshReport r = check(t);
  CHECK(r.vertices == 160);
  CHECK(r.faces == 320);
  CHECK(r.edges == 480);
  CHECK(r.boundary_edges == 0);
  CHECK(r.bbox.max.x() == doctest::Approx(4.0));
  CHECK(r.bbox.max.z() == doctest::Approx(1.0));
}
