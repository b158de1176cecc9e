// Cutting a flat face once across (unfold/flat_region_split.h): two whole halves, each its own rigid flat face.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "mesh/generators_more.h"
#include "mesh/topology.h"
#include "unfold/flat_region_split.h"
#include "unfold/flat_regions.h"

using namespace flowfold;

namespace {

// The region whose plane faces +z and lies highest: the top of a voxel solid.
int top_region(const FlatRegions& flat) {
  int best = -1;
  for (int r = 0; r < static_cast<int>(flat.regions.size()); ++r)
    if (flat.regions[r].normal.z() > 0.99 && (best < 0 || flat.regions[r].origin.z() > flat.regions[best].origin.z()))
      best = r;
  return best;
}

int find(std::vector<int>& up, int x) {
  while (up[x] != x) x = up[x] = up[up[x]];
  return x;
}

// Every region of `flat` is held together by its locked edges as a spanning tree: faces − 1 locked inner edges,
// all inside the region, joining all its faces.
void check_locked_spanning_trees(const Topology& topo, const FlatRegions& flat) {
  const int n = flat.num_faces();
  std::vector<int> up(n);
  std::iota(up.begin(), up.end(), 0);
  std::vector<int> locked_in(flat.regions.size(), 0);
  for (int f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) {
      if (!flat.locked[f][k]) continue;
      const int g = topo.neighbor[f][k];
      REQUIRE(g >= 0);
      CHECK(flat.same_region(f, g));
      CHECK(flat.locked[g][topo.neighbor_edge[f][k]]);
      if (g > f) {
        ++locked_in[flat.region[f]];
        up[find(up, f)] = find(up, g);
      }
    }
  for (int r = 0; r < static_cast<int>(flat.regions.size()); ++r) {
    const std::vector<int>& faces = flat.regions[r].faces;
    if (faces.empty()) continue;
    CHECK(locked_in[r] == static_cast<int>(faces.size()) - 1);
    for (int f : faces) {
      CHECK(flat.region[f] == r);
      CHECK(find(up, f) == find(up, faces[0]));
    }
  }
}

struct Split {
  std::vector<int> parts;  // the regions the cut region's faces now belong to
  double area_each[2] = {0, 0};
};

}  // namespace

TEST_CASE("flat region split: a frame's holed top falls apart into two whole halves around the hole") {
  // A 3×3×1 slab of voxels with the middle one removed: its top is a square annulus of 8 unit squares.
  std::vector<char> occ(9, 1);
  occ[4] = 0;
  const Mesh frame = make_voxel_surface(3, 3, 1, occ);
  const Topology topo = build_topology(frame.num_vertices(), frame.faces);
  const FlatRegions flat = find_flat_regions(frame, topo);
  const int top = top_region(flat);
  REQUIRE(top >= 0);
  REQUIRE(flat.regions[top].faces.size() == 16);
  CHECK(flat.regions[top].area == doctest::Approx(8.0));
  // The overlap sits in one corner of the frame: the seam still runs through the hole, the frame's only one.
  const FlatRegions split = split_regions_once(topo, flat, {{top, {flat.regions[top].faces[0]}}});
  check_locked_spanning_trees(topo, split);
  std::vector<int> parts;
  double total = 0;
  for (int f : flat.regions[top].faces) {
    const int r = split.region[f];
    REQUIRE(r >= 0);  // no lone triangle: each half is a flat face of its own
    if (std::find(parts.begin(), parts.end(), r) == parts.end()) parts.push_back(r);
  }
  REQUIRE(parts.size() == 2);
  CHECK(std::find(parts.begin(), parts.end(), top) != parts.end());  // the first half keeps the id
  for (int r : parts) {
    total += split.regions[r].area;
    // The frame is symmetric about the seam through its hole's centre: each half holds half of it.
    CHECK(split.regions[r].area == doctest::Approx(4.0));
    CHECK(split.regions[r].normal.isApprox(flat.regions[top].normal));
  }
  CHECK(total == doctest::Approx(8.0));
  // Only the top changed.
  for (int f = 0; f < flat.num_faces(); ++f)
    if (flat.region[f] != top) {
      CHECK(split.region[f] == flat.region[f]);
      CHECK(split.locked[f] == flat.locked[f]);
    }
  // Freed: the inner edges along the seam, on both sides of the hole, far fewer than the top's 16 − 1 + 8 inner
  // edges (a spanning tree plus the closed cuts).
  const int opened = seam_edges_opened(topo, flat, split);
  CHECK(opened >= 2);
  CHECK(opened <= 6);
}

TEST_CASE("flat region split: a strip without a hole is cut once, across its length, where it overlaps") {
  // A 6×1×1 bar: its top is a strip of 6 unit squares. The overlap is over the second square from one end.
  const Mesh bar = make_voxel_surface(6, 1, 1, std::vector<char>(6, 1));
  const Topology topo = build_topology(bar.num_vertices(), bar.faces);
  const FlatRegions flat = find_flat_regions(bar, topo);
  const int top = top_region(flat);
  REQUIRE(top >= 0);
  REQUIRE(flat.regions[top].faces.size() == 12);
  std::vector<int> near_end;
  for (int f : flat.regions[top].faces) {
    double x = 0;
    for (int k = 0; k < 3; ++k) x += bar.corner(f, k).x() / 3.0;
    if (x > 1.0 && x < 2.0) near_end.push_back(f);
  }
  REQUIRE(near_end.size() == 2);
  const FlatRegions split = split_regions_once(topo, flat, {{top, near_end}});
  check_locked_spanning_trees(topo, split);
  // Two parts (or one part and a lone triangle) on either side of x = 1.5: no face of one reaches past the other.
  double area = 0;
  int lone = 0;
  std::vector<int> parts;
  for (int f : flat.regions[top].faces) {
    if (split.region[f] < 0) {
      ++lone;
      continue;
    }
    if (std::find(parts.begin(), parts.end(), split.region[f]) == parts.end()) parts.push_back(split.region[f]);
  }
  for (int r : parts) area += split.regions[r].area;
  CHECK(parts.size() + static_cast<size_t>(lone) == 2);
  CHECK(area + 0.5 * lone == doctest::Approx(6.0));
  CHECK(seam_edges_opened(topo, flat, split) >= 1);
  CHECK(seam_edges_opened(topo, flat, split) <= 2);
  // Splitting nothing changes nothing.
  const FlatRegions same = split_regions_once(topo, flat, {});
  CHECK(same.region == flat.region);
  CHECK(same.locked == flat.locked);
}
