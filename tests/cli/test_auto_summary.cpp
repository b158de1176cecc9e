// What the auto route prints on a many-part model: piped, one summary line whose numbers agree with the net it
// wrote; --verbose adds the per-piece lines before the same summary; --quiet prints nothing.
#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/obj_writer.h"
#include "support/cli_support.h"

namespace fs = std::filesystem;
using flowfold::test::read_file;
using flowfold::test::run_command;
using flowfold::test::scratch_dir;
using Json = nlohmann::json;

namespace {

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t nl = s.find('\n'); nl != std::string::npos; start = nl + 1, nl = s.find('\n', start))
    out.push_back(s.substr(start, nl - start));
  if (start < s.size()) out.push_back(s.substr(start));
  return out;
}

// `flowfold ARGS` with stdout discarded: what it printed on stderr (a pipe, not a terminal).
flowfold::test::CommandResult stderr_of(const std::string& args) {
  return run_command("{ " + std::string(FLOWFOLD_BINARY) + " " + args + " 2>&1 >/dev/null; }",
                     flowfold::test::Stderr::kDiscard);
}

struct Summary {
  int faces = 0, pieces = 0, overlaps = 0, tabu_pieces = 0;
  std::string route, tally;
  double hausdorff = -1;    ///< the model's, when approximated
  bool worst_piece = false;
  std::string without_seconds;  ///< the line up to its time
};

Summary parse_summary(const std::string& line, const std::string& model) {
  static const std::regex re(
      R"(flowfold: (.*): (\d+) faces, (\d+) pieces?, (\d+) overlaps? left, route (\S+))"
      R"(( \(approximation: step \d+ of \d+, Hausdorff ([0-9.e+-]+) of the diagonal\))?)"
      R"(; Tabu's (\d+) pieces?: ([^;]*)(; worst piece Hausdorff [0-9.e+-]+ of its diagonal)?)"
      R"(; \d+ flat faces?, \d+ glued edges?, \d+ flat cuts?, cut length [0-9.e+-]+( mm)?( \(\d+ pieces? with no net keeping its flat faces whole\))?)"
      R"(; \d+ iterations, [0-9.]+ s(; .*)?)");
  std::smatch m;
  Summary s;
  REQUIRE_MESSAGE(std::regex_match(line, m, re), line);
  CHECK(m[1] == model);
  s.faces = std::stoi(m[2]);
  s.pieces = std::stoi(m[3]);
  s.overlaps = std::stoi(m[4]);
  s.route = m[5];
  if (m[7].matched) s.hausdorff = std::stod(m[7]);
  s.tabu_pieces = std::stoi(m[8]);
  s.tally = m[9];
  s.worst_piece = m[10].matched;
  s.without_seconds = line.substr(0, line.find(" iterations, "));
  return s;
}

// The tally "2 by Tabu, 1 by enaf (1 approximated), 1 segmented into 4" as (count, what) pairs, checking that
// the pieces it accounts for add up to Tabu's and to the net's.
void check_tally(const Summary& s) {
  static const std::regex item(R"((\d+) (by (\S+)( \((\d+) approximated\))?|segmented into (\d+)))");
  int tabu_pieces = 0, net_pieces = 0;
  for (std::sregex_iterator it(s.tally.begin(), s.tally.end(), item), end; it != end; ++it) {
    const int n = std::stoi((*it)[1]);
    tabu_pieces += n;
    net_pieces += (*it)[6].matched ? std::stoi((*it)[6]) : n;
    if ((*it)[5].matched) CHECK(std::stoi((*it)[5]) <= n);
  }
  CHECK(tabu_pieces == s.tabu_pieces);
  CHECK(net_pieces == s.pieces);
}

}  // namespace

