#include <doctest/doctest.h>

#include "core/random.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/topology.h"
#include "unfold/hard_meshes.h"
#include "unfold/initial_tree.h"
#include "unfold/overlap_index.h"
#include "unfold/tabu.h"
#include "unfold/unfold_tree.h"
#include "support/tree_moves.h"

using namespace flowfold;
using flowfold::test::random_move;
using flowfold::test::random_swap;

namespace {

void random_moves_match_brute_force(const Mesh& mesh, int moves, std::uint64_t seed, bool expect_overlaps = true) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> component;
  face_components(topo, component);
  Rng rng(seed);
  UnfoldTree tree(mesh, topo, steepest_edge_tree(mesh, topo, random_direction(rng)));
  std::vector<int> all(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) all[f] = f;
  OverlapIndex index(all, tree.all_corners(), component, mean_edge_length(mesh));
  REQUIRE(index.total() == count_overlaps_brute_force(tree.all_corners(), component));
  int done = 0, max_total = 0;
  std::vector<Corners2> placed;
  for (int i = 0; i < moves; ++i) {
    if (rng.below(4) == 0) {
      const int r = static_cast<int>(rng.below(mesh.num_faces()));
      tree.reroot(r);
      if (rng.below(2)) tree.build_order(r);
    }
    int v, k, x;
    if (rng.below(3) == 0) {  // an edge swap: x hinges on its neighbour across k, v is cut from its parent
      if (!random_swap(tree, topo, rng, x, k, v)) continue;
      const std::vector<int> faces = tree.split(v).faces;
      tree.place_swap_until(x, k, placed, [](int, const Corners2&) { return true; });
      index.update(faces, placed);
      tree.commit_swap(x, k, placed);
    } else if (!random_move(tree, topo, rng, v, k)) {
      continue;
    } else if (rng.below(2)) {  // the smaller side moves
      const auto& side = tree.split(v);
      tree.place_split(k, placed);
      const std::vector<int> faces = side.faces;
      index.update(faces, placed);
      tree.commit_split(k, placed);
    } else {  // the subtree moves
      const std::vector<int> moved = tree.reattach(v, k);
      std::vector<Corners2> c;
      for (int f : moved) c.push_back(tree.corners(f));
      index.update(moved, c);
    }
    ++done;
    max_total = std::max(max_total, index.total());
    const int brute = count_overlaps_brute_force(tree.all_corners(), component);
    REQUIRE(index.total() == brute);
    if (i % 50 == 0) {  // per-face counts against brute force too
      for (int f = 0; f < mesh.num_faces(); ++f) {
        int c = 0;
        for (int g = 0; g < mesh.num_faces(); ++g)
          if (g != f && component[g] == component[f] && triangles_overlap(tree.corners(f), tree.corners(g))) ++c;
        REQUIRE(index.count(f) == c);
      }
      for (int f = 0; f < mesh.num_faces(); ++f)
        REQUIRE(index.corners(f) == tree.corners(f));
    }
  }
  CHECK(done > moves / 2);
  INFO("faces ", mesh.num_faces());
  if (expect_overlaps) CHECK(max_total > 0);  // the moves really made overlaps
}

}  // namespace

TEST_CASE("incremental overlap count equals brute force on a grid cube with exact coincidences") {
  // Every coordinate of a grid cube's net is exact: moves make coincident faces, shared corners, collinear
  // edges; the pillow's two layers coincide in 3D.
  random_moves_match_brute_force(make_grid_cube(2), 2000, 3);
  random_moves_match_brute_force(make_pillow(3, 3), 500, 8, false);  // flat folds: never overlaps
}

TEST_CASE("incremental overlap count equals brute force on a spiky sphere") {
  random_moves_match_brute_force(make_spiky_sphere(2, 0.4, 1.5, 9), 1000, 4);
}

TEST_CASE("incremental overlap count equals brute force on two components and a torus") {
  random_moves_match_brute_force(side_by_side(make_icosphere(1), make_pillow(3, 2), Vec3::Zero()), 800, 5);
  random_moves_match_brute_force(make_torus(2.0, 0.6, 12, 6), 800, 6);
}

TEST_CASE("faces far outside the first faces' extent and slivers below float precision are counted exactly") {
  // The index keeps a dense window over where the faces first were and hashes the cells beyond it, and it
  // stores boxes as floats rounded outwards: neither may lose a pair.
  auto tri = [](double x, double y, double s) { return Corners2{Vec2(x, y), Vec2(x + s, y), Vec2(x, y + s)}; };
  std::vector<Corners2> corners;
  for (int i = 0; i < 8; ++i) corners.push_back(tri(0.1 * i, 0.0, 0.1));  // a row of touching triangles
  const std::vector<int> piece(corners.size(), 0);
  std::vector<int> all(corners.size());
  for (size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  OverlapIndex index(all, corners, piece, 0.1);
  CHECK(index.total() == count_overlaps_brute_force(corners, piece));
  Rng rng(11);
  int slivers = 0;
  for (int round = 0; round < 200; ++round) {
    const int f = static_cast<int>(rng.below(corners.size()));
    const int g = static_cast<int>(rng.below(corners.size()));
    // Far away (beyond the window, sometimes far beyond), or onto another face shifted by less than a
    // float's resolution there (a sliver overlap of ~1e-12), or exactly onto it.
    const double far = round % 3 == 0 ? 1.0e4 * (1 + round) : 0.0;
    const double eps = round % 3 == 1 ? 1.0e-12 : 0.0;
    corners[f] = tri(corners[g][0].x() + far + eps, corners[g][0].y() - 0.1 + eps, 0.1);
    index.update({f}, {corners[f]});
    REQUIRE(index.total() == count_overlaps_brute_force(corners, piece));
    if (eps > 0.0 && f != g) slivers += index.count(f) > 0;
  }
  CHECK(slivers > 20);  // the sliver overlaps were really made (and found)
}
