// Loading: the same model through every format, glTF node transforms and primitive modes, textures, welding.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "mesh/load.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "mesh/weld.h"
#include "mesh_test_util.h"

using namespace flowfold;
using flowfold::test::canonical_triangles;
using flowfold::test::data_path;

TEST_CASE("the same cube in all five formats loads to the same welded mesh") {
  const std::vector<std::string> files = {"cube/cube.obj",        "cube/cube_ascii.stl", "cube/cube_binary.stl",
                                          "cube/cube_ascii.ply",  "cube/cube_binary.ply", "cube/cube_big_endian.ply",
                                          "cube/cube.off",        "cube/cube.gltf",       "cube/cube.glb"};
  Mesh reference = load_mesh(data_path(files[0]));
  auto ref_tris = canonical_triangles(reference);
  for (const std::string& f : files) {
    CAPTURE(f);
    LoadInfo info;
    Mesh m = load_mesh(data_path(f), {}, info);
    CHECK(m.num_vertices() == 8);
    CHECK(m.num_faces() == 12);
    CHECK(canonical_triangles(m) == ref_tris);
    // Face ids 0.. in input order, one per triangle.
    for (int i = 0; i < m.num_faces(); ++i) CHECK(m.face_id[i] == i);
    CHECK(info.weld.vertices_after == 8);
    Topology t = build_topology(m.num_vertices(), m.faces);
    CHECK(m.num_vertices() - t.num_edges() + m.num_faces() == 2);
  }
}

TEST_CASE("glTF node transforms: nested TRS and matrix, and a mirroring node keeps faces outward") {
  Mesh m = load_mesh(data_path("gltf/transforms.gltf"), {0.0});
  REQUIRE(m.num_vertices() == 8);
  REQUIRE(m.num_faces() == 8);
  const std::vector<Vec3> tetra = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  // The file's root > child > grandchild chain, composed independently with Eigen.
  Eigen::Affine3d root(Eigen::Translation3d(10, 0, 0));
  Eigen::Affine3d child = Eigen::Affine3d::Identity();
  child.rotate(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ())).scale(2.0);
  Eigen::Affine3d grandchild(Eigen::Translation3d(0, 0, 5));
  Eigen::Affine3d mirror = Eigen::Translation3d(0, 20, 0) * Eigen::Scaling(-1.0, 1.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    CHECK((m.positions[i] - root * child * grandchild * tetra[i]).norm() < 1e-9);
    CHECK((m.positions[4 + i] - mirror * tetra[i]).norm() < 1e-9);
  }
  // Both instances enclose the tetrahedron's volume (8/3 × 8 for the scaled one) with positive orientation.
  CHECK(test::signed_volume6(m, 0, 4) == doctest::Approx(6 * 8.0 / 3.0 * 8.0));
  CHECK(test::signed_volume6(m, 4, 8) == doctest::Approx(6 * 8.0 / 3.0));
}

TEST_CASE("glTF primitive modes, index types, quantized positions, normalized UVs and sparse accessors") {
  LoadInfo info;
  Mesh m = load_mesh(data_path("gltf/modes.gltf"), {}, info);
  // Five unit squares, one per root node (no default scene), each two triangles.
  REQUIRE(m.num_faces() == 10);
  REQUIRE(m.has_uv());
  MeshReport r = validate_mesh(m, {});
  REQUIRE(r.components.size() == 5);
  for (const ComponentReport& c : r.components) {
    CHECK(c.area == doctest::Approx(1.0));
    CHECK(c.boundary_loops == 1);
    CHECK(c.genus == 0);
  }
  // All squares face +z (strip winding alternation handled) and lie where their node puts them.
  for (int f = 0; f < m.num_faces(); ++f) CHECK(face_area_vector(m.positions, m.faces[f]).z() > 0);
  // The sparse accessor lifted the fifth square (node 4, x in [8, 9]) to z = 3; the others stay at z = 0.
  for (const Vec3& p : m.positions) CHECK(p.z() == doctest::Approx(p.x() >= 7.5 ? 3.0 : 0.0));
  // Normalized uint8 UVs of the fourth square span [0, 1].
  float max_uv = 0;
  for (const auto& c : m.corner_uv)
    for (const auto& uv : c) max_uv = std::max(max_uv, uv.maxCoeff());
  CHECK(max_uv == doctest::Approx(1.0f));
}

