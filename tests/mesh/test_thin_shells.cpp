// Thin-walled parts made from one layer of card: a band of walls keeps its outer skin (the faces that look out,
// their area, no rim, no room side); a solid, a beam, a curved casing and walls thicker than the limit stay.
#include <doctest/doctest.h>

#include <cmath>
#include <numeric>

#include "mesh/generators.h"
#include "mesh/thin_parts.h"
#include "mesh/thin_shells.h"
#include "mesh_test_util.h"

using namespace flowfold;

namespace {

void quad(Mesh& m, int a, int b, int c, int d) {
  m.add_face(a, b, c);
  m.add_face(a, c, d);
}

// A band of `sides` flat walls round the z axis, `height` tall: outer corners at `outer`, inner at `inner` from
// the axis, rims on top and below; closed, normals outward. Four sides of 100 and 96 make square walls 2 thick.
Mesh wall_band(int sides, double outer, double inner, double height) {
  Mesh m;
  for (double z : {0.0, height})
    for (double r : {outer, inner})
      for (int k = 0; k < sides; ++k) {
        const double a = (k + 0.5) * 2 * M_PI / sides;
        m.positions.push_back(Vec3(r * std::cos(a), r * std::sin(a), z));
      }
  auto at = [&](int level, int ring, int k) { return (2 * level + ring) * sides + (k % sides); };
  for (int k = 0; k < sides; ++k) {
    quad(m, at(0, 0, k), at(0, 0, k + 1), at(1, 0, k + 1), at(1, 0, k));  // outer wall
    quad(m, at(0, 1, k + 1), at(0, 1, k), at(1, 1, k), at(1, 1, k + 1));  // inner wall, facing the axis
    quad(m, at(1, 0, k), at(1, 0, k + 1), at(1, 1, k + 1), at(1, 1, k));  // top rim
    quad(m, at(0, 0, k), at(0, 1, k), at(0, 1, k + 1), at(0, 0, k + 1));  // bottom rim
  }
  return m;
}

std::vector<int> all_faces(const Mesh& m) {
  std::vector<int> f(m.num_faces());
  std::iota(f.begin(), f.end(), 0);
  return f;
}

double signed_volume(const Mesh& m) {
  double v = 0;
  for (const Triangle& t : m.faces) v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6;
  return v;
}

double area_of(const Mesh& m, const std::vector<int>& faces) {
  double a = 0;
  for (int f : faces) a += face_area(m.positions, m.faces[f]);
  return a;
}

}  // namespace

TEST_CASE("a band of thin walls keeps its outer skin") {
  const double corner = 50 * std::sqrt(2.0), inner = 48 * std::sqrt(2.0);  // square walls 100 wide, 2 thick
  const Mesh band = wall_band(4, corner, inner, 60);
  REQUIRE(signed_volume(band) > 0);
  double thickness = 0;
  const std::vector<int> skin = outer_skin(band, all_faces(band), 3.0, &thickness);
  REQUIRE(skin.size() == 8);
  CHECK(area_of(band, skin) == doctest::Approx(4 * 100 * 60));
  CHECK(thickness == doctest::Approx(2.0));
  for (int f : skin) {
    const Vec3 n = face_area_vector(band.positions, band.faces[f]).normalized();
    const Triangle& t = band.faces[f];
    const Vec3 centroid = (band.positions[t[0]] + band.positions[t[1]] + band.positions[t[2]]) / 3;
    CHECK(std::abs(n.z()) < 1e-9);                              // a wall, not a rim
    CHECK(n.dot(Vec3(centroid.x(), centroid.y(), 0)) > 0);    // looking away from the room
  }
  CHECK(outer_skin(band, all_faces(band), 3.0) == skin);  // deterministic

  SUBCASE("walls thicker than the limit stay") { CHECK(outer_skin(band, all_faces(band), 1.5).empty()); }
}

TEST_CASE("solids, beams and curved casings are not thin-walled") {
  SUBCASE("a solid cube") {
    const Mesh cube = make_cube(50);
    CHECK(outer_skin(cube, all_faces(cube), 3.0).empty());
  }
  SUBCASE("a beam 2 x 2 x 100: each side faces its own mantle") {
    Mesh beam = make_cube(1);
    for (Vec3& p : beam.positions) p = Vec3(2 * p.x(), 2 * p.y(), 100 * p.z());
    CHECK(outer_skin(beam, all_faces(beam), 3.0).empty());
  }
  SUBCASE("a round casing 2 thick bends smoothly: left as it is") {
    const Mesh casing = wall_band(32, 50, 48, 60);
    CHECK(outer_skin(casing, all_faces(casing), 3.0).empty());
    SUBCASE("unless it is one sheet modelled on both faces") {
      const Mesh sheet = wall_band(32, 50, 49.9, 60);
      const std::vector<int> skin = outer_skin(sheet, all_faces(sheet), 3.0);
      CHECK(skin.size() == 64);
      CHECK(area_of(sheet, skin) == doctest::Approx(32 * 2 * 50 * std::sin(M_PI / 32) * 60));
    }
  }
}

TEST_CASE("flatten_thin_parts keeps a thin-walled part's outer skin and leaves the rest of the model") {
  Mesh model = wall_band(4, 50 * std::sqrt(2.0), 48 * std::sqrt(2.0), 60);
  const Mesh cube = make_cube(20);
  const int offset = model.num_vertices();
  for (const Vec3& p : cube.positions) model.positions.push_back(p + Vec3(200, 0, 0));
  for (const Triangle& t : cube.faces) model.add_face(t[0] + offset, t[1] + offset, t[2] + offset);
  ThinPartsReport report;
  const Mesh out = flatten_thin_parts(model, 3.0, report);
  CHECK(report.parts == 0);
  CHECK(report.shells == 1);
  CHECK(report.faces_removed == 32 - 8);
  CHECK(report.thickest == doctest::Approx(2.0));
  REQUIRE(out.num_faces() == 8 + 12);
  CHECK(test::surface_area(out) == doctest::Approx(4 * 100 * 60 + 6 * 20 * 20));
  CHECK(test::boundary_edge_count(out) == 8);  // the skin is open along its top and bottom
}
