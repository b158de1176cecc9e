#include <doctest/doctest.h>

#include <algorithm>

#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/generators.h"
#include "mesh/topology.h"

using namespace flowfold;

namespace {
struct Shape {
  int euler, boundary_edges, non_manifold_edges;
};
Shape shape_of(const Mesh& m) {
  const Topology t = build_topology(m.num_vertices(), m.faces);
  Shape s{m.num_vertices() - t.num_edges() + m.num_faces(), 0, 0};
  for (const Edge& e : t.edges) {
    s.boundary_edges += e.sides.size() == 1;
    s.non_manifold_edges += e.sides.size() > 2;
  }
  return s;
}
}  // namespace

TEST_CASE("decimation keeps manifoldness and genus and hits the face count within 1%") {
  for (int target : {100, 200, 400, 1000, 2000}) {
    for (const Mesh& m : {make_icosphere(4), make_torus(2.0, 0.6, 60, 30), make_ellipsoid(4, 2.0, 1.0, 0.5)}) {
      CAPTURE(target);
      const Shape before = shape_of(m);
      const Mesh d = decimate_mesh(m, {target});
      const Shape after = shape_of(d);
      CHECK(std::abs(d.num_faces() - target) <= std::max(1, target / 100));
      CHECK(after.euler == before.euler);
      CHECK(after.boundary_edges == 0);
      CHECK(after.non_manifold_edges == 0);
      for (int f = 0; f < d.num_faces(); ++f) CHECK(d.face_id[f] == f);
      // Every face keeps a positive area (no collapsed slivers of zero area).
      for (const Triangle& t : d.faces) CHECK(face_area(d.positions, t) > 0.0);
    }
  }
}

TEST_CASE("decimation: too small a target is refused; a small mesh is returned as it is") {
  CHECK_THROWS_AS(decimate_mesh(make_icosphere(2), {2}), UsageError);
  const Mesh small = make_icosphere(1);
  const Mesh same = decimate_mesh(small, {1000});
  CHECK(same.num_faces() == small.num_faces());
  CHECK(same.positions == small.positions);
}

TEST_CASE("decimation with max_aspect leaves no triangle longer than max_aspect times its height") {
  // A stretched ellipsoid: plain quadric collapses along its long axis make long thin triangles.
  const Mesh mesh = make_ellipsoid(4, 3.0, 1.0, 0.5);  // 5 120 faces
  auto slivers = [](const Mesh& m, double limit, double& worst) {
    int n = 0;
    worst = 0;
    for (const Triangle& t : m.faces) {
      double longest = 0;
      for (int k = 0; k < 3; ++k)
        longest = std::max(longest, (m.positions[t[(k + 1) % 3]] - m.positions[t[k]]).norm());
      const double height = 2 * face_area(m.positions, t) / longest;  // over the longest edge
      const double aspect = longest / height;
      worst = std::max(worst, aspect);
      n += aspect > limit;
    }
    return n;
  };
  DecimateOptions o;
  o.target_faces = 300;
  o.best_effort = true;
  double worst_plain = 0, worst_kept = 0;
  const int plain = slivers(decimate_mesh(mesh, o), 15, worst_plain);
  o.max_aspect = 15;
  const Mesh kept = decimate_mesh(mesh, o);
  const int fewer = slivers(kept, 15, worst_kept);
  MESSAGE("slivers over 15: " << plain << " -> " << fewer << ", worst " << worst_plain << " -> " << worst_kept);
  CHECK(plain > 0);
  CHECK(fewer < plain);
  CHECK(worst_kept <= 15 * 1.001);  // the input's triangles are all rounder than that
  CHECK(kept.num_faces() <= 1.3 * 300);  // it still decimates
  const Topology topo = build_topology(kept.num_vertices(), kept.faces);
  for (const Edge& e : topo.edges) CHECK(e.sides.size() == 2);
}

namespace {

// `mesh` with face f split at its centroid into three, `times` times over the newest of them: a knot of
// tiny faces among ordinary ones, as a scan's crumpled bits leave after decimation.
Mesh with_knot(Mesh mesh, int f, int times) {
  for (int i = 0; i < times; ++i) {
    const Triangle t = mesh.faces[f];
    const int c = mesh.num_vertices();
    mesh.positions.push_back((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
    mesh.faces[f] = {t[0], t[1], c};
    mesh.add_face(t[1], t[2], c);
    mesh.add_face(t[2], t[0], c);
  }
  return mesh;
}

int edges_under(const Mesh& mesh, double length) {
  int n = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) n += (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm() < length;
  return n;
}

}  // namespace

TEST_CASE("the short-edge pass collapses a knot of tiny faces the quadric collapses leave, keeping the genus") {
  const Mesh knotted = with_knot(make_icosphere(2), 7, 6);  // 320 faces + 12 in the knot
  DecimateOptions o;
  o.target_faces = knotted.num_faces() - 2;
  o.best_effort = true;
  o.max_aspect = 15;
  const Mesh plain = decimate_mesh(knotted, o);
  const double median = median_edge_length(plain);
  REQUIRE(edges_under(plain, 0.25 * median) > 0);  // the quadric collapses keep most of the knot
  o.short_edge_fraction = 0.25;
  const Mesh thinned = decimate_mesh(knotted, o);
  CHECK(edges_under(thinned, 0.25 * median) == 0);
  CHECK(thinned.num_faces() < plain.num_faces());
  const Topology topo = build_topology(thinned.num_vertices(), thinned.faces);
  int boundary = 0;
  for (const Edge& e : topo.edges) boundary += e.sides.size() != 2;
  CHECK(boundary == 0);
  CHECK(thinned.num_vertices() - topo.num_edges() + thinned.num_faces() == 2);  // still a sphere
}

TEST_CASE("the short-edge pass runs on a mesh already at its target count") {
  // The main job's third decimation of a round asks for the count the round has: the pass must still run
  // (it was skipped, and openscad's wing kept its 0.4 mm edges).
  const Mesh knotted = with_knot(make_icosphere(2), 7, 6);
  const double median = median_edge_length(knotted);
  REQUIRE(edges_under(knotted, 0.25 * median) > 0);
  DecimateOptions o;
  o.target_faces = knotted.num_faces();
  o.best_effort = true;
  o.max_aspect = 15;
  o.short_edge_fraction = 0.25;
  const Mesh thinned = decimate_mesh(knotted, o);
  CHECK(edges_under(thinned, 0.25 * median_edge_length(thinned)) == 0);
  CHECK(thinned.num_faces() < knotted.num_faces());
  const Topology topo = build_topology(thinned.num_vertices(), thinned.faces);
  CHECK(thinned.num_vertices() - topo.num_edges() + thinned.num_faces() == 2);
  o.short_edge_fraction = 0;
  CHECK(decimate_mesh(knotted, o).num_faces() == knotted.num_faces());  // without the pass: a copy
}