TEST_CASE("glTF with an external buffer and a texture file beside it; embedded buffers in .gltf and .glb") {
  Mesh m = load_mesh(data_path("gltf/external/cube.gltf"));
  CHECK(m.num_faces() == 12);
  REQUIRE(m.materials.size() == 1);
  CHECK(m.materials[0].base_color[0] == 1.0);
  CHECK(m.materials[0].base_color[1] == 0.0);
  CHECK(std::filesystem::path(m.materials[0].texture_path).filename() == "checker board.png");
  CHECK(std::filesystem::exists(m.materials[0].texture_path));
  for (int mat : m.face_material) CHECK(mat == 0);
  CHECK(m.has_uv());
  Mesh glb = load_mesh(data_path("cube/cube.glb"));
  CHECK(glb.has_uv());
  CHECK(canonical_triangles(glb) == canonical_triangles(m));
}

TEST_CASE("OBJ: non-convex n-gon triangulated, UVs per corner, material and texture from the MTL") {
  LoadInfo info;
  Mesh m = load_mesh(data_path("obj/textured/lshape.obj"), {}, info);
  REQUIRE(m.num_faces() == 4);
  CHECK(info.input_polygons == 1);
  double area = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    CHECK(m.face_polygon[f] == 0);
    Vec3 n = face_area_vector(m.positions, m.faces[f]);
    CHECK(n.z() > 0);  // orientation kept, no triangle flipped by the ear clipping
    area += 0.5 * n.norm();
  }
  CHECK(area == doctest::Approx(3.0));  // the L is three unit squares: no triangle outside it
  REQUIRE(m.materials.size() == 1);
  CHECK(m.materials[0].name == "paper");
  CHECK(m.materials[0].base_color[1] == doctest::Approx(0.25));
  CHECK(std::filesystem::path(m.materials[0].texture_path).filename() == "paper.png");
  REQUIRE(m.has_uv());
  // vt = position / 2 in this file, corner by corner; v is flipped to the image-down convention of Mesh.
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      CHECK(m.corner_uv[f][k].x() == doctest::Approx(m.corner(f, k).x() / 2));
      CHECK(m.corner_uv[f][k].y() == doctest::Approx(1.0 - m.corner(f, k).y() / 2));
    }
}

TEST_CASE("misnamed files are read by their content") {
  for (const char* f : {"misnamed/cube_ply_named.stl", "misnamed/cube_obj_named.ply", "misnamed/cube_glb_named.obj",
                        "misnamed/cube_stl_no_extension"}) {
    CAPTURE(f);
    Mesh m = load_mesh(data_path(f));
    CHECK(m.num_vertices() == 8);
    CHECK(m.num_faces() == 12);
  }
}

TEST_CASE("welding: relative tolerance, deterministic, UVs stay per corner") {
  // Split cube (24 vertices) welds to 8 at the default tolerance and at 0 (exact duplicates).
  for (double tol : {0.0, 1e-7, 1e-3}) {
    Mesh m = load_mesh(data_path("cube/cube.gltf"), {tol});
    CHECK(m.num_vertices() == 8);
    CHECK(m.corner_uv.size() == 12);
  }
  // Jittered copies of a point weld within the tolerance, not beyond.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1e-9, 0, 0}, {1, 1e-9, 0}, {0, 1 + 1e-3, 0}};
  m.add_face(0, 1, 2);
  m.add_face(3, 4, 5);
  Mesh a = m;
  WeldResult r = weld_vertices(a, 1e-6);
  CHECK(r.vertices_after == 4);
  CHECK(a.faces[1][0] == 0);
  CHECK(a.faces[1][1] == 1);
  CHECK(a.faces[1][2] == 3);
  Mesh b = m;
  weld_vertices(b, 1e-6);
  CHECK(a.faces == b.faces);
  CHECK(a.positions == b.positions);
  // NaN never welds.
  Mesh n;
  n.positions = {{NAN, 0, 0}, {NAN, 0, 0}, {0, 0, 0}};
  n.add_face(0, 1, 2);
  CHECK(weld_vertices(n, 1e-3).vertices_after == 3);
}

TEST_CASE("load_valid_mesh accepts the example and refuses bad surfaces with TopologyError") {
  Mesh m = load_valid_mesh(std::string(FLOWFOLD_SOURCE_DIR) + "/examples/cube.obj");
  CHECK(m.num_faces() == 12);
  CHECK(test::signed_volume6(m) > 0);
  for (const char* f : {"topology/nan.obj", "topology/inf.off",
                        "topology/empty_faces.obj"}) {
    CAPTURE(f);
    CHECK_THROWS_AS(load_valid_mesh(data_path(f)), TopologyError);
  }
  CHECK(load_valid_mesh(data_path("topology/bowtie.obj")).num_faces() == 8);  // split, see test_validate
  CHECK(load_valid_mesh(data_path("topology/fin.obj")).num_faces() == 3);
  CHECK_THROWS_AS(load_mesh(data_path("cube/cube.obj"), {-1.0}), UsageError);
  CHECK_THROWS_AS(load_mesh(data_path("cube/cube.obj"), {NAN}), UsageError);
}
