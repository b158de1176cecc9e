// Readable edge ids and a tab on every glued edge, read back from the files a user gets: the PDF's text
// (font sizes from its text matrices, via qpdf) and the print SVG's tab fills and cut strokes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli_support.h"
#include "support/svg_scan.h"
#include "support/test_models.h"

namespace {

using flowfold::test::fetched_model;
using flowfold::test::read_file;
using flowfold::test::run_command;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

using flowfold::test::example;

/// The text of a PDF string operand sequence: "(12)Tj" or "[(6)36(.)]TJ" → "12", "6.".
std::string shown_text(const std::string& line) {
  std::string out;
  bool in = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (!in) {
      if (c == '(') in = true;
      continue;
    }
    if (c == '\\' && i + 1 < line.size()) out += line[++i];
    else if (c == ')') in = false;
    else out += c;
  }
  return out;
}

/// Font sizes (pt) of the edge ids of a PDF written by flowfold: every text run made of digits with an
/// optional trailing '.', its size the length of its text matrix's first row (the page matrix is unscaled).
std::vector<double> edge_id_sizes(const std::string& pdf) {
  const std::string qdf = pdf + ".qdf";
  REQUIRE(run_command("qpdf --qdf --object-streams=disable '" + pdf + "' '" + qdf + "'").code == 0);
  std::istringstream in(read_file(qdf));
  const std::regex tm(R"(^(-?[0-9.e-]+) (-?[0-9.e-]+) (-?[0-9.e-]+) (-?[0-9.e-]+) (-?[0-9.e-]+) (-?[0-9.e-]+) Tm$)");
  const std::regex id("^[0-9]+\\.?$");
  std::vector<double> sizes;
  double size = 0, tf = 1;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, tm)) size = std::hypot(std::stod(m[1]), std::stod(m[2]));
    else if (line.size() > 3 && line.compare(line.size() - 3, 3, " Tf") == 0) tf = std::stod(line.substr(line.rfind(' ', line.size() - 4) + 1));
    else if ((line.ends_with("Tj") || line.ends_with("TJ")) && std::regex_match(shown_text(line), id))
      sizes.push_back(size * tf);
  }
  return sizes;
}

double median(std::vector<double> v) {
  REQUIRE_FALSE(v.empty());
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Glue tabs (sub-paths of the tab fill) and edge ids written to a print SVG page: the tab colour of the
/// print profile is #E0E0E0, drawn as one filled path.
int svg_tab_count(const std::string& svg) {
  int tabs = 0;
  for (const flowfold::test::SvgTag& tag : flowfold::test::svg_tags(svg)) {
    if (tag.name != "path" || tag.closing) continue;
    if (tag.attrs.find("fill:rgb(87.843137%,87.843137%,87.843137%)") == std::string::npos)
      continue;
    const std::string d = flowfold::test::svg_attr(tag.attrs, "d");
    tabs += static_cast<int>(std::count(d.begin(), d.end(), 'Z'));
  }
  return tabs;
}

}  // namespace

TEST_CASE("edge ids in the PDF are never below --min-font (6 pt by default, 8 when asked)") {
  const auto dir = scratch_dir("labels_pdf");
  const std::string ico = example("icosphere.obj");
  for (const auto& [args, floor] : std::vector<std::pair<std::string, double>>{{"", 6.0}, {" --height 120", 6.0},
                                                                               {" --min-font 8", 8.0}}) {
    const std::string pdf = (dir / "ico.pdf").string();
    const auto r = run_flowfold("'" + ico + "' -o '" + pdf + "'" + args);
    REQUIRE_MESSAGE(r.code == 0, r.out);
    const std::vector<double> sizes = edge_id_sizes(pdf);
    CAPTURE(args);
    CHECK(sizes.size() >= 100);  // 320 faces: well over a hundred glued edges, two ids each
    CHECK(median(sizes) >= floor - 1e-3);
    CHECK(*std::min_element(sizes.begin(), sizes.end()) >= floor * 0.98);  // the renderer's width cap
  }
}

