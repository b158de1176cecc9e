// One piece as a mesh of its own, and its net written back: the identities the per-piece routes rely on.
#include <doctest/doctest.h>

#include "approx/sub_mesh.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/topology.h"
#include "unfold/tabu.h"

using namespace flowfold;

TEST_CASE("the sub-mesh of all faces is the mesh itself") {
  const Mesh mesh = make_torus(2.0, 0.7, 12, 6);
  std::vector<int> all(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) all[f] = mesh.num_faces() - 1 - f;  // any order
  const SubMesh sub = extract_faces(mesh, all);
  CHECK(sub.mesh.positions == mesh.positions);
  CHECK(sub.mesh.faces == mesh.faces);
  CHECK(sub.mesh.face_id == mesh.face_id);
  for (int v = 0; v < mesh.num_vertices(); ++v) CHECK(sub.vertex[v] == v);
}

TEST_CASE("a piece cut out, restricted and merged back gives the same net; its faces keep their geometry") {
  const Mesh mesh = make_two_spheres(1);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions options;
  options.time_limit = 0;
  options.max_iterations = 100;
  const Net net = tabu_unfold(mesh, topo, options).net;
  REQUIRE(net.pieces.size() == 2);
  for (int piece = 0; piece < 2; ++piece) {
    const SubMesh sub = extract_faces(mesh, net.pieces[piece].faces);
    CHECK(sub.mesh.num_faces() == static_cast<int>(net.pieces[piece].faces.size()));
    for (int i = 0; i < sub.mesh.num_faces(); ++i)
      for (int k = 0; k < 3; ++k) CHECK(sub.mesh.corner(i, k) == mesh.corner(sub.face[i], k));
    const Net part = restrict_net(net, sub);
    REQUIRE(part.pieces.size() == 1);
    CHECK(part.pieces[0].faces.size() == sub.face.size());
    CHECK(sub.face[part.pieces[0].root] == net.pieces[piece].root);
    Net merged = net;
    for (int f : net.pieces[piece].faces) merged.parent[f] = -2;  // forget, so the merge must restore it
    merge_piece_net(merged, piece, sub, part);
    CHECK(merged.parent == net.parent);
    CHECK(merged.corners == net.corners);
    CHECK(merged.pieces[piece].faces == net.pieces[piece].faces);
    CHECK(merged.pieces.size() == net.pieces.size());
  }
  // Faces of two pieces are not one piece.
  std::vector<int> both = {net.pieces[0].faces[0], net.pieces[1].faces[0]};
  CHECK_THROWS_AS(restrict_net(net, extract_faces(mesh, both)), std::invalid_argument);
}
