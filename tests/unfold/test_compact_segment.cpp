// Segmentation into few compact pieces (unfold/compact_segment.h) against the greedy split along Tabu's tree.
#include <doctest/doctest.h>

#include <utility>
#include <vector>

#include "mesh/topology.h"
#include "unfold/compact_segment.h"
#include "unfold/hard_meshes.h"
#include "unfold/net_check.h"
#include "unfold/piece_compactness.h"
#include "unfold/region_partition.h"
#include "unfold/segment.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

// A net Tabu gave up on: its start tree after one iteration, so the greedy split has much to cut.
Net failed_net(const Mesh& mesh, const Topology& topo) {
  TabuOptions tabu;
  tabu.start = StartTree::kBreadthFirst;
  tabu.max_iterations = 1;
  tabu.time_limit = 0;
  const TabuResult r = tabu_unfold(mesh, topo, tabu);
  REQUIRE(r.overlaps > 0);
  return r.net;
}

// Iteration budgets only, so the result does not depend on the machine's speed.
CompactSegmentOptions budgeted() {
  CompactSegmentOptions o;
  o.time_limit = 0;
  o.region_faces = 150;
  o.merge_iterations_per_face = 2.0;
  o.merge_max_faces = 600;
  return o;
}

// Every piece exact and overlap-free (the independent checker with its brute-force overlap count), every face in one.
void check_pieces(const Mesh& mesh, const Topology& topo, const Net& net) {
  const NetCheck check = check_net(mesh, topo, net);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  std::vector<int> seen(mesh.num_faces(), 0);
  for (const NetPiece& p : net.pieces)
    for (int f : p.faces) ++seen[f];
  for (int s : seen) CHECK(s == 1);
}

// The same failed net segmented with `before` and with budgeted(); the second result checked.
std::pair<CompactSegmentResult, CompactSegmentResult> segment_both(const Mesh& mesh, const CompactSegmentOptions& before) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const Net start = failed_net(mesh, topo);
  std::pair<CompactSegmentResult, CompactSegmentResult> out{segment_compact(mesh, topo, start, before),
                                                            segment_compact(mesh, topo, start, budgeted())};
  check_pieces(mesh, topo, out.second.net);
  return out;
}

}  // namespace

TEST_CASE("segment_compact: overlap-free pieces, every face once, far fewer and more compact than the greedy split") {
  const Mesh meshes[] = {make_spiky_sphere(2, 0.5, 2.0, 7), make_genus4_plate()};
  for (const Mesh& mesh : meshes) {
    CAPTURE(mesh.num_faces());
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    const Net start = failed_net(mesh, topo);
    const Net greedy = segment_net(mesh, topo, start);
    const CompactSegmentResult compact = segment_compact(mesh, topo, start, budgeted());
    const Net& net = compact.net;
    CHECK(net.method == "segmentation");
    CHECK_FALSE(compact.fallback);
    check_pieces(mesh, topo, net);
    // The bound: at most a tenth of the greedy split's pieces (measured: 1 vs 27 on the spiky sphere, 2 vs 66 on the
    // plate; 7 and 7 before small pieces got Tabu iterations, which this bound refuses).
    CHECK(10 * net.pieces.size() <= greedy.pieces.size());
    // Compactness of the whole cut: total outline / sqrt(total area), not worse than the greedy split's.
    const Compactness c = piece_compactness(mesh, topo, net), g = piece_compactness(mesh, topo, greedy);
    CHECK(c.cut_length <= g.cut_length);
  }
}

TEST_CASE("segment_compact is deterministic for a seed") {
  const Mesh mesh = make_spiky_sphere(2, 0.5, 2.0, 7);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const Net start = failed_net(mesh, topo);
  const CompactSegmentResult a = segment_compact(mesh, topo, start, budgeted());
  const CompactSegmentResult b = segment_compact(mesh, topo, start, budgeted());
  CHECK(a.net.parent == b.net.parent);
  REQUIRE(a.net.pieces.size() == b.net.pieces.size());
  for (std::size_t k = 0; k < a.net.pieces.size(); ++k) CHECK(a.net.pieces[k].faces == b.net.pieces[k].faces);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) CHECK(a.net.corners[f][k] == b.net.corners[f][k]);
}

TEST_CASE("partition_regions: the asked number of connected regions covering every face once, of similar size") {
  const Mesh mesh = make_bumpy_sphere(3, 0.2, 3.0);  // 1 280 faces, one part
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> all(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) all[f] = f;
  const auto regions = partition_regions(mesh, topo, all, 8);
  REQUIRE(regions.size() == 8);
  std::vector<int> region_of(mesh.num_faces(), -1);
  for (int r = 0; r < 8; ++r)
    for (int f : regions[r]) {
      CHECK(region_of[f] == -1);
      region_of[f] = r;
    }
  for (int r : region_of) CHECK(r >= 0);
  for (int r = 0; r < 8; ++r) {
    // Connected: a walk over dual edges inside the region from its first face reaches all of it.
    std::vector<char> seen(mesh.num_faces(), 0);
    std::vector<int> stack = {regions[r].front()};
    seen[regions[r].front()] = 1;
    int reached = 0;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      ++reached;
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g >= 0 && region_of[g] == r && !seen[g]) {
          seen[g] = 1;
          stack.push_back(g);
        }
      }
    }
    CHECK(reached == static_cast<int>(regions[r].size()));
    // Farthest-point seeds on an even mesh give cells within a factor of 3 of the mean (160 faces).
    CHECK(regions[r].size() >= 160 / 3);
    CHECK(regions[r].size() <= 3 * 160);
  }
  CHECK(partition_regions(mesh, topo, all, 8) == regions);  // deterministic
}

TEST_CASE("segment_compact: small pieces that overlap at every hinge merge with a few Tabu iterations") {
  // A tiny piece on a crumpled spot overlaps wherever it is hung on as it is; a few hundred Tabu iterations on the
  // union make room (measured: 7 -> 1 and 7 -> 2 pieces here; the 10 392-face dragon res4 piece with the large
  // unions' 10 -> 2 iterations per face too: 18 -> 6 pieces, 152 -> 44 s without a time limit).
  const Mesh meshes[] = {make_spiky_sphere(2, 0.5, 2.0, 7), make_genus4_plate()};
  for (const Mesh& mesh : meshes) {
    CAPTURE(mesh.num_faces());
    CompactSegmentOptions rigid = budgeted();
    rigid.merge_small_iterations = 1;
    rigid.reseeds = 0;  // session 13's merging, before the reseeded passes too
    const auto [before, after] = segment_both(mesh, rigid);
    CAPTURE(before.net.pieces.size());
    CAPTURE(after.net.pieces.size());
    CHECK(after.net.pieces.size() < before.net.pieces.size());
  }
}

TEST_CASE("segment_compact: pieces left after merging are tried again with other seeds") {
  // Whether Tabu unfolds a union depends on its seed: here two pieces no seed-1 attempt joins become one with the
  // next seed (measured: 2 -> 1 piece; the 2CylinderEngine's 605-face piece at the main job's defaults 4 -> 1).
  CompactSegmentOptions one_seed = budgeted();
  one_seed.reseeds = 0;
  const auto [before, after] = segment_both(make_spiky_sphere(2, 0.5, 2.0, 3), one_seed);
  CAPTURE(before.net.pieces.size());
  CAPTURE(after.net.pieces.size());
  CHECK(before.reseeded_merges == 0);
  CHECK(after.reseeded_merges > 0);
  CHECK(after.net.pieces.size() + after.reseeded_merges == before.net.pieces.size());
}
