// Issue 19: the resource ceilings of docs/formats.md are overridable with `--limit NAME=VALUE`. A ceiling
// lowered refuses a normal model with the documented exit code and a line naming the ceiling and how to raise
// it; a ceiling raised lets through what the default refuses; a bad --limit is refused before any work.
#include <doctest/doctest.h>

#include <cairo.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "support/cli_support.h"

namespace fs = std::filesystem;

namespace {

using flowfold::test::CommandResult;
using flowfold::test::example;
using flowfold::test::pdf_pages;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> lines;
  size_t start = 0;
  for (size_t nl = s.find('\n'); nl != std::string::npos; start = nl + 1, nl = s.find('\n', start))
    lines.push_back(s.substr(start, nl - start));
  if (start < s.size()) lines.push_back(s.substr(start));
  return lines;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A refusal: the exit code, and exactly one line that says `what` and how to raise `name`.
void check_refused(const CommandResult& r, int code, const std::string& what, const std::string& name) {
  CAPTURE(r.out);
  CHECK(r.code == code);
  const std::vector<std::string> lines = lines_of(r.out);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("flowfold: ", 0) == 0);
  CHECK(has(lines[0], what));
  CHECK(has(lines[0], "--limit " + name + "=N"));
}

// A one-triangle OBJ: at --scale 10000 its piece tiles over 2 184 pages, past the default 2 000.
fs::path triangle(const fs::path& dir) {
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  return dir / "tri.obj";
}

// A 40 mm square textured by a 1536 × 1024 PNG (1.5 Mpixel, of 2^20 pixels each).
fs::path textured_tile(const fs::path& dir) {
  std::ofstream(dir / "tile.obj") << "mtllib tile.mtl\nusemtl skin\nv 0 0 0\nv 40 0 0\nv 40 40 0\nv 0 40 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";
  std::ofstream(dir / "tile.mtl") << "newmtl skin\nKd 0.5 0.5 0.5\nmap_Kd skin.png\n";
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1536, 1024);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 0.8, 0.3, 0.1);
  cairo_paint(cr);
  cairo_destroy(cr);
  REQUIRE(cairo_surface_write_to_png(s, (dir / "skin.png").c_str()) == CAIRO_STATUS_SUCCESS);
  cairo_surface_destroy(s);
  return dir / "tile.obj";
}

}  // namespace

TEST_CASE("--limit triangles lowered refuses the cube (OBJ) and the textured box (glTF, before instancing) with exit 3") {
  // The cube has 12 triangles: 12 is allowed, 11 is not.
  CHECK(run_flowfold("info " + example("cube.obj") + " --limit triangles=12").code == 0);
  check_refused(run_flowfold("info " + example("cube.obj") + " --limit triangles=11"),
                flowfold::kExitInput, "12 triangles, more than the ceiling of 11", "triangles");
  const CommandResult r = run_flowfold("--limit triangles=5 info " + example("box_textured.gltf"));
  check_refused(r, flowfold::kExitInput, "more than 5 triangles after instancing by nodes", "triangles");
  CHECK(has(r.out, "box_textured.gltf"));
}