// The sheets of `args` (model and options, quoted) written as PDF and SVG into `dir`: ids at the 6 pt floor,
// and 95 % of the glued edges with a tab, counted on the SVG pages and checked against the run's own count.
void check_ids_and_tabs(const std::string& model_and_options, const std::filesystem::path& dir) {
  const std::string pdf = (dir / "b.pdf").string(), svg = (dir / "b.svg").string();
  const std::string args = model_and_options + " -o ";
  const auto r = run_flowfold(args + "'" + pdf + "'");
  REQUIRE_MESSAGE(r.code == 0, r.out);
  const std::vector<double> sizes = edge_id_sizes(pdf);
  CHECK(median(sizes) >= 6 - 1e-3);
  CHECK(*std::min_element(sizes.begin(), sizes.end()) >= 6 * 0.98);
  // Glued edges from the title block, tabs from the SVG pages.
  const std::string text = run_command("pdftotext -l 1 '" + pdf + "' -").out;
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex("([0-9]+) glued edges")));
  const int glued = std::stoi(m[1]);
  // Each id on both sides of its edge, but those the run says it printed on one side only (no room on the
  // other clear of other ids).
  int one_sided = 0;
  if (std::regex_search(r.out, m, std::regex("([0-9]+) edge id\\(s\\) have no room clear of other ids on one side")))
    one_sided = std::stoi(m[1]);
  CHECK(one_sided * 25 <= glued);  // a few slits and notches: 3 of Wuson's 113 at the defaults
  CHECK(static_cast<int>(sizes.size()) == 2 * glued - one_sided);
  REQUIRE(run_flowfold(args + "'" + svg + "'").code == 0);
  int tabs = 0;
  for (int page = 1;; ++page) {
    const auto file = dir / ("b-" + std::to_string(page) + ".svg");  // several pages: OUT-1.svg, OUT-2.svg, ...
    if (!std::filesystem::exists(file)) break;
    tabs += svg_tab_count(read_file(file));
  }
  // Slits (both sides of a cut on one piece, meeting at a corner of a nearly flat vertex: a wedge of its
  // angle deficit, a degree or two on a smooth scan) leave no room for any tab; the run names them. Seam
  // polishing ends cut paths where a tab fits (unfold/cut_ends.h), so 95 % of all glued edges get a tab.
  int slits = 0, left_out = 0;
  if (std::regex_search(r.out, m, std::regex("([0-9]+) of [0-9]+ glue tab\\(s\\) left out"))) left_out = std::stoi(m[1]);
  if (std::regex_search(r.out, m, std::regex("([0-9]+) of them close a narrow slit"))) slits = std::stoi(m[1]);
  CAPTURE(glued);
  CAPTURE(tabs);
  CAPTURE(slits);
  CHECK(tabs + left_out == glued);
  CHECK(tabs >= 0.95 * glued);
  CHECK(slits * 20 <= glued);  // at most 5 % of the glued edges are slits
}

TEST_CASE("real models decimated to a buildable size: ids at the floor, tabs on 95 % of glued edges, read from the files") {
  struct Case {
    const char* model;
    int faces;
    const char* size;
  };
  // Printed median edges 11 to 21 mm (above --min-edge's 8 mm): sizes a person can build.
  const Case cases[] = {{"bunny/bunny.obj", 1000, "--height 150"},
                        {"assimp-testmodels/root/usr/share/assimp/models/OFF/Wuson.off", 1000, "--height 220"},
                        {"assimp-testmodels/root/usr/share/assimp/models/STL/Spider_binary.stl", 700, "--height 300"}};
  for (const Case& c : cases) {
    const std::string path = fetched_model(c.model);
    if (path.empty()) {
      MESSAGE("FLOWFOLD_TEST_MODELS not set or lacks " << c.model << ": skipped");
      continue;
    }
    CAPTURE(c.model);
    const auto dir = scratch_dir("labels_tabs");
    const std::string small = (dir / "m.obj").string();
    REQUIRE(run_flowfold("decimate '" + path + "' --faces " + std::to_string(c.faces) + " -o '" + small + "'").code == 0);
    check_ids_and_tabs("'" + small + "' " + c.size + " --oversize split", dir);
  }
}

TEST_CASE("real models with no options at all: ids at the floor, tabs on 95 % of glued edges, read from the files") {
  // What a first-time user gets (issue 18): decimated by --faces auto to --min-edge 8 mm, fitted to the page.
  // The bunny comes to 192 faces, the spider to 312 in 18 pieces, the TARDIS to 140 (bench/buildable_defaults.py);
  // Wuson to 230 keeping no bend (its 60° creases kept short edges: 93 % of its glued edges had a tab); the
  // wing, 2.4 mm thick on the page, to 56 with its 0.4-1.9 mm edges collapsed (89 % when they were kept).
  for (const char* model : {"bunny/bunny.obj", "assimp-testmodels/root/usr/share/assimp/models/STL/Spider_binary.stl",
                            "assimp-testmodels/root/usr/share/assimp/models/OFF/Wuson.off",
                            "openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-tardis.stl",
                            "openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-wing.stl"}) {
    const std::string path = fetched_model(model);
    if (path.empty()) {
      MESSAGE("FLOWFOLD_TEST_MODELS not set or lacks " << model << ": skipped");
      continue;
    }
    CAPTURE(model);
    check_ids_and_tabs("'" + path + "'", scratch_dir("defaults_tabs"));
  }
}
