#include <doctest/doctest.h>

#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/topology.h"

using namespace flowfold;

TEST_CASE("icosphere topology: closed, every edge shared by two faces, Euler characteristic 2") {
  for (int s = 0; s < 3; ++s) {
    Mesh m = make_icosphere(s);
    Topology t = build_topology(m.num_vertices(), m.faces);
    CHECK(m.num_faces() == 20 * (1 << (2 * s)));
    for (const Edge& e : t.edges) CHECK(e.sides.size() == 2);
    CHECK(m.num_vertices() - t.num_edges() + m.num_faces() == 2);
    std::vector<int> comp;
    CHECK(face_components(t, comp) == 1);
    for (int f = 0; f < m.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        int n = t.neighbor[f][k];
        REQUIRE(n >= 0);
        CHECK(t.neighbor[n][t.neighbor_edge[f][k]] == f);
      }
  }
}

TEST_CASE("torus has Euler characteristic 0, open cylinder has boundary edges") {
  Mesh torus = make_torus(2, 0.5, 12, 8);
  Topology t = build_topology(torus.num_vertices(), torus.faces);
  CHECK(torus.num_vertices() - t.num_edges() + torus.num_faces() == 0);
  Mesh cyl = make_open_cylinder(1, 2, 10, 3);
  Topology c = build_topology(cyl.num_vertices(), cyl.faces);
  int boundary = 0;
  for (const Edge& e : c.edges) boundary += e.sides.size() == 1;
  CHECK(boundary == 20);
}

TEST_CASE("component_counts: V, E, F and the Euler characteristic of each component") {
  // A sphere (2), a torus (0) and an open cylinder (0: an annulus), in that face order.
  const Mesh sphere = make_icosphere(1), torus = make_torus(2, 0.5, 12, 8), cyl = make_open_cylinder(1, 2, 10, 3);
  const Mesh all = side_by_side(side_by_side(sphere, torus, Vec3(5, 0, 0)), cyl, Vec3(10, 0, 0));
  const Topology t = build_topology(all.num_vertices(), all.faces);
  std::vector<int> comp;
  REQUIRE(face_components(t, comp) == 3);
  const std::vector<ComponentCounts> counts = component_counts(all.faces, t, comp, 3);
  const Mesh* parts[3] = {&sphere, &torus, &cyl};
  for (int c = 0; c < 3; ++c) {
    const Topology own = build_topology(parts[c]->num_vertices(), parts[c]->faces);
    CHECK(counts[c].faces == parts[c]->num_faces());
    CHECK(counts[c].vertices == parts[c]->num_vertices());
    CHECK(counts[c].edges == own.num_edges());
  }
  CHECK(counts[0].euler() == 2);
  CHECK(counts[1].euler() == 0);
  CHECK(counts[2].euler() == 0);
}

TEST_CASE("generated closed meshes are outward oriented (positive signed volume)") {
  for (const Mesh& m : {make_icosphere(2), make_cube(2.0), make_tetrahedron(), make_torus(2, 0.5, 12, 8)}) {
    double volume = 0;
    for (const auto& f : m.faces) volume += m.positions[f[0]].dot(m.positions[f[1]].cross(m.positions[f[2]])) / 6.0;
    CHECK(volume > 0);
  }
}

TEST_CASE("spiked tetrahedron: 36 faces, closed genus 0, outward, negative angle deficit at spike bases") {
  Mesh m = make_spiked_tetrahedron(2.0);
  Topology t = build_topology(m.num_vertices(), m.faces);
  CHECK(m.num_faces() == 36);
  CHECK(m.num_vertices() == 20);
  for (const Edge& e : t.edges) CHECK(e.sides.size() == 2);
  CHECK(m.num_vertices() - t.num_edges() + m.num_faces() == 2);
  double volume = 0;
  for (const auto& f : m.faces) volume += m.positions[f[0]].dot(m.positions[f[1]].cross(m.positions[f[2]])) / 6.0;
  CHECK(volume > 0);
  // The angle sum at each inner (spike base) vertex exceeds 2π: negative curvature.
  std::vector<double> angle_sum(m.num_vertices(), 0.0);
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = m.positions[f[k]], u = m.positions[f[(k + 1) % 3]] - p, v = m.positions[f[(k + 2) % 3]] - p;
      angle_sum[f[k]] += std::acos(u.normalized().dot(v.normalized()));
    }
  for (int v = 4; v < 20; ++v)
    if ((v - 4) % 4 != 3) CHECK(angle_sum[v] > 2 * M_PI);
}
