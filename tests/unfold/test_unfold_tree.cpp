#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/random.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/topology.h"
#include "unfold/hard_meshes.h"
#include "unfold/initial_tree.h"
#include "unfold/net_check.h"
#include "unfold/unfold_tree.h"
#include "support/tree_moves.h"

using namespace flowfold;

namespace {

// Fresh subtree sizes and pieces from the parent links alone (no use of the tree's own bookkeeping).
void fresh_sizes(const std::vector<int>& parent, std::vector<int>& size, std::vector<int>& root_of) {
  const int n = static_cast<int>(parent.size());
  size.assign(n, 0);
  root_of.assign(n, -1);
  for (int f = 0; f < n; ++f) {
    int last = f;
    for (int g = f; g >= 0; g = parent[g]) {
      ++size[g];  // f lies in the subtree of every face on its way up, itself included
      last = g;
    }
    root_of[f] = last;
  }
}

// The fixture of the tree tests: two pieces, a torus and a spiky sphere side by side, with their topology.
struct TwoPieces {
  const Mesh mesh = side_by_side(make_torus(2.0, 0.6, 12, 6), make_spiky_sphere(2, 0.4, 1.5, 9), Vec3(6, 0, 0));
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const int n = mesh.num_faces();
  /// A Steepest Edge tree along a direction drawn from rng (the tree refers to this fixture's mesh and topology).
  UnfoldTree steepest_tree(Rng& rng) const {
    return UnfoldTree(mesh, topo, steepest_edge_tree(mesh, topo, random_direction(rng)));
  }
};

// The tree's net checked as a spanning forest of dual edges, placed isometrically, hinged exactly and never
// mirrored; a tree carries no overlap count to compare with, so none is counted.
NetCheck check_tree_net(const Mesh& mesh, const Topology& topo, const UnfoldTree& tree) {
  NetCheckOptions no_count;
  no_count.count_overlaps = false;
  return check_net(mesh, topo, tree.to_net(mesh), no_count);
}

}  // namespace

TEST_CASE_FIXTURE(TwoPieces, "subtree sizes and splits kept under reroots, moves and edge swaps equal a fresh computation") {
  Rng rng(11);
  UnfoldTree tree = steepest_tree(rng);
  std::vector<int> size, root_of;
  int moves = 0, swaps = 0;
  for (int step = 0; step < 900; ++step) {
    if (rng.below(3) == 0) tree.reroot(static_cast<int>(rng.below(n)));
    // A random legal move: v onto a neighbour outside its subtree.
    const int v = static_cast<int>(rng.below(n));
    const int k = static_cast<int>(rng.below(3));
    const int q = topo.neighbor[v][k];
    int x, kx, cut;
    if (rng.below(3) == 0 && test::random_swap(tree, topo, rng, x, kx, cut)) {
      std::vector<Corners2> placed;
      tree.split(cut);
      tree.place_swap_until(x, kx, placed, [](int, const Corners2&) { return true; });
      tree.commit_swap(x, kx, placed);
      REQUIRE(tree.is_hinge(x, kx));
      ++swaps;
    } else if (tree.parent(v) >= 0 && q >= 0 && !tree.is_hinge(v, k) && !tree.in_subtree(q, v)) {
      std::vector<Corners2> placed;
      tree.split(v);
      tree.place_split(k, placed);
      tree.commit_split(k, placed);
      ++moves;
    }
    if (step % 20 != 0) continue;
    const NetCheck check = check_tree_net(mesh, topo, tree);
    INFO((check.problems.empty() ? std::string() : check.problems.front()));
    REQUIRE(check.ok);
    fresh_sizes(tree.parents(), size, root_of);
    std::vector<int> piece_count(n, 0);
    for (int f = 0; f < n; ++f) ++piece_count[root_of[f]];
    for (int f = 0; f < n; ++f) {
      REQUIRE(tree.subtree_size(f) == size[f]);
      REQUIRE(tree.piece_size(f) == piece_count[root_of[f]]);
    }
    // Splits from the sizes equal splits read off a freshly built preorder (same faces, same order).
    const int r = root_of[static_cast<int>(rng.below(n))];
    for (int t = 0; t < 20; ++t) {
      int w = static_cast<int>(rng.below(n));
      if (root_of[w] != r || tree.parent(w) < 0) continue;
      const UnfoldTree::Split lazy = tree.split(w);
      REQUIRE(static_cast<int>(lazy.faces.size()) == tree.split_size(w));
      std::vector<char> in(n, 0);
      for (int f : lazy.faces) in[f] = 1;
      for (int g = 0; g < n; ++g) {
        if (root_of[g] != r) continue;
        bool below = false;  // g in w's subtree, by walking up
        for (int a = g; a >= 0; a = tree.parent(a)) below = below || a == w;
        REQUIRE(static_cast<bool>(in[g]) == (below == lazy.moves_subtree));
        REQUIRE(tree.in_side(g) == static_cast<bool>(in[g]));
      }
      UnfoldTree copy = tree;
      copy.build_order(r);
      const UnfoldTree::Split ordered = copy.split(w);
      REQUIRE(ordered.moves_subtree == lazy.moves_subtree);
      REQUIRE(ordered.faces == lazy.faces);
    }
  }
  CHECK(moves > 150);  // about a third of the random picks are legal moves
  CHECK(swaps > 150);
}

TEST_CASE_FIXTURE(TwoPieces, "restore_corners: a tree rebuilt from the parent links takes back the corners a piece had") {
  // After moves, rebuild from the parents and restore one piece: its corners are bit for bit the moved tree's,
  // the other piece is placed afresh, and the net is still valid (same links, same lengths).
  Rng rng(5);
  UnfoldTree moved = steepest_tree(rng);
  for (int step = 0; step < 300; ++step) {
    moved.reroot(static_cast<int>(rng.below(n)));
    int v, k;
    if (!test::random_move(moved, topo, rng, v, k)) continue;
    std::vector<Corners2> placed;
    moved.split(v);
    moved.place_split(k, placed);
    moved.commit_split(k, placed);
  }
  std::vector<int> size, root_of;
  fresh_sizes(moved.parents(), size, root_of);
  const int kept_root = root_of[0];
  std::vector<int> kept;
  for (int f = 0; f < n; ++f)
    if (root_of[f] == kept_root) kept.push_back(f);
  REQUIRE(!kept.empty());
  REQUIRE(static_cast<int>(kept.size()) < n);
  UnfoldTree rebuilt(mesh, topo, moved.parents());
  rebuilt.restore_corners(kept, moved.all_corners());
  int differs_elsewhere = 0;
  for (int f = 0; f < n; ++f) {
    const bool same = rebuilt.corners(f) == moved.corners(f);
    if (root_of[f] == kept_root) CHECK(same);
    else differs_elsewhere += !same;
  }
  CHECK(differs_elsewhere > 0);  // placed afresh from the root, not copied
  const NetCheck check = check_tree_net(mesh, topo, rebuilt);
  INFO((check.problems.empty() ? std::string() : check.problems.front()));
  CHECK(check.ok);
  CHECK(check.mirrored == 0);
  CHECK(check.max_length_error <= 1e-9);
}
