#include <doctest/doctest.h>

#include <algorithm>

#include "mesh/topology.h"
#include "unfold/hard_meshes.h"
#include "unfold/net_overlap_index.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

// A net of the spiky sphere that still overlaps: Tabu stopped after one iteration.
Net overlapping_net(const Mesh& mesh) {
  TabuOptions o;
  o.time_limit = 0;
  o.max_iterations = 1;
  return tabu_unfold(mesh, build_topology(mesh.num_vertices(), mesh.faces), o).net;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("a net's overlap index counts the pairs of each piece as brute force does, at any scale") {
  const Mesh mesh = make_spiky_sphere(2, 0.4, 1.5, 9);
  Net net = overlapping_net(mesh);
  REQUIRE(net.pieces.size() == 1);
  const std::vector<int> one_piece(mesh.num_faces(), 0);
  const OverlapIndex whole = net_overlap_index(mesh, net);
  REQUIRE(whole.total() > 0);
  CHECK(whole.total() == count_overlaps_brute_force(net.corners, one_piece));

  // Scaled by 10 (cells scale with it): the same pairs.
  Net scaled = net;
  scaled.scale = 10.0;
  for (Corners2& c : scaled.corners)
    for (Vec2& p : c) p *= 10.0;
  const OverlapIndex at_scale = net_overlap_index(mesh, scaled);
  CHECK(at_scale.total() == whole.total());
  CHECK(sorted(at_scale.overlapping_faces()) == sorted(whole.overlapping_faces()));

  // The piece's faces dealt into two pieces: only pairs within a piece count.
  std::vector<int> two_pieces(mesh.num_faces());
  Net split = net;
  split.pieces.assign(2, {});
  for (int f = 0; f < mesh.num_faces(); ++f) {
    two_pieces[f] = f % 2;
    split.pieces[f % 2].faces.push_back(f);
  }
  const int within = count_overlaps_brute_force(net.corners, two_pieces);
  CHECK(within < whole.total());
  CHECK(net_overlap_index(mesh, split).total() == within);
}
