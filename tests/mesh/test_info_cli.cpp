// `flowfold info` end to end: exit codes 0 / 3 / 4 / 2, JSON that parses and agrees with the library.
#include <doctest/doctest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>

#include "mesh/load.h"
#include "mesh/validate.h"
#include "support/cli_support.h"
#include "mesh_test_util.h"

using flowfold::test::data_path;

namespace {

// `flowfold ARGS` with stderr discarded (stdout holds the report).
flowfold::test::CommandResult run(const std::string& args) {
  return flowfold::test::run_flowfold(args, flowfold::test::Stderr::kDiscard);
}

}  // namespace

TEST_CASE("flowfold info exit codes") {
  CHECK(run("info " + std::string(FLOWFOLD_SOURCE_DIR) + "/examples/cube.obj").code == 0);
  CHECK(run("info '" + data_path("topology/nan.obj") + "'").code == 4);
  CHECK(run("info '" + data_path("bad/gltf_buffer_escape.gltf") + "'").code == 3);
  CHECK(run("info '" + data_path("no_such.obj") + "'").code == 3);
  CHECK(run("info '" + data_path("cube/cube.obj") + "' --weld-tolerance -1").code == 2);
}

TEST_CASE("flowfold info --json agrees with validate_mesh") {
  const auto r = run("info --json '" + data_path("cube/cube.gltf") + "'");
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  flowfold::Mesh m = flowfold::load_mesh(data_path("cube/cube.gltf"));
  flowfold::MeshReport rep = flowfold::validate_mesh(m, {});
  CHECK(j["vertices"] == rep.vertices);
  CHECK(j["faces"] == rep.faces);
  CHECK(j["edges"] == rep.edges);
  CHECK(j["weld"]["vertices_before"] == 24);
  CHECK(j["weld"]["vertices_after"] == 8);
  CHECK(j["components"].size() == 1);
  CHECK(j["components"][0]["genus"] == 0);
  CHECK(j["unfoldable"] == true);
  const auto bow = run("info --json '" + data_path("topology/bowtie.obj") + "'");
  CHECK(bow.code == 0);
  auto jb = nlohmann::json::parse(bow.out);
  CHECK(jb["unfoldable"] == true);
  CHECK(jb["non_manifold_vertices"] == 1);
  CHECK(jb["repaired"]["split_vertices"] == 1);
  CHECK(jb["non_manifold_vertices_left"] == 0);
  const auto bad = run("info --json '" + data_path("topology/nan.obj") + "'");
  CHECK(bad.code == 4);
  CHECK(nlohmann::json::parse(bad.out)["unfoldable"] == false);
  // Deterministic output.
  CHECK(run("info --json '" + data_path("cube/cube.gltf") + "'").out == r.out);
}
