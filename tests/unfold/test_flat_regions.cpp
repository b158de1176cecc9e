#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numeric>

#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "core/random.h"
#include "mesh/topology.h"
#include "unfold/cut_figures.h"
#include "unfold/flat_regions.h"
#include "unfold/initial_tree.h"
#include "unfold/net_check.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A closed prism over a regular n-gon, each cap a fan from one corner (as CAD and OpenSCAD exports
// triangulate them: long slivers), each side a quad split into two triangles.
Mesh make_fan_prism(int n, double radius, double height) {
  Mesh m;
  for (int z = 0; z < 2; ++z)
    for (int i = 0; i < n; ++i)
      m.positions.emplace_back(radius * std::cos(2 * kPi * i / n), radius * std::sin(2 * kPi * i / n), z * height);
  for (int i = 1; i + 1 < n; ++i) m.add_face(0, i + 1, i);              // bottom, facing -z
  for (int i = 1; i + 1 < n; ++i) m.add_face(n, n + i, n + i + 1);      // top, facing +z
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.add_face(i, j, n + j);
    m.add_face(i, n + j, n + i);
  }
  return m;
}

// A flat hexagon: six triangles around a centre vertex in the plane z = 0 (an open mesh).
Mesh make_flat_fan() {
  Mesh m;
  m.positions.emplace_back(0, 0, 0);
  for (int i = 0; i < 6; ++i) m.positions.emplace_back(std::cos(kPi * i / 3), std::sin(kPi * i / 3), 0.0);
  for (int i = 0; i < 6; ++i) m.add_face(0, 1 + i, 1 + (i + 1) % 6);
  return m;
}

// An L-shaped extrusion out of voxels: walls made of several coplanar voxel squares.
Mesh make_l_block() {
  const int nx = 3, ny = 2, nz = 2;
  std::vector<char> occ(nx * ny * nz, 0);
  auto at = [&](int x, int y, int z) -> char& { return occ[(z * ny + y) * nx + x]; };
  for (int z = 0; z < nz; ++z) {
    for (int x = 0; x < nx; ++x) at(x, 0, z) = 1;
    at(0, 1, z) = 1;
  }
  return make_voxel_surface(nx, ny, nz, occ);
}

// A genus-1 box: a 4×4×1 slab of voxels with a 2×2 hole through it. A net keeping every flat face whole exists:
// two opposite 2×1 hole walls fold into the top's hole, the other two into the bottom's.
Mesh make_holed_box() {
  std::vector<char> occ(16, 1);
  for (int y = 1; y <= 2; ++y)
    for (int x = 1; x <= 2; ++x) occ[y * 4 + x] = 0;
  return make_voxel_surface(4, 4, 1, occ);
}

struct Solved {
  Net net;
  CutFigures figures;
  std::shared_ptr<const FlatRegions> flat;
};

// Tabu with the flat regions kept whole, the net checked independently (lengths, orientation, exact overlaps).
Solved solve_keeping_flat(const Mesh& mesh, std::uint64_t seed) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  auto flat = std::make_shared<const FlatRegions>(find_flat_regions(mesh, topo));
  TabuOptions o = fast_tabu_options();
  o.seed = seed;
  o.time_limit = 0;
  o.max_iterations = 200000;
  o.flat = flat;
  TabuResult r = tabu_unfold(mesh, topo, o);
  REQUIRE(r.overlap_free);
  r.net.face_region = flat->region;
  r.net.flat_length_error = flat->max_length_error;
  const NetCheck c = check_net(mesh, topo, r.net);
  CHECK_MESSAGE(c.ok, (c.problems.empty() ? "" : c.problems[0]));
  CHECK(c.overlaps == 0);
  CHECK(c.mirrored == 0);
  return {r.net, cut_figures(mesh, topo, r.net), flat};
}