TEST_CASE("--limit file lowered refuses a model larger than it, naming the file and the ceiling") {
  const fs::path dir = scratch_dir("limits-file");
  // 1.2 MiB of comments and a triangle: over a 1 MiB ceiling, fine by default.
  {
    std::ofstream obj(dir / "big.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const std::string comment = "# " + std::string(1022, 'x') + "\n";
    for (int i = 0; i < 1200; ++i) obj << comment;
  }
  CHECK(run_flowfold("info " + quoted(dir / "big.obj") + " >/dev/null").code == 0);
  const CommandResult r = run_flowfold("info " + quoted(dir / "big.obj") + " --limit file=1");
  check_refused(r, flowfold::kExitInput, "larger than the 1 MiB flowfold reads", "file");
  CHECK(has(r.out, "big.obj"));
}

TEST_CASE("--limit pages lowered refuses a layout of more pages (packed and tiled) with exit 2, writing nothing") {
  const fs::path dir = scratch_dir("limits-pages-low");
  // The cube at 150 mm: six pieces on six pages (and the guide's); a tiled piece at 400 mm.
  const std::string cube = example("cube.obj");
  CHECK(run_flowfold(cube + " --quiet --height 150 --limit pages=6 -o " + quoted(dir / "ok.pdf")).code == 0);
  CHECK(pdf_pages(dir / "ok.pdf") == 7);
  check_refused(run_flowfold(cube + " --height 150 --limit pages=5 -o " + quoted(dir / "packed.pdf")),
                flowfold::kExitUsage, "the 6 pieces take 6 pages, more than the 5 pages", "pages");
  check_refused(run_flowfold(cube + " --height 400 --limit pages=1 -o " + quoted(dir / "tiled.pdf")),
                flowfold::kExitUsage, "would be tiled over", "pages");
  CHECK(!fs::exists(dir / "packed.pdf"));
  CHECK(!fs::exists(dir / "tiled.pdf"));
  fs::remove_all(dir);
}

TEST_CASE("--limit pages raised lets through a layout the default page ceiling refuses") {
  const fs::path dir = scratch_dir("limits-pages-high");
  const fs::path tri = triangle(dir);
  check_refused(run_flowfold(quoted(tri) + " --scale 10000 -o " + quoted(dir / "default.pdf")), flowfold::kExitUsage,
                "tiled over 2184 pages, more than the 2000 pages", "pages");
  CHECK(!fs::exists(dir / "default.pdf"));
  const CommandResult r =
      run_flowfold(quoted(tri) + " --quiet --scale 10000 --guide none --limit pages=2200 -o " + quoted(dir / "big.pdf"));
  CAPTURE(r.out);
  CHECK(r.code == 0);
  // Every tile and the title page, more than the default ceiling allows.
  CHECK(pdf_pages(dir / "big.pdf") > 2000);
  fs::remove_all(dir);
}

TEST_CASE("--limit image-mpixel and texture-mpixel lowered paint a 1.5 Mpixel texture flat, with a warning naming each") {
  const fs::path dir = scratch_dir("limits-texture");
  const fs::path tile = textured_tile(dir);
  const CommandResult plain = run_flowfold(quoted(tile) + " -o " + quoted(dir / "plain.pdf"));
  CAPTURE(plain.out);
  CHECK(plain.code == 0);
  CHECK(!has(plain.out, "warning"));
  for (const std::string name : {"image-mpixel", "texture-mpixel"}) {
    CAPTURE(name);
    const CommandResult r = run_flowfold(quoted(tile) + " --limit " + name + "=1 -o " + quoted(dir / "flat.pdf"));
    CAPTURE(r.out);
    CHECK(r.code == 0);
    int warnings = 0;
    for (const std::string& l : lines_of(r.out))
      if (has(l, "warning")) {
        ++warnings;
        CHECK(has(l, "skin.png"));
        CHECK(has(l, "PNG of 1536 x 1024 pixels is beyond the limit of 1048576 pixels"));
        CHECK(has(l, "--limit " + name + "=N"));
      }
    CHECK(warnings == 1);
    // Painted flat, the page embeds no image: the PDF is smaller than the textured one.
    CHECK(fs::file_size(dir / "flat.pdf") < fs::file_size(dir / "plain.pdf"));
  }
  fs::remove_all(dir);
}

TEST_CASE("--limit with a bad name or value is refused with exit 2 before the model is read") {
  // The model does not exist: a --limit error must come first, so no work (not even reading) was done.
  const std::string missing = "/nonexistent/model.obj -o /nonexistent/out.pdf";
  struct Bad {
    std::string arg, says;
  };
  const std::vector<Bad> bad = {
      {"pages", "expected NAME=VALUE"},
      {"page=3", "no ceiling 'page'"},
      {"=3", "no ceiling ''"},
      {"pages=0", "pages must be a whole number from 1 to 100000"},
      {"pages=-5", "pages must be a whole number from 1 to 100000"},
      {"pages=100001", "pages must be a whole number from 1 to 100000"},
      {"pages=1e3", "pages must be a whole number"},
      {"pages=", "pages must be a whole number"},
      {"triangles=99999999999999999999999", "triangles must be a whole number from 1 to 268435456"},
      {"file=0", "file must be a whole number from 1 to 65536"},
      {"image-mpixel=2000", "image-mpixel must be a whole number from 1 to 1024"},
      {"texture-mpixel=12.5", "texture-mpixel must be a whole number"},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.arg);
    const CommandResult r = run_flowfold(missing + " --limit '" + b.arg + "'");
    CAPTURE(r.out);
    CHECK(r.code == flowfold::kExitUsage);
    const std::vector<std::string> lines = lines_of(r.out);
    REQUIRE(lines.size() == 1);
    CHECK(lines[0].rfind("flowfold: --limit ", 0) == 0);
    CHECK(has(lines[0], b.says));
  }
  // A misspelt name gets the closest one; every command takes --limit, before or after its name.
  CHECK(has(run_flowfold("info " + example("cube.obj") + " --limit triangls=5").out, "did you mean 'triangles'?"));
  CHECK(run_flowfold("--limit pages=5 info " + example("cube.obj") + " >/dev/null").code == 0);
  // The last of several wins.
  CHECK(run_flowfold("info " + example("cube.obj") + " --limit triangles=5 --limit triangles=12 >/dev/null").code == 0);
}
