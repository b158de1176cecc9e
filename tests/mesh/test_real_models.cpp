// Real models nobody here made. Always: the few redistributable ones committed in tests/data/real/.
// When FLOWFOLD_TEST_MODELS names a folder holding the extracted Debian packages assimp-testmodels and
// openscad-testing-data (e.g. `dpkg-deb -x` of both into one folder): every glTF/GLB/OBJ/STL/PLY/OFF in it
// must load or be refused with InputError, never anything else, plus known facts about a few named models.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "mesh/load.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "mesh_test_util.h"

using namespace flowfold;
using flowfold::test::data_path;
namespace fs = std::filesystem;

namespace {

std::string lower_ext(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::vector<fs::path> model_files(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (!it->is_regular_file()) continue;
    const std::string e = lower_ext(it->path());
    if (e == ".gltf" || e == ".glb" || e == ".obj" || e == ".stl" || e == ".ply" || e == ".off")
      out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The repairs only remove faces (degenerate, duplicate) and re-index corners (welded/split vertices, flips):
// every kept face has the corner positions of an input face, and a surface said to be unfoldable has no
// non-manifold edge left.
void check_repair_keeps_geometry(const Mesh& input, const Mesh& repaired, const MeshReport& r) {
  auto key = [](const Mesh& m, int f) {
    std::array<std::array<double, 3>, 3> k;
    for (int c = 0; c < 3; ++c) k[c] = {m.corner(f, c).x(), m.corner(f, c).y(), m.corner(f, c).z()};
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<std::array<std::array<double, 3>, 3>> before;
  for (int f = 0; f < input.num_faces(); ++f) before.push_back(key(input, f));
  std::sort(before.begin(), before.end());
  int missing = 0;
  for (int f = 0; f < repaired.num_faces(); ++f) missing += !std::binary_search(before.begin(), before.end(), key(repaired, f));
  CHECK(missing == 0);
  CHECK(repaired.num_faces() == input.num_faces() - r.degenerate_faces - r.duplicate_faces);
  if (r.unfoldable()) {
    const Topology topo = build_topology(repaired.num_vertices(), repaired.faces);
    int non_manifold = 0;
    for (const Edge& e : topo.edges) non_manifold += e.sides.size() > 2;
    CHECK(non_manifold == 0);
  }
}

// The one file among `files` whose path ends with `suffix`, or empty.
std::string find(const std::vector<fs::path>& files, const std::string& suffix) {
  for (const fs::path& p : files) {
    const std::string s = p.generic_string();
    if (s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) return s;
  }
  return "";
}

struct Facts {
  int vertices, faces, components, genus;
  bool closed;
};

void check_facts(const std::string& path, const Facts& want, int input_vertices = -1) {
  CAPTURE(path);
  LoadInfo info;
  Mesh m = load_mesh(path, {}, info);
  MeshReport r = validate_mesh(m, {});
  if (input_vertices >= 0) CHECK(info.weld.vertices_before == input_vertices);
  CHECK(r.vertices == want.vertices);
  CHECK(r.faces == want.faces);
  REQUIRE(static_cast<int>(r.components.size()) == want.components);
  for (const ComponentReport& c : r.components) {
    CHECK(c.genus == want.genus);
    CHECK((c.boundary_loops == 0) == want.closed);
  }
  CHECK(r.unfoldable());
}

}  // namespace

TEST_CASE("committed real models: assimp cubes in OFF/PLY/OBJ, STL with two solids, asset-generator modes") {
  for (const char* f : {"real/assimp/Cube.off", "real/assimp/cube_binary.ply", "real/assimp/cube_uv.ply",
                        "real/assimp/box.obj"})
    check_facts(data_path(f), {8, 12, 1, 0, true});
  Mesh uv = load_mesh(data_path("real/assimp/cube_uv.ply"));
  CHECK(uv.has_uv());
  // Two "solid" blocks in one ASCII STL: both triangles are read.
  check_facts(data_path("real/assimp/triangle_with_two_solids.stl"), {6, 2, 2, 0, false});
  // The same unit square as a triangle list, a strip and a fan: the same area and outline.
  for (const char* f : {"real/asset-generator/Mesh_PrimitiveMode_04.gltf", "real/asset-generator/Mesh_PrimitiveMode_05.gltf",
                        "real/asset-generator/Mesh_PrimitiveMode_06.gltf"}) {
    CAPTURE(f);
    Mesh m = load_mesh(data_path(f));
    MeshReport r = validate_mesh(m, {});
    CHECK(r.faces == 2);
    CHECK(r.vertices == 4);
    CHECK(r.boundary_edges == 4);
    CHECK(r.area == doctest::Approx(1.0));
    CHECK(r.flipped_faces == 0);  // strip winding alternation right: both triangles agree
  }
  CHECK_THROWS_AS(load_mesh(data_path("real/assimp/RecursiveNodes.gltf")), InputError);
}

TEST_CASE("every model of assimp-testmodels and openscad-testing-data (when FLOWFOLD_TEST_MODELS is set)") {
  const char* env = std::getenv("FLOWFOLD_TEST_MODELS");
  if (env == nullptr || !fs::is_directory(env)) {
    MESSAGE("FLOWFOLD_TEST_MODELS not set: the downloaded real models are skipped");
    return;
  }
  const std::vector<fs::path> files = model_files(env);
  REQUIRE(files.size() >= 50);
  int loaded = 0, refused = 0, unfoldable = 0;
  for (const fs::path& p : files) {
    CAPTURE(p.string());
    try {
      Mesh m = load_mesh(p.string());
      const Mesh input = m;
      MeshReport r = validate_mesh(m, {});
      check_repair_keeps_geometry(input, m, r);
      bool in_range = true;
      for (const Triangle& t : m.faces)
        for (int v : t) in_range = in_range && v >= 0 && v < m.num_vertices();
      REQUIRE(in_range);
      ++loaded;
      unfoldable += r.unfoldable();
    } catch (const InputError& e) {
      CHECK(e.file() == p.string());
      ++refused;
    }
  }
  MESSAGE(files.size() << " real models: " << loaded << " loaded (" << unfoldable << " unfoldable), " << refused
                       << " refused with InputError");

  // Known facts. The Khronos textured box: 24 split vertices weld to 8, 12 faces, closed, genus 0.
  const std::string box = find(files, "glTF2/BoxTextured-glTF/BoxTextured.gltf");
  if (!box.empty()) {
    check_facts(box, {8, 12, 1, 0, true}, 24);
    Mesh m = load_mesh(box);
    REQUIRE(m.materials.size() == 1);
    CHECK(fs::path(m.materials[0].texture_path).filename() == "CesiumLogoFlat.png");
    CHECK(m.has_uv());
  }
  if (std::string glb = find(files, "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"); !glb.empty()) {
    check_facts(glb, {8, 12, 1, 0, true}, 24);
    CHECK_FALSE(load_mesh(glb).materials.at(0).texture_bytes.empty());  // embedded PNG kept as bytes
  }
  // The same spider as ASCII and binary STL (the ASCII one printed with fewer digits): the same welded
  // surface, up to the text's rounding.
  const std::string sa = find(files, "STL/Spider_ascii.stl"), sb = find(files, "STL/Spider_binary.stl");
  if (!sa.empty() && !sb.empty()) {
    Mesh a = load_mesh(sa), b = load_mesh(sb);
    CHECK(a.num_vertices() == b.num_vertices());
    CHECK(a.num_faces() == b.num_faces());
    MeshReport ra = validate_mesh(a, {}), rb = validate_mesh(b, {});
    CHECK(ra.area == doctest::Approx(rb.area).epsilon(1e-5));
    CHECK(ra.components.size() == rb.components.size());
    CHECK(ra.edges == rb.edges);
    CHECK((ra.bbox.max - rb.bbox.max).norm() < 1e-4 * ra.bbox.diagonal());
  }
  // Refusals that name their reason.
  struct Refusal {
    const char* suffix;
    const char* reason;
  };
  for (const Refusal& r : {Refusal{"glTF2/draco/2CylinderEngine.gltf", "KHR_draco_mesh_compression"},
                           Refusal{"glTF2/RecursiveNodes/RecursiveNodes.gltf", "cycle"},
                           Refusal{"glTF2/IndexOutOfRange/IndexOutOfRange.gltf", "out of range"},
                           Refusal{"invalid/OutOfMemory.off", "larger than the file"},
                           Refusal{"glTF/TwoBoxes/TwoBoxes.gltf", "glTF version 1"},
                           // The hint the JSON glTF 1.0 files get, also for the binary one.
                           Refusal{"glTF/BoxTextured-glTF-Binary/BoxTextured.glb",
                                   "GLB version 1 is not supported, only glTF 2.0 (convert it, e.g. with Blender or gltf-pipeline)"},
                           // Was "glTF without any triangles in its scene".
                           Refusal{"glTF2/wrongTypes/badArray.gltf", "mesh 0: \"primitives\" must be an array (found: object)"},
                           // Was tinygltf's "invalid glTF: File not found : BoxTextured0.bin".
                           Refusal{"glTF2/MissingBin/BoxTextured.gltf",
                                   "buffer 0 refers to \"BoxTextured0.bin\", which is not in the model's folder"},
                           // A list property declared in the vertex element but never written: the
                           // message says where and what (it was a bare "bad PLY value").
                           Refusal{"PLY/issue623.ply", "line 14: bad PLY value \"7.941797\" for vertex 0, property "
                                                       "vertex_indices (the list's item count), expected an integer"}}) {
    const std::string p = find(files, r.suffix);
    if (p.empty()) continue;
    CAPTURE(p);
    try {
      load_mesh(p);
      FAIL("loaded");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(r.reason) != std::string::npos);
    }
  }
  // Non-manifold models split into manifold pieces: Wuson's bow ties, regr01's and the 2CylinderEngine's shared
  // edges (some pinched: one fan passes an edge twice), the Stanford dragon at its lowest resolution.
  for (const char* suffix : {"OBJ/WusonOBJ.obj", "OBJ/regr01.obj", "2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
                             "STL/3DSMaxExport.STL", "models/dragon_vrip_res4.ply"}) {
    const std::string p = find(files, suffix);
    if (p.empty()) continue;
    CAPTURE(p);
    Mesh m = load_mesh(p);
    const MeshReport r = validate_mesh(m, {});
    CHECK(r.non_manifold_edges + r.non_manifold_vertices > 0);
    CHECK(r.split_vertices > 0);
    CHECK(r.non_manifold_edges_left == 0);
    CHECK(r.non_manifold_vertices_left == 0);
    CHECK(r.unfoldable());
  }
  // Infinite coordinates are read and reported, so the model is refused as a surface.
  if (std::string inf = find(files, "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"); !inf.empty()) {
    Mesh m = load_mesh(inf);
    MeshReport r = validate_mesh(m, {});
    CHECK(r.non_finite_vertices > 0);
    CHECK_FALSE(r.unfoldable());
  }
}
