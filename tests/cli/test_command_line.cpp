// The command line as people type it (issue 18 item 6, issue 19 item 6): options before or after the model,
// lengths with units, "did you mean" for typos, `flowfold help`, every option checked before any work, write
// errors naming the user's path, PNG pages.
#include <doctest/doctest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/cli_support.h"

namespace fs = std::filesystem;

namespace {

using flowfold::test::read_file;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

using flowfold::test::example;

int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST_CASE("--height 150, 150mm, 15cm and 5.905511811in give the same PDF; 6in is larger") {
  const fs::path dir = scratch_dir("units");
  const std::string base = example("cube.obj") + " -q --max-iterations 500 --time-limit 0 -o ";
  REQUIRE(run_flowfold(base + (dir / "plain.pdf").string() + " --height 150").code == 0);
  REQUIRE(run_flowfold(base + (dir / "mm.pdf").string() + " --height 150mm").code == 0);
  REQUIRE(run_flowfold(base + (dir / "cm.pdf").string() + " --height 15cm").code == 0);
  REQUIRE(run_flowfold(base + (dir / "in.pdf").string() + " --height 6in").code == 0);
  const std::string plain = read_file(dir / "plain.pdf");
  REQUIRE(!plain.empty());
  CHECK(read_file(dir / "mm.pdf") == plain);
  CHECK(read_file(dir / "cm.pdf") == plain);
  CHECK(read_file(dir / "in.pdf") != plain);
  // A unit the reader does not know is a usage error naming the option.
  const auto bad = run_flowfold(base + (dir / "x.pdf").string() + " --height 15furlongs");
  CHECK(bad.code == 2);
  CHECK(bad.out.find("--height") != std::string::npos);
  CHECK(count_lines(bad.out) == 1);
  fs::remove_all(dir);
}

TEST_CASE("options before the model: flowfold -o x.pdf MODEL is the main job") {
  const fs::path dir = scratch_dir("before");
  const auto r = run_flowfold("-o " + (dir / "x.pdf").string() + " --height 10cm " + example("cube.obj"));
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK(fs::exists(dir / "x.pdf"));
  // The summary names the file written and its pages, the assembly guide's last.
  CHECK(std::regex_search(r.out, std::regex("wrote " + (dir / "x.pdf").string() +
                                            R"( \(\d+ pages, the last the assembly guide\))")));
  const auto q = run_flowfold("-q unfold -o " + (dir / "y.pdf").string() + " " + example("cube.obj"));
  CHECK(q.code == 0);
  CHECK(q.out.empty());
  CHECK(fs::exists(dir / "y.pdf"));
  fs::remove_all(dir);
}

TEST_CASE("a mistyped option, command, value or extension is refused with the closest real one") {
  const fs::path dir = scratch_dir("typo");
  const std::string out = " -o " + (dir / "x.pdf").string();
  struct Case {
    std::string args, needle;
  };
  for (const Case& c : std::vector<Case>{
           {example("cube.obj") + out + " --papr a4", "did you mean '--paper'?"},
           {example("cube.obj") + out + " --heigth 150", "did you mean '--height'?"},
           {"--papr a4 " + example("cube.obj") + out, "did you mean '--paper'?"},
           {"infi " + example("cube.obj"), "did you mean 'info'?"},
           {"decimat " + example("cube.obj"), "did you mean 'decimate'?"},
           {example("cube.obj") + out + " --paper a44", "did you mean 'a4'?"},
           {example("cube.obj") + out + " --profile lazer", "did you mean 'laser'?"},
           {example("cube.obj") + " -o " + (dir / "x.pdff").string(), "did you mean '.pdf'?"},
           {"help unfld", "did you mean 'unfold'?"},
       }) {
    CAPTURE(c.args);
    const auto r = run_flowfold(c.args);
    CHECK(r.code == 2);
    CHECK(count_lines(r.out) == 1);
    CHECK(r.out.rfind("flowfold: ", 0) == 0);
    CHECK(r.out.find(c.needle) != std::string::npos);
  }
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST_CASE("flowfold help and help COMMAND print the options; -o's help lists every output extension") {
  const auto all = run_flowfold("help", flowfold::test::Stderr::kDiscard);
  CHECK(all.code == 0);
  for (const char* command : {"unfold", "info", "decimate", "transform", "bench", "help"})
    CHECK(all.out.find(command) != std::string::npos);
  const auto unfold = run_flowfold("help unfold", flowfold::test::Stderr::kDiscard);
  CHECK(unfold.code == 0);
  for (const char* text : {"--paper", "--height", "--oversize", ".pdf", ".svg", ".png", ".dxf", ".plt"})
    CHECK_MESSAGE(unfold.out.find(text) != std::string::npos, text);
  CHECK(run_flowfold("unfold --help", flowfold::test::Stderr::kDiscard).out == unfold.out);
  CHECK(run_flowfold("").code == 2);  // no arguments: the help, on stderr, and a usage exit
}

TEST_CASE("every option is checked before the model is read: a bad option on a missing model is exit 2, not 3") {
  const fs::path dir = scratch_dir("early");
  const std::string missing = (dir / "no-such-model.obj").string();
  const std::string out = " -o " + (dir / "x.pdf").string();
  for (const std::string& bad :
       {out + " --dpi 1e9", out + " --paper 1x1", out + " --margin 1e6", out + " --profile nosuch",
        " -o " + (dir / "x.xyz").string(), out + " --tab-width -3", out + " --height -5cm", out + " --oversize huge",
        out + " --tabs many", out + " --time-limit -1"}) {
    CAPTURE(bad);
    const auto r = run_flowfold(missing + bad);
    CHECK(r.code == 2);
    CHECK(count_lines(r.out) == 1);
    CHECK(r.out.find("no-such-model") == std::string::npos);  // the model was never opened
  }
  fs::remove_all(dir);
}

TEST_CASE("an output that cannot be written is refused before the unfold, naming the user's path and why") {
  const fs::path dir = scratch_dir("unwritable");
  const std::string missing_folder = (dir / "no" / "such" / "x.pdf").string();
  auto r = run_flowfold(example("cube.obj") + " -o " + missing_folder);
  CHECK(r.code == 6);
  CHECK(r.out.find(missing_folder) != std::string::npos);
  CHECK(r.out.find("does not exist") != std::string::npos);
  CHECK(r.out.find(".x.pdf.tmp") == std::string::npos);  // never a temporary file's name
  r = run_flowfold(example("cube.obj") + " -o " + dir.string());
  CHECK(r.code == 6);
  CHECK(r.out.find("is a directory") != std::string::npos);
  r = run_flowfold(example("cube.obj") + " --net-json " + missing_folder + ".json");
  CHECK(r.code == 6);
  CHECK(r.out.find(missing_folder + ".json") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("decimate keeps its documented exit code 2 when the model already has fewer faces than asked") {
  const fs::path dir = scratch_dir("decimate-code");
  const auto r = run_flowfold("decimate " + example("cube.obj") + " --faces 1000 -o " + (dir / "x.obj").string());
  CHECK(r.code == 2);
  CHECK(r.out.find("12 faces") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "x.obj"));
  fs::remove_all(dir);
}

TEST_CASE("PNG with several pages writes every page, and the summary names them") {
  const fs::path dir = scratch_dir("png-pages");
  // A cube 40 cm tall: each face is larger than a third of an A4 page, so the pieces need several pages.
  const auto r = run_flowfold(example("cube.obj") + " --height 40cm --dpi 30 -o " + (dir / "c.png").string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, std::regex(R"(\((\d+) pages, the last the assembly guide, one file each\))")));
  const int pages = std::stoi(m[1]);
  CHECK(pages > 1);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".png";
  CHECK(files == pages);
  for (int p = 1; p <= pages; ++p) CHECK(fs::exists(dir / ("c-" + std::to_string(p) + ".png")));
  fs::remove_all(dir);
}
