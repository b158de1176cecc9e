// validate_mesh walks the orientation once on a surface without conflicts (the walk that looks for cuts is
// reused by the orientation repair): the repaired faces must be those of an independent reference, the
// generator's own outward faces.
#include <doctest/doctest.h>

#include <utility>

#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/validate.h"
#include "mesh_test_util.h"

using namespace flowfold;
using flowfold::test::canonical_triangles;

namespace {

// `mesh` with the faces f where pick(f) reversed.
template <class Pick>
Mesh with_flipped(const Mesh& mesh, Pick pick, int& flipped) {
  Mesh m = mesh;
  flipped = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    if (pick(f)) {
      std::swap(m.faces[f][1], m.faces[f][2]);
      ++flipped;
    }
  return m;
}

// `mesh` with every face reversed (the other consistent orientation).
Mesh reversed(const Mesh& mesh) {
  int n = 0;
  return with_flipped(mesh, [](int) { return true; }, n);
}

}  // namespace

TEST_CASE("orientation repair: consistent meshes stay as they are, flipped faces come back to the reference") {
  struct Case {
    const char* name;
    Mesh mesh;
    bool closed;
  };
  std::vector<Case> cases;
  cases.push_back({"sphere", make_icosphere(2), true});
  cases.push_back({"torus", make_torus(2, 0.5, 16, 8), true});
  cases.push_back({"two spheres", make_two_spheres(1), true});
  cases.push_back({"open cylinder", make_open_cylinder(1, 2, 12, 3), false});
  for (const Case& c : cases) {
    CAPTURE(c.name);
    const auto reference = canonical_triangles(c.mesh);
    // Consistently oriented: nothing flipped, the faces unchanged, face for face.
    Mesh same = c.mesh;
    const MeshReport r0 = validate_mesh(same, {});
    CHECK(r0.flipped_faces == 0);
    CHECK(r0.orientation_cuts == 0);
    CHECK(same.faces == c.mesh.faces);
    // A minority of faces reversed: exactly those come back.
    int flipped = 0;
    Mesh some = with_flipped(c.mesh, [](int f) { return f % 7 == 3; }, flipped);
    REQUIRE(flipped > 0);
    const MeshReport r1 = validate_mesh(some, {});
    CHECK(r1.flipped_faces == flipped);
    CHECK(r1.orientable);
    CHECK(r1.orientation_cuts == 0);
    CHECK(canonical_triangles(some) == reference);
    // A majority reversed: a closed surface comes back outward (the reference); an open one takes the
    // majority's orientation, which is the reference reversed.
    Mesh most = with_flipped(c.mesh, [](int f) { return f % 7 != 3; }, flipped);
    const MeshReport r2 = validate_mesh(most, {});
    CHECK(r2.flipped_faces == (c.closed ? flipped : c.mesh.num_faces() - flipped));
    CHECK(canonical_triangles(most) == (c.closed ? reference : canonical_triangles(reversed(c.mesh))));
    // Validating the repaired mesh again changes nothing.
    Mesh again = some;
    CHECK(validate_mesh(again, {}).flipped_faces == 0);
    CHECK(again.faces == some.faces);
  }
}

TEST_CASE("orientation repair beside an orientation cut: the sphere's flipped faces still come back") {
  // The Möbius strip is cut (so the walk runs again on the new topology); the sphere's faces are repaired.
  const Mesh sphere = make_icosphere(1);
  const Mesh mobius = make_mobius_strip(12);
  int flipped = 0;
  const Mesh bad_sphere = with_flipped(sphere, [](int f) { return f % 5 == 1; }, flipped);
  Mesh both = side_by_side(mobius, bad_sphere, Vec3(5, 0, 0));
  const MeshReport r = validate_mesh(both, {});
  CHECK(r.orientation_cuts > 0);
  CHECK(r.non_orientable_components == 1);
  CHECK(r.orientable);
  REQUIRE(both.num_faces() == mobius.num_faces() + sphere.num_faces());
  // The sphere's faces come after the strip's (side_by_side appends); compare their corner positions.
  Mesh sphere_part;
  sphere_part.positions = both.positions;
  sphere_part.faces.assign(both.faces.begin() + mobius.num_faces(), both.faces.end());
  Mesh moved = sphere;
  for (Vec3& p : moved.positions) p += Vec3(5, 0, 0);
  CHECK(canonical_triangles(sphere_part) == canonical_triangles(moved));
}
