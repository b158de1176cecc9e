// Parts thinner than paper folds, cut as one flat sheet: a plate or a flat beam becomes its widest side (every
// face facing one way, the side's area kept, open along its outline); cubes, tubes, thick parts and the rest of
// the model stay as they are.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/generators.h"
#include "mesh_test_util.h"
#include "mesh/generators_more.h"
#include "mesh/thin_parts.h"
#include "mesh/topology.h"

using namespace flowfold;

namespace {

// A box of the given sides (a unit cube scaled), turned about two axes so that no side is axis-aligned.
Mesh turned_box(double x, double y, double z) {
  Mesh m = make_cube(1.0);
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(0.6, Vec3::UnitZ()) * Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized())).toRotationMatrix();
  for (Vec3& p : m.positions) p = turn * Vec3(p.x() * x, p.y() * y, p.z() * z);
  return m;
}

double area(const Mesh& m) { return test::surface_area(m); }
int boundary_edges(const Mesh& m) { return test::boundary_edge_count(m); }

// The largest angle (degrees) between two faces' normals.
double normal_spread(const Mesh& m) {
  double worst = 0;
  for (const Triangle& a : m.faces)
    for (const Triangle& b : m.faces) {
      const double c = face_area_vector(m.positions, a).normalized().dot(face_area_vector(m.positions, b).normalized());
      worst = std::max(worst, std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI);
    }
  return worst;
}

}  // namespace

TEST_CASE("a plate thinner than the limit becomes its widest side") {
  const Mesh plate = turned_box(100, 60, 1);
  ThinPartsReport report;
  const Mesh flat = flatten_thin_parts(plate, 2.0, report);
  CHECK(report.parts == 1);
  CHECK(report.faces_removed == 10);
  CHECK(report.thickest == doctest::Approx(1.0));
  REQUIRE(flat.num_faces() == 2);
  CHECK(area(flat) == doctest::Approx(100 * 60));
  CHECK(normal_spread(flat) < 1e-6);
  CHECK(boundary_edges(flat) == 4);

  SUBCASE("thicker than the limit, it stays a box") {
    const Mesh same = flatten_thin_parts(plate, 0.9, report);
    CHECK(report.parts == 0);
    CHECK(same.num_faces() == 12);
  }
}

TEST_CASE("a flat beam becomes a strip; a cube and a tube stay folded") {
  ThinPartsReport report;
  const Mesh strip = flatten_thin_parts(turned_box(1.0, 1.5, 50), 2.0, report);
  CHECK(report.parts == 1);
  CHECK(area(strip) == doctest::Approx(1.5 * 50));  // the wider of its long sides

  const Mesh cube = flatten_thin_parts(turned_box(1, 1, 1), 2.0, report);
  CHECK(report.parts == 0);  // a side holds a sixth of its area: a lump, not a plate
  CHECK(cube.num_faces() == 12);

  const Mesh tube = make_ellipsoid(2, 25, 0.5, 0.5);  // a closed cigar
  const Mesh same = flatten_thin_parts(tube, 2.0, report);
  CHECK(report.parts == 0);  // curved all round: no flat side
  CHECK(same.num_faces() == tube.num_faces());
}

TEST_CASE("only the thin parts of a model are flattened") {
  const Mesh model = side_by_side(turned_box(80, 40, 0.8), make_icosphere(2), Vec3(200, 0, 0));
  ThinPartsReport report;
  const Mesh out = flatten_thin_parts(model, 2.0, report);
  CHECK(report.parts == 1);
  CHECK(out.num_faces() == 2 + make_icosphere(2).num_faces());
  CHECK(area(out) == doctest::Approx(80 * 40 + area(make_icosphere(2))));
  // Deterministic, and a limit of 0 keeps everything.
  ThinPartsReport again;
  CHECK(flatten_thin_parts(model, 2.0, again).faces == out.faces);
  CHECK(flatten_thin_parts(model, 0.0, again).num_faces() == model.num_faces());
  CHECK(again.parts == 0);
}

TEST_CASE("small lumps stay lumps, whatever their principal axes") {
  // A regular tetrahedron's covariance is round: any axis is its thinnest, and one face may lie across it.
  ThinPartsReport report;
  const Mesh tetra = make_tetrahedron();
  CHECK(flatten_thin_parts(tetra, 10.0, report).num_faces() == 4);
  CHECK(report.parts == 0);
}

TEST_CASE("a corner tetrahedron is one-sided: not a plate") {
  // Its slanted face lies across its thinnest axis with 37 % of the area, but nothing faces the other way.
  Mesh corner;
  corner.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  corner.add_face(0, 2, 1);
  corner.add_face(0, 1, 3);
  corner.add_face(0, 3, 2);
  corner.add_face(1, 2, 3);
  ThinPartsReport report;
  CHECK(flatten_thin_parts(corner, 10.0, report).num_faces() == 4);
  CHECK(report.parts == 0);
}

TEST_CASE("members meeting without sharing corners are stitched into one sheet") {
  // A 10 x 10 x 0.5 plate whose top is two members: the left one's edge x = 5 runs past the right one's corner
  // (5, 5), a T-junction as modelled roof trusses have. Flat, the slit would be cut; stitched, the top is one
  // sheet whose outline is the square's six edges.
  Mesh m;
  const double z = 0.5;
  m.positions = {Vec3(0, 0, z),  Vec3(5, 0, z),   Vec3(10, 0, z),  Vec3(10, 10, z), Vec3(5, 10, z), Vec3(0, 10, z),
                 Vec3(5, 5, z),  Vec3(0, 0, 0),   Vec3(10, 0, 0),  Vec3(10, 10, 0), Vec3(0, 10, 0)};
  enum { t0, t1, t2, t3, t4, t5, mid, b0, b2, b3, b5 };
  const int faces[][3] = {{t0, t1, t4}, {t0, t4, t5},                          // left member
                          {t1, t2, mid}, {mid, t2, t3}, {mid, t3, t4},         // right member, corner on x = 5
                          {b0, b3, b2}, {b0, b5, b3},                          // bottom
                          {b0, b2, t1}, {b0, t1, t0}, {b2, t2, t1},            // rim y = 0
                          {b3, b5, t4}, {b3, t4, t3}, {b5, t5, t4},            // rim y = 10
                          {b0, t0, t5}, {b0, t5, b5}, {b2, b3, t3}, {b2, t3, t2}};  // rims x = 0, x = 10
  for (const auto& f : faces) m.add_face(f[0], f[1], f[2]);
  REQUIRE(boundary_edges(m) == 3);  // the slit: (5,0)-(5,10) on one side, (5,0)-(5,5)-(5,10) on the other
  ThinPartsReport report;
  const Mesh flat = flatten_thin_parts(m, 1.0, report);
  CHECK(report.parts == 1);
  CHECK(flat.num_faces() == 6);  // the left member's face along x = 5 split at (5, 5)
  CHECK(area(flat) == doctest::Approx(100));
  CHECK(boundary_edges(flat) == 6);
  CHECK(normal_spread(flat) < 1e-6);
}
