// Slits cut open: one more hinge cut at a slit's apex parts its two sides into two pieces, every face keeping its
// place, the net still checked valid and overlap-free.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/topology.h"
#include "unfold/net_check.h"
#include "unfold/placement.h"
#include "unfold/slit_split.h"

using namespace flowfold;

namespace {

// A low hexagonal pyramid without its base: six faces round the apex (vertex 0), unfolded as a chain 0-1-...-5,
// so that the cut between faces 5 and 0 is a slit, its sides meeting at the apex a few degrees apart.
Mesh pyramid_fan() {
  Mesh m;
  m.positions.push_back(Vec3(0, 0, 0.15));
  for (int k = 0; k < 6; ++k) m.positions.push_back(Vec3(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0));
  for (int k = 0; k < 6; ++k) m.add_face(0, 1 + k, 1 + (k + 1) % 6);
  return m;
}

}  // namespace

TEST_CASE("a slit's sides are parted by one hinge at its apex, the two parts even") {
  const Mesh mesh = pyramid_fan();
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  Net net = make_net(mesh, topo, {-1, 0, 1, 2, 3, 4});
  REQUIRE(net.pieces.size() == 1);
  // The slit: faces 5 and 0 meet at the apex in the net, apart at the rim.
  CHECK((net.corners[5][0] - net.corners[0][0]).norm() < 1e-12);
  CHECK((net.corners[5][2] - net.corners[0][1]).norm() > 0.05);
  const auto corners = net.corners;

  CHECK(split_at_slits(net, mesh, {{5, 0, 0}}) == 1);
  REQUIRE(net.pieces.size() == 2);
  CHECK(net.pieces[0].faces == std::vector<int>{0, 1, 2});
  CHECK(net.pieces[1].faces == std::vector<int>{3, 4, 5});
  CHECK(net.pieces[1].root == 3);
  CHECK(net.parent[3] == -1);
  CHECK(net.corners == corners);
  const NetCheck check = check_net(mesh, topo, net);
  CHECK_MESSAGE(check.ok, (check.problems.empty() ? "" : check.problems.front()));
  CHECK(check.overlaps == 0);

  SUBCASE("a slit already parted, or named by a vertex no hinge on its path has, adds nothing") {
    CHECK(split_at_slits(net, mesh, {{5, 0, 0}}) == 0);
    Net whole = make_net(mesh, topo, {-1, 0, 1, 2, 3, 4});
    CHECK(split_at_slits(whole, mesh, {{5, 0, 1}}) == 0);  // vertex 1 is on faces 0 and 5, across the slit only
    CHECK(split_at_slits(whole, mesh, {{5, -1, 0}, {7, 0, 0}}) == 0);
    CHECK(whole.pieces.size() == 1);
  }
}