// Every face of each region lies within the tolerance of the region's plane: its normal within the angle.
void check_regions_planar(const Mesh& mesh, const FlatRegions& flat, double angle_deg) {
  const double c = std::cos(angle_deg * kPi / 180.0);
  for (const FlatRegion& r : flat.regions)
    for (int f : r.faces) {
      const Vec3 n = face_area_vector(mesh.positions, mesh.faces[f]).normalized();
      CHECK(n.dot(r.normal) >= c * (1 - 1e-12));
    }
}

}  // namespace

TEST_CASE("flat regions: a triangulated cube has six squares of two triangles") {
  const Mesh cube = make_cube(2.0);
  const Topology topo = build_topology(cube.num_vertices(), cube.faces);
  const FlatRegions flat = find_flat_regions(cube, topo);
  REQUIRE(flat.regions.size() == 6);
  int locked = 0;
  for (const FlatRegion& r : flat.regions) {
    CHECK(r.faces.size() == 2);
    CHECK(std::abs(r.area - 4.0) < 1e-12);
  }
  for (const auto& l : flat.locked) locked += l[0] + l[1] + l[2];
  CHECK(locked == 12);  // one diagonal per square, seen from both sides
  CHECK(flat.max_length_error < 1e-15);
}

TEST_CASE("flat regions: the cube unfolds into six whole squares, 7 glued edges, for every seed") {
  const Mesh cube = make_cube(2.0);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Solved s = solve_keeping_flat(cube, seed);
    CHECK(s.net.pieces.size() == 1);
    CHECK(s.figures.faces == 6);
    CHECK(s.figures.flat_faces == 6);
    CHECK(s.figures.glued_edges == 7);
    CHECK(s.figures.flat_cuts == 0);
    CHECK(std::abs(s.figures.cut_length - 7 * 2.0) < 1e-9);
    // Each square is one rigid piece of paper: its diagonal is a hinge, its two triangles together a 2×2 square.
    for (int f = 0; f < cube.num_faces(); ++f)
      if (s.net.parent[f] >= 0 && s.flat->same_region(f, s.net.parent[f])) {
        const auto& a = s.net.corners[f];
        const auto& b = s.net.corners[s.net.parent[f]];
        double area = 0;
        for (const auto& c : {a, b}) area += 0.5 * std::abs((c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x());
        CHECK(std::abs(area - 4.0) < 1e-9);
      }
  }
}

TEST_CASE("flat regions: prisms with fan caps, an L-shaped block and a genus-2 slab have no cut inside a flat face") {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("triangular prism", make_fan_prism(3, 1.0, 2.0));
  meshes.emplace_back("hexagonal prism", make_fan_prism(6, 1.0, 0.5));
  meshes.emplace_back("cylinder with fan caps", make_fan_prism(32, 1.0, 1.5));
  meshes.emplace_back("L block", make_l_block());
  meshes.emplace_back("box with a hole", make_holed_box());
  for (const auto& [name, mesh] : meshes) {
    CAPTURE(name);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Solved s = solve_keeping_flat(mesh, seed);
      CHECK(s.figures.flat_cuts == 0);
      CHECK(s.figures.flat_cut_length == 0.0);
      check_regions_planar(mesh, *s.flat, 1.0);
    }
  }
  // The numbers of faces a builder counts: a prism over an n-gon has n + 2.
  const Mesh prism = make_fan_prism(32, 1.0, 1.5);
  const Topology topo = build_topology(prism.num_vertices(), prism.faces);
  const FlatRegions flat = find_flat_regions(prism, topo);
  CHECK(flat.regions.size() == 34);
  // The double torus's top and bottom are each one face with two holes (15 - 2 voxel squares).
  const Mesh slab = make_double_torus();
  const FlatRegions slab_flat = find_flat_regions(slab, build_topology(slab.num_vertices(), slab.faces));
  int big = 0;
  for (const FlatRegion& r : slab_flat.regions) big += r.faces.size() == 26;
  CHECK(big == 2);
}

