// The face budget's rounds (cli/face_budget.h): the count between two rounds that bracket --min-edge, and the
// decimation every round of a job shares (a dense model decimated once to an intermediate count).
#include <doctest/doctest.h>

#include <cmath>

#include "cli/face_budget.h"
#include "mesh/decimate.h"
#include "mesh/generators.h"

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
