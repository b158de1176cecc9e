// Every bad input is an InputError naming the file: missing, empty, truncated, garbage, misnamed, out-of-range
// indices, path escapes (also through a symlink), absurd counts.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/error.h"
#include "mesh/load.h"
#include "mesh/safe_path.h"
#include "mesh_test_util.h"

using namespace flowfold;
using flowfold::test::data_path;
namespace fs = std::filesystem;

TEST_CASE("every file in tests/data/bad is refused with an InputError naming it") {
  int n = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(data_path("bad"))) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    CAPTURE(p.string());
    ++n;
    try {
      load_mesh(p.string());
      FAIL("loaded without error");
    } catch (const InputError& e) {
      CHECK(e.file() == p.string());
      CHECK(std::string(e.what()).size() > 5);
      CHECK(e.message().find(p.string()) == 0);
    }
  }
  CHECK(n >= 30);
}

TEST_CASE("a bad ASCII PLY value is named by its line, element, item and property") {
  const fs::path p = fs::temp_directory_path() / ("flowfold_ply_bad_value_" + std::to_string(getpid()) + ".ply");
  {
    std::ofstream out(p);
    out << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 x\n3 0 1 2\n";
  }
  try {
    load_mesh(p.string());
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "line 12: bad PLY value \"x\" for vertex 2, property z, expected a number");
  }
  fs::remove(p);
}

TEST_CASE("PLY list counts and vertex indices no integer holds (1e308, nan, inf) are refused by their value") {
  // fuzz/smoke.sh found it (tests/data/fuzz/regress_ply_list_count_1e308.ply.00): 1e308 was converted to an
  // integer for the message, undefined behaviour (nan is no integer: refused as a value).
  const fs::path p = fs::temp_directory_path() / ("flowfold_ply_huge_" + std::to_string(getpid()) + ".ply");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n";
  struct Case {
    std::string face, says;
  };
  for (const Case& c : {Case{"1e308 0 1 2\n", "list claims 1e+308 items"}, Case{"nan 0 1 2\n", "bad PLY value \"nan\""},
                        Case{"-inf 0 1 2\n", "list claims -inf items"}, Case{"inf 0 1 2\n", "list claims inf items"},
                        Case{"3 0 1 1e308\n", "vertex index 1e+308 out of range"},
                        Case{"3 0 nan 2\n", "bad PLY value \"nan\""},
                        Case{"3 0 1 2.5e9\n", "vertex index 2500000000 out of range"}}) {
    CAPTURE(c.face);
    std::ofstream(p) << head << c.face;
    try {
      load_mesh(p.string());
      FAIL("loaded");
    } catch (const InputError& e) {
      CHECK(e.file() == p.string());
      CHECK(std::string(e.what()).find(c.says) != std::string::npos);
    }
  }
  fs::remove(p);
}

TEST_CASE("a glTF whose buffer file is missing names the buffer and its file") {
  try {
    load_mesh(data_path("bad/gltf_buffer_missing.gltf"));
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "buffer 0 refers to \"missing.bin\", which is not in the model's folder");
  }
}

TEST_CASE("missing file and directory") {
  CHECK_THROWS_AS(load_mesh(data_path("no/such/file.obj")), InputError);
  CHECK_THROWS_AS(load_mesh(data_path("cube")), InputError);
}

TEST_CASE("references: absolute, .., URLs, drive letters refused; plain names inside the folder accepted") {
  const std::string folder = data_path("gltf/external");
  for (const char* bad : {"/etc/passwd", "../x.bin", "a/../../x.bin", "http://example.com/a.bin", "file:///etc/passwd",
                          "C:\\Windows\\win.ini", "..\\x.bin", "~/x.bin", "", "%2e%2e/x"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(io::resolve_reference("m.gltf", folder, bad, true), InputError);
  }
  CHECK_THROWS_AS(io::resolve_reference("m.gltf", "", "cube.bin", true), InputError);
  std::string ok = io::resolve_reference("m.gltf", folder, "checker%20board.png", true);
  CHECK(fs::exists(ok));
  CHECK(fs::path(ok).filename() == "checker board.png");
}

TEST_CASE("a symlink inside the model's folder that leads outside is refused") {
  fs::path dir = fs::temp_directory_path() / ("flowfold_test_symlink_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "model");
  {
    std::ofstream(dir / "outside.mtl") << "newmtl stolen\nKd 1 0 0\n";
    std::ofstream(dir / "model" / "m.obj") << "mtllib link.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  std::error_code ec;
  fs::create_symlink(dir / "outside.mtl", dir / "model" / "link.mtl", ec);
  if (!ec) {
    try {
      load_mesh((dir / "model" / "m.obj").string());
      FAIL("followed the symlink");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("outside") != std::string::npos);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("an OFF polygon size near 2^63 is refused by its value, not doubled past int64") {
  // fuzz/smoke.sh found it (tests/data/fuzz/regress_off_polygon_size_2e19.off.00): the size check computed
  // n * 2, a signed overflow for n = 8 446 744 073 709 551 615.
  const fs::path p = fs::temp_directory_path() / ("flowfold_off_huge_" + std::to_string(getpid()) + ".off");
  std::ofstream(p) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n8446744073709551615 0 1 2\n";
  try {
    load_mesh(p.string());
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK(e.file() == p.string());
    CHECK(std::string(e.what()).find("claims 8446744073709551615 corners") != std::string::npos);
  }
  fs::remove(p);
}