TEST_CASE("flat regions: a smooth sphere is not merged into flat faces") {
  for (int sub : {2, 3, 4}) {
    const Mesh sphere = make_icosphere(sub);
    const Topology topo = build_topology(sphere.num_vertices(), sphere.faces);
    const FlatRegions flat = find_flat_regions(sphere, topo);
    CAPTURE(sub);
    check_regions_planar(sphere, flat, 1.0);
    for (const FlatRegion& r : flat.regions) CHECK(r.faces.size() <= 4);
  }
  // A fine cylinder (0.5° per facet): regions may take a few facets, never a wide arc.
  const Mesh fine = make_fan_prism(720, 1.0, 1.0);
  const FlatRegions flat = find_flat_regions(fine, build_topology(fine.num_vertices(), fine.faces));
  check_regions_planar(fine, flat, 1.0);
  for (const FlatRegion& r : flat.regions)
    if (std::abs(r.normal.z()) < 0.5) CHECK(r.faces.size() <= 2 * 5);  // at most 5 facets of 0.5°
}

TEST_CASE("flat regions: a flat fan of six triangles is one face whose last spoke is a closed cut") {
  const Mesh fan = make_flat_fan();
  const Topology topo = build_topology(fan.num_vertices(), fan.faces);
  const FlatRegions flat = find_flat_regions(fan, topo);
  REQUIRE(flat.regions.size() == 1);
  CHECK(flat.regions[0].faces.size() == 6);
  const Solved s = solve_keeping_flat(fan, 1);
  CHECK(s.figures.faces == 1);
  CHECK(s.figures.closed_cuts == 1);
  CHECK(s.figures.glued_edges == 0);
  CHECK(s.figures.cut_length == 0.0);
  // The closed spoke's two sides are the very same doubles (the region is placed as one rigid polygon).
  int exact = 0;
  for (int e = 0; e < topo.num_edges(); ++e)
    if (s.figures.seam[e] == SeamKind::kClosedCut) {
      const auto [f, k] = topo.edges[e].sides[0];
      const auto [g, kg] = topo.edges[e].sides[1];
      exact += s.net.corners[f][k] == s.net.corners[g][(kg + 1) % 3] && s.net.corners[f][(k + 1) % 3] == s.net.corners[g][kg];
    }
  CHECK(exact == 1);
}

TEST_CASE("flat regions: a slightly bent quad of an input polygon stays one face; separate triangles at that bend do not") {
  // Two triangles bent by 2.4° along their shared diagonal: above the 1° per-triangle tolerance.
  Mesh m;
  const double lift = std::tan(1.2 * kPi / 180.0) * std::sqrt(0.5);
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, lift), Vec3(1, 1, 0), Vec3(0, 1, lift)};  // a crease along 0-2
  m.add_face(0, 1, 2);
  m.add_face(0, 2, 3);
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  CHECK(find_flat_regions(m, topo).regions.empty());
  Mesh quad = m;
  quad.face_polygon = {0, 0};  // both triangles of one input quad
  FlatRegionOptions loose;
  loose.polygon_angle_deg = 1.5;
  // Each triangle lies within 1.2° of the quad's mean plane.
  const FlatRegions flat = find_flat_regions(quad, topo, loose);
  REQUIRE(flat.regions.size() == 1);
  CHECK(flat.regions[0].faces.size() == 2);
  CHECK(flat.max_length_error < 1e-3);
}

TEST_CASE("flat regions: with_locked_edges gives a spanning forest holding every locked edge") {
  const Mesh slab = make_double_torus();
  const Topology topo = build_topology(slab.num_vertices(), slab.faces);
  const FlatRegions flat = find_flat_regions(slab, topo);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    const std::vector<int> start = steepest_edge_tree(slab, topo, random_direction(rng));
    const std::vector<int> parent = with_locked_edges(topo, flat, start);
    int roots = 0;
    for (int f = 0; f < slab.num_faces(); ++f) roots += parent[f] < 0;
    CHECK(roots == 1);
    for (int f = 0; f < slab.num_faces(); ++f)
      for (int k = 0; k < 3; ++k)
        if (flat.locked[f][k]) {
          const int g = topo.neighbor[f][k];
          CHECK((parent[f] == g || parent[g] == f));
        }
    CHECK_NOTHROW(make_net(slab, topo, parent));  // a forest of dual edges
  }
}
