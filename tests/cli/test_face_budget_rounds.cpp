// The face budget's rounds (cli/face_budget.h): the count between two rounds that bracket --min-edge, and the
// decimation every round of a job shares (a dense model decimated once to an intermediate count).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cli/face_budget.h"
#include "mesh/decimate.h"
#include "mesh/generators.h"
#include "mesh/sub_mesh.h"

using namespace flowfold;
using namespace flowfold::cli;

TEST_CASE("interpolated_face_count: a secant in log-log between two rounds that bracket --min-edge") {
  // Edges exactly as one over the square root of the face count: 400 faces at 6 mm, 100 at 12 mm. The aim is
  // 1.08 x 8 mm, which that law reaches at 400 * (6 / 8.64)^2 faces.
  const int n = interpolated_face_count(400, 6.0, 100, 12.0, 8.0);
  CHECK(std::abs(n - 400 * std::pow(6.0 / 8.64, 2)) <= 1.0);
  // A steeper law (the fitted scale grew as faces went): the count stays between the rounds.
  const int steep = interpolated_face_count(451, 5.9, 165, 10.36, 8.0);
  CHECK(steep > 165);
  CHECK(steep < 451);
  // No bracket: both short, both past, or the counts in the wrong order.
  CHECK(interpolated_face_count(400, 6.0, 100, 7.5, 8.0) == 0);
  CHECK(interpolated_face_count(400, 8.5, 100, 12.0, 8.0) == 0);
  CHECK(interpolated_face_count(100, 6.0, 400, 12.0, 8.0) == 0);
  // Edges that do not grow as faces go give no count rather than a wild one.
  CHECK(interpolated_face_count(400, 6.0, 400, 12.0, 8.0) == 0);
}

TEST_CASE("apply_face_budget: a dense model is decimated once to an intermediate count every round starts from") {
  Mesh dense = make_icosphere(6);  // 81 920 faces
  REQUIRE(dense.num_faces() > 40000);
  FaceBudgetOptions o;
  o.faces = "300";
  LayoutOptions layout;
  DecimationSource shared;
  FaceBudgetReport first, second;
  const Mesh a = apply_face_budget(dense, o, layout, first, shared);
  CHECK(shared.ready);
  CHECK(shared.mesh.num_faces() <= 20000 * 1.05);   // max(20 000, 8 x 300)
  CHECK(shared.mesh.num_faces() >= 20000 * 0.95);
  CHECK(std::abs(a.num_faces() - 300) <= 0.05 * 300);
  CHECK(first.from == dense.num_faces());
  CHECK(first.to == a.num_faces());
  // A second round with another count starts from the shared mesh, and is what a direct decimation of the
  // shared mesh gives (same faces, same corners): deterministic.
  o.faces = "500";
  const Mesh b = apply_face_budget(dense, o, layout, second, shared);
  CHECK(std::abs(b.num_faces() - 500) <= 0.05 * 500);
  CHECK(second.from == dense.num_faces());
  DecimationSource again;
  FaceBudgetReport third;
  const Mesh c = apply_face_budget(dense, o, layout, third, again);  // a fresh source: shared made for 500
  CHECK(std::abs(c.num_faces() - b.num_faces()) <= 0.05 * 500);
  // The decimated surface stays a closed sphere: Euler characteristic 2, every face of the sphere's size.
  CHECK(b.num_vertices() - 3 * b.num_faces() / 2 + b.num_faces() == 2);
}

