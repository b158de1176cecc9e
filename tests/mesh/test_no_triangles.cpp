// A file that parses but holds no triangles (only points, lines or nothing) is refused alike in every format:
// exit 4, one line naming the file and what it held, from `info`, `unfold` and the main job.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "mesh/load.h"
#include "mesh/validate.h"
#include "support/cli_support.h"
#include "support/test_models.h"

namespace fs = std::filesystem;

namespace {

// `flowfold ARGS` with its stdout discarded: `out` is what it printed on stderr.
flowfold::test::CommandResult stderr_of(const std::string& args) {
  return flowfold::test::run_command("{ " + std::string(FLOWFOLD_BINARY) + " " + args + " 2>&1 >/dev/null; }",
                                     flowfold::test::Stderr::kDiscard);
}

void write(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string le32(uint32_t v) {
  std::string s(4, '\0');
  for (int k = 0; k < 4; ++k) s[k] = static_cast<char>(v >> (8 * k) & 0xFF);
  return s;
}

// Three corners of a unit triangle as little-endian floats (a glTF POSITION buffer of 36 bytes).
std::string three_positions() {
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string s(sizeof xyz, '\0');
  std::memcpy(s.data(), xyz, sizeof xyz);
  return s;
}

// A glTF scene of one primitive in `mode` (0 POINTS, 1 LINES, 3 LINE_STRIP) over the three positions;
// `buffer` is the buffer object's JSON ("uri" for .gltf, none for GLB).
std::string gltf_json(int mode, const std::string& buffer) {
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":)" + std::to_string(mode) + R"(}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
         R"("min":[0,0,0],"max":[1,1,0]}],"bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[)" + buffer + "]}";
}

std::string glb(int mode) {
  std::string json = gltf_json(mode, R"({"byteLength":36})");
  while (json.size() % 4 != 0) json += ' ';
  const std::string bin = three_positions();
  const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
  return "glTF" + le32(2) + le32(total) + le32(static_cast<uint32_t>(json.size())) + le32(0x4E4F534A) + json +
         le32(static_cast<uint32_t>(bin.size())) + le32(0x004E4942) + bin;
}

struct Case {
  std::string file;  ///< name in the scratch folder
  std::string held;  ///< what the message must name
};

// Writes one small file per format into `dir`, each without a triangle.
std::vector<Case> write_cases(const fs::path& dir) {
  write(dir / "points_lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\np 1 2 3\nl 1 2 3\n");
  write(dir / "edges.ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n"
        "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 1\n2 3\n");
  write(dir / "empty_ascii.stl", "solid nothing\nendsolid nothing\n");
  write(dir / "empty_binary.stl", std::string(80, ' ') + le32(0));
  write(dir / "vertices_only.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  write(dir / "points.bin", three_positions());
  write(dir / "points.gltf", gltf_json(0, R"({"uri":"points.bin","byteLength":36})"));
  write(dir / "line_strip.glb", glb(3));
  return {{"points_lines.obj", "3 vertices, 3 points, 2 line segments, 0 triangles"},
          {"edges.ply", "4 vertices, 2 line segments, 0 triangles"},
          {"empty_ascii.stl", "the file holds 0 triangles"},
          {"empty_binary.stl", "the file holds 0 triangles"},
          {"vertices_only.off", "3 vertices, 0 triangles"},
          {"points.gltf", "3 points, 0 triangles"},
          {"line_strip.glb", "2 line segments, 0 triangles"}};
}

}  // namespace

TEST_CASE("a readable file without triangles loads with its counts and is refused with exit 4") {
  const fs::path dir = flowfold::test::scratch_dir("no_triangles_lib");
  for (const Case& c : write_cases(dir)) {
    CAPTURE(c.file);
    const std::string path = (dir / c.file).string();
    flowfold::LoadInfo info;
    flowfold::Mesh mesh = flowfold::load_mesh(path, {}, info);
    CHECK(mesh.num_faces() == 0);
    CHECK(info.input_triangles == 0);
    CHECK(flowfold::no_triangles_problem(info).find(c.held) != std::string::npos);
    try {
      flowfold::load_valid_mesh(path);
      FAIL("no error");
    } catch (const flowfold::Error& e) {
      CHECK(e.code() == flowfold::kExitTopology);
      CHECK(e.file() == path);
      CHECK(std::string(e.what()).find(c.held) != std::string::npos);
    }
  }
}

TEST_CASE("info, unfold and the main job refuse a file without triangles alike") {
  const fs::path dir = flowfold::test::scratch_dir("no_triangles_cli");
  for (const Case& c : write_cases(dir)) {
    CAPTURE(c.file);
    const std::string path = (dir / c.file).string();
    const std::string line = "flowfold: " + path + ": cannot be unfolded: ";
    const std::string out = (dir / "out.pdf").string();
    // info's report goes to stdout; the one error line to stderr.
    for (const std::string& args : {"info '" + path + "'", "unfold '" + path + "' -o '" + out + "'",
                                    "'" + path + "' -o '" + out + "'"}) {
      CAPTURE(args);
      const auto r = stderr_of(args);
      CHECK(r.code == 4);
      CHECK(r.out.find(line) == 0);
      CHECK(r.out.find(c.held) != std::string::npos);
    }
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("the real points-only and lines-only files are refused with exit 4") {
  const std::string base = "assimp-testmodels/root/usr/share/assimp/models/";
  std::vector<std::string> files = {"OBJ/testpoints.obj", "PLY/points.ply"};
  for (const char* mode : {"00", "01", "02", "03", "07", "08", "09", "10"})
    files.push_back(std::string("glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_") + mode + ".gltf");
  for (const std::string& f : files) {
    CAPTURE(f);
    const std::string path = flowfold::test::fetched_model(base + f);
    if (path.empty()) {
      MESSAGE("skipped: FLOWFOLD_TEST_MODELS does not hold " << f);
      continue;
    }
    const auto r = stderr_of("info '" + path + "'");
    CHECK(r.code == 4);
    CHECK(r.out.find("flowfold: " + path + ": cannot be unfolded: the file holds ") == 0);
    CHECK(r.out.find(", 0 triangles") != std::string::npos);
  }
}