TEST_CASE("auto route on a many-part model: one summary line that agrees with the net; --verbose; --quiet") {
  const fs::path dir = scratch_dir("auto_summary");
  // Three parts: a spiked tetrahedron Tabu cannot unfold in 50 iterations, a cube and an icosahedron it can.
  using namespace flowfold;
  Mesh parts = side_by_side(side_by_side(make_spiked_tetrahedron(), make_cube(1.0), Vec3(5, 0, 0)),
                            make_icosphere(0), Vec3(10, 0, 0));
  const std::string model = (dir / "parts.obj").string();
  write_obj(model, parts);
  const Json info = Json::parse(run_command(std::string(FLOWFOLD_BINARY) + " info --json " + model,
                                            flowfold::test::Stderr::kDiscard).out);
  const int components = static_cast<int>(info["components"].size());
  REQUIRE(components == 3);
  // Iteration budgets only: the same run on every machine. The flows are the slow part under the sanitizers,
  // so the approximation route runs once (with --verbose) and the output rules are checked on --exact.
  const std::string budget = " --time-limit 0 --max-iterations 50 --approx-time-limit 0 --tabs none";
  const std::string json = (dir / "net.json").string(), pdf = (dir / "out.pdf").string();

  SUBCASE("approximation, --verbose: the per-piece lines, then a summary that agrees with the net") {
    const auto v = stderr_of(model + " -o " + pdf + " --net-json " + json + budget + " --step-iterations 50 --verbose");
    REQUIRE(v.code == 0);
    const auto lines = lines_of(v.out);
    REQUIRE(lines.size() > 2);
    for (const std::string& l : lines) CHECK(l.rfind("flowfold: " + model + ": ", 0) == 0);
    CHECK(lines.front().find("tabu: ") != std::string::npos);
    CHECK(lines[1].find("piece 1 (36 faces): ") != std::string::npos);
    const Summary s = parse_summary(lines.back(), model);
    const Json net = Json::parse(read_file(json));
    CHECK(s.faces == net["source"]["faces"].get<int>());
    CHECK(s.pieces == static_cast<int>(net["pieces"].size()));
    CHECK(s.overlaps == net["overlaps"].get<int>());
    CHECK(s.route == net["method"].get<std::string>());
    CHECK(s.tabu_pieces == components);
    check_tally(s);
    REQUIRE(net["approximated"] == true);  // the spiked part, by a flow
    CHECK(s.hausdorff == doctest::Approx(net["approximation"]["hausdorff"].get<double>()).epsilon(1e-3));
    CHECK(s.worst_piece);
    CHECK(s.tally.find("2 by Tabu, 1 by " + net["approximation"]["flow"].get<std::string>() + " (1 approximated)") == 0);
    CHECK(run_command("pdfinfo " + pdf + " | grep -q '^Pages:'").code == 0);
  }

  SUBCASE("--exact, piped: one summary line whose tally counts what the segmented part became") {
    const std::string args = model + " -o " + pdf + " --net-json " + json + budget + " --exact";
    const auto r = stderr_of(args);
    REQUIRE(r.code == 0);
    const auto lines = lines_of(r.out);
    REQUIRE(lines.size() == 1);
    const Summary s = parse_summary(lines[0], model);
    const Json net = Json::parse(read_file(json));
    CHECK(s.route == "segmentation");
    CHECK(s.pieces == static_cast<int>(net["pieces"].size()));
    CHECK(s.pieces > components);
    CHECK(s.overlaps == 0);
    CHECK(s.tabu_pieces == components);
    CHECK(s.tally.find("2 by Tabu, 1 segmented into " + std::to_string(s.pieces - 2)) == 0);
    CHECK_FALSE(s.worst_piece);
    check_tally(s);
    // --verbose: what was tried first, then the same summary.
    const auto v = stderr_of(args + " --verbose");
    REQUIRE(v.code == 0);
    const auto vlines = lines_of(v.out);
    REQUIRE(vlines.size() > 1);
    CHECK(vlines.front().find("tabu: ") != std::string::npos);
    CHECK(parse_summary(vlines.back(), model).without_seconds == s.without_seconds);
    // --quiet: nothing at all.
    const auto q = stderr_of(args + " --quiet");
    CHECK(q.code == 0);
    CHECK(q.out.empty());
  }
  fs::remove_all(dir);
}