TEST_CASE("apply_face_budget: the size suggested for more detail grows the side that is printed largest") {
  // A lens 20 units across and 1 high, fitted to the page: "--height" would name its 1-unit side, so a larger
  // print reads as "--height 10mm". Its longest side is what a larger print grows.
  const Mesh lens = make_ellipsoid(4, 10.0, 0.5, 10.0);
  FaceBudgetOptions o;
  o.faces = "auto";
  o.min_edge = 20.0;  // far past the lens's edges at A4: decimated, so a suggestion is made
  LayoutOptions layout;
  DecimationSource shared;
  FaceBudgetReport report;
  apply_face_budget(lens, o, layout, report, shared);
  REQUIRE(report.decimated);
  const std::string detail = more_detail(report, layout, Vec3(20, 1, 20), report.expected_scale);
  INFO(detail);
  REQUIRE(detail.rfind("--longest ", 0) == 0);
  const double mm = std::stod(detail.substr(10));
  CHECK(mm > 20.0 * report.expected_scale);  // larger than the lens prints now
  // At the scale the layout found, not the one the decimation assumed.
  CHECK(std::stod(more_detail(report, layout, Vec3(20, 1, 20), 3.0).substr(10)) >= 20.0 * 3.0);
  // An upright one keeps "--height".
  const Mesh post = make_ellipsoid(4, 1.0, 10.0, 1.0);
  DecimationSource other;
  apply_face_budget(post, o, layout, report, other);
  REQUIRE(report.decimated);
  CHECK(more_detail(report, layout, Vec3(2, 20, 2), report.expected_scale).rfind("--height ", 0) == 0);
}

TEST_CASE("apply_face_budget: a small part whose seams hold its faces is decimated alone towards --min-edge") {
  // A sphere 200 mm across and one 12 mm across at 1 mm per unit. Every edge of the small one is a UV seam
  // (a chart per face, as some exporters write), so decimated with the large one it keeps all 320 faces
  // and its edges of 2 mm, as assimp's spider.obj kept 22 faces on each eye.
  Mesh model = make_icosphere(4);
  for (Vec3& p : model.positions) p *= 100.0;
  model.corner_uv.assign(model.num_faces(), {Eigen::Vector2f(0, 0), Eigen::Vector2f(0, 0), Eigen::Vector2f(0, 0)});
  Mesh small = make_icosphere(2);
  for (Vec3& p : small.positions) p = p * 6.0 + Vec3(300, 0, 0);
  for (int f = 0; f < small.num_faces(); ++f)
    small.corner_uv.push_back({Eigen::Vector2f(f, 0), Eigen::Vector2f(f, 0.5f), Eigen::Vector2f(f, 1)});
  const int big_faces = model.num_faces();
  append_faces(model, small);
  FaceBudgetOptions o;
  o.faces = "auto";
  LayoutOptions layout;
  layout.size_mode = SizeMode::Scale;
  layout.size = 1.0;
  DecimationSource shared;
  FaceBudgetReport report;
  const Mesh out = apply_face_budget(model, o, layout, report, shared);
  REQUIRE(report.decimated);
  std::vector<int> small_faces;
  std::vector<double> lengths;
  for (int f = 0; f < out.num_faces(); ++f) {
    if (out.corner(f, 0).x() < 200) continue;
    small_faces.push_back(f);
    for (int k = 0; k < 3; ++k) lengths.push_back((out.corner(f, (k + 1) % 3) - out.corner(f, k)).norm());
    // Its corners keep UVs of its own faces (a face index in u, a corner's v), not the large sphere's.
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2f uv = out.corner_uv[f][k];
      CHECK(uv.x() == std::round(uv.x()));
      CHECK(uv.x() < small.num_faces());
      CHECK((uv.y() == 0 || uv.y() == 0.5f || uv.y() == 1));
    }
  }
  INFO("small part: " << small_faces.size() << " faces");
  CHECK(small_faces.size() >= 4);
  CHECK(small_faces.size() <= 40);
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  CHECK(lengths[lengths.size() / 2] >= 0.5 * o.min_edge);
  // The large sphere is decimated as before, with the rest.
  CHECK(out.num_faces() - static_cast<int>(small_faces.size()) < big_faces);
  CHECK(out.num_vertices() - 3 * out.num_faces() / 2 + out.num_faces() == 4);  // two closed spheres
}
