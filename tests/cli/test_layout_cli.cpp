// `flowfold layout NET.json`: a saved net laid out again gives the main job's sheets; edited nets are taken
// when they verify and refused with the reason when not; broken files are one line naming the file, exit 3.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "support/cli_support.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

using flowfold::test::read_file;
using flowfold::test::run_command;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

using flowfold::test::example;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// A face no other face hangs on.
Json* leaf_face(Json& net) {
  std::set<long> parents;
  for (auto& piece : net["pieces"])
    for (auto& f : piece["faces"]) parents.insert(f["parent"].get<long>());
  for (auto& piece : net["pieces"])
    for (auto& f : piece["faces"])
      if (!parents.count(f["face"].get<long>()) && f["parent"].get<long>() >= 0) return &f;
  return nullptr;
}

}  // namespace

TEST_CASE("layout: the main job's net laid out again gives the same sheets, byte for byte") {
  const fs::path dir = scratch_dir("layout-roundtrip");
  // Split into parts at 40 cm, with the guide: the parts, their names and colours all come from the net.
  const std::string opts = " --height 400 ";
  const auto main = run_flowfold(example("icosphere.obj") + " --max-iterations 2000 --time-limit 0 --seed 3" + opts + "-o " +
                                 (dir / "a.pdf").string() + " --net-json " + (dir / "a.json").string());
  INFO(main.out);
  REQUIRE(main.code == 0);
  const auto again = run_flowfold("layout " + (dir / "a.json").string() + opts + "-o " + (dir / "b.pdf").string());
  INFO(again.out);
  REQUIRE(again.code == 0);
  CHECK(read_file(dir / "a.pdf") == read_file(dir / "b.pdf"));
  CHECK(again.out.find("the last the assembly guide") != std::string::npos);
  // Other paper, another profile, a cutter file: no unfolding, the same net.
  const auto dxf = run_flowfold("layout " + (dir / "a.json").string() + " --paper letter --profile laser -o " +
                                (dir / "c.dxf").string());
  CHECK(dxf.code == 0);
  CHECK(fs::exists(dir / "c.dxf"));
  fs::remove_all(dir);
}

TEST_CASE("layout: an edited net is laid out when it verifies, refused with the reason when it does not") {
  const fs::path dir = scratch_dir("layout-edited");
  REQUIRE(run_flowfold(example("icosphere.obj") + " -q --net-json " + (dir / "n.json").string()).code == 0);
  const Json net = Json::parse(read_file(dir / "n.json"));
  REQUIRE(net["pieces"].size() == 1);
  {  // A leaf face moved to a piece of its own: two pieces, one more glued edge.
    Json edited = net;
    Json* leaf = leaf_face(edited);
    REQUIRE(leaf);
    Json face = *leaf;
    face["parent"] = -1;
    auto& faces = edited["pieces"][0]["faces"];
    for (size_t i = 0; i < faces.size(); ++i)
      if (faces[i]["face"] == face["face"]) faces.erase(i);
    edited["pieces"].push_back({{"faces", Json::array({face})}});
    write(dir / "split.json", edited.dump());
    const auto r = run_flowfold("layout " + (dir / "split.json").string() + " -o " + (dir / "split.pdf").string());
    INFO(r.out);
    CHECK(r.code == 0);
    CHECK(r.out.find("2 pieces") != std::string::npos);
  }
  {  // A leaf given another parent without moving it: its hinge is not where the new parent is.
    Json edited = net;
    Json* leaf = leaf_face(edited);
    const long old_parent = (*leaf)["parent"].get<long>();
    const auto& ids = edited["mesh"]["face_ids"];
    long other = -1;
    for (const auto& v : ids)
      if (v.get<long>() != old_parent && v != (*leaf)["face"]) other = v.get<long>();
    (*leaf)["parent"] = other;
    write(dir / "reparented.json", edited.dump());
    const auto r = run_flowfold("layout " + (dir / "reparented.json").string() + " -o " + (dir / "x.pdf").string());
    CHECK(r.code == 3);
    CHECK(r.out.find("not a valid net") != std::string::npos);
    CHECK(lines(r.out) == 1);
    CHECK_FALSE(fs::exists(dir / "x.pdf"));
  }
  fs::remove_all(dir);
}

TEST_CASE("layout: corrupted nets are refused with one line naming the file, exit 3, nothing written") {
  const fs::path dir = scratch_dir("layout-corrupt");
  REQUIRE(run_flowfold(example("icosphere.obj") + " -q --net-json " + (dir / "n.json").string()).code == 0);
  const std::string text = read_file(dir / "n.json");
  const Json net = Json::parse(text);
  std::vector<std::pair<std::string, std::string>> cases;  // file text, expected cause
  cases.push_back({text.substr(0, text.size() / 2), "truncated JSON"});
  cases.push_back({"", "empty file"});
  cases.push_back({std::string(5000, '[') + std::string(5000, ']'), "nested deeper"});
  cases.push_back({"{\"format\": \"something-else\"}", "not a flowfold-net file"});
  {
    Json j = net;
    j["pieces"][0]["faces"][3]["uv"][1][0] = j["pieces"][0]["faces"][3]["uv"][1][0].get<double>() + 0.01;
    cases.push_back({j.dump(), "wrong length"});
  }
  {
    Json j = net;  // the root hangs on a child: a cycle, no root
    j["pieces"][0]["faces"][0]["parent"] = j["pieces"][0]["faces"][1]["face"];
    cases.push_back({j.dump(), "not a valid net"});
  }
  {
    Json j = net;
    j["source"]["faces"] = 1000000000000L;
    cases.push_back({j.dump(), "source.faces says 1000000000000"});
  }
  {
    Json j = net;
    j["mesh"]["faces"][0][1] = 4000000000L;
    cases.push_back({j.dump(), "mesh.faces[0] is 4000000000, outside"});
  }
  {
    Json j = net;
    j["pieces"][0]["faces"].push_back(j["pieces"][0]["faces"][2]);
    cases.push_back({j.dump(), "is listed twice"});
  }
  {
    Json j = net;
    j.erase("mesh");
    cases.push_back({j.dump(), "no \"mesh\" section"});
  }
  {  // Overlapping faces: Tabu stopped after one move on a hard mesh leaves 59 overlapping pairs.
    REQUIRE(run_flowfold(example("spiked_tetrahedron.obj") + " -q --method tabu --max-iterations 1 --time-limit 0 "
                         "--net-json " + (dir / "spiked.json").string()).code != 2);
    cases.push_back({read_file(dir / "spiked.json"), "overlapping face pair"});
  }
  for (size_t i = 0; i < cases.size(); ++i) {
    const fs::path file = dir / ("bad" + std::to_string(i) + ".json");
    write(file, cases[i].first);
    const auto r = run_flowfold("layout " + file.string() + " -o " + (dir / "out.pdf").string());
    CAPTURE(cases[i].second);
    CAPTURE(r.out);
    CHECK(r.code == 3);
    CHECK(lines(r.out) == 1);
    CHECK(r.out.rfind("flowfold: " + file.string() + ": ", 0) == 0);
    CHECK(r.out.find(cases[i].second) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.pdf"));
  }
  // A directory and a missing file, as the model readers say it.
  CHECK(run_flowfold("layout " + dir.string() + " -o " + (dir / "out.pdf").string()).code == 3);
  CHECK(run_flowfold("layout " + (dir / "missing.json").string() + " -o " + (dir / "out.pdf").string()).code == 3);
  fs::remove_all(dir);
}
