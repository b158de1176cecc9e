#include <doctest/doctest.h>

#include <cairo.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("flowfold-cutter-cli-" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

/// Runs flowfold with `args` (stderr to a file), returns its exit code.
int flowfold(const std::string& args, const TempDir& dir) {
  const int status = std::system((std::string(FLOWFOLD_BINARY) + " " + args + " 2> " + dir.file("stderr.txt")).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string cube = std::string(FLOWFOLD_SOURCE_DIR) + "/examples/cube.obj";
const std::string box = std::string(FLOWFOLD_SOURCE_DIR) + "/examples/box_textured.gltf";

}  // namespace

TEST_CASE("cutter CLI: -o OUT.dxf|.plt|.svg with a cutter profile picks the cutter writers") {
  TempDir dir;
  REQUIRE(flowfold(cube + " -o " + dir.file("cube.dxf") + " --profile laser", dir) == 0);
  const std::string dxf = slurp(dir.file("cube.dxf"));
  CHECK(dxf.find("$INSUNITS") != std::string::npos);
  CHECK(dxf.find("ENGRAVE") != std::string::npos);
  REQUIRE(flowfold(cube + " -o " + dir.file("cube.plt") + " --profile plotter", dir) == 0);
  CHECK(slurp(dir.file("cube.plt")).rfind("IN;SP1;", 0) == 0);
  // The summary says how far the pen travels raised; a print says nothing of it.
  const std::string summary = slurp(dir.file("stderr.txt"));
  const size_t at = summary.find("pen-up travel ");
  REQUIRE(at != std::string::npos);
  const double metres = std::stod(summary.substr(at + 14));
  CHECK(metres > 0);
  CHECK(metres < 2);  // one A4 page: a few strokes across it at most
  REQUIRE(flowfold(cube + " -o " + dir.file("laser.svg") + " --profile laser", dir) == 0);
  const std::string plain = slurp(dir.file("laser.svg"));
  CHECK(plain.find("<g id=\"cut\"") != std::string::npos);
  CHECK(plain.find("<use") == std::string::npos);
  CHECK(plain.find("<text") == std::string::npos);
  REQUIRE(flowfold(cube + " -o " + dir.file("print.svg"), dir) == 0);
  CHECK(slurp(dir.file("stderr.txt")).find("pen-up travel") == std::string::npos);
  CHECK(slurp(dir.file("print.svg")).find("<g id=\"cut\"") == std::string::npos);  // the print drawing
  CHECK(flowfold(cube + " -o " + dir.file("cube.xyz") + " --profile laser", dir) == 2);
}

TEST_CASE("cutter CLI: print-and-cut writes the print and a cut SVG of the same pages") {
  TempDir dir;
  REQUIRE(flowfold(cube + " -o " + dir.file("sil.pdf") + " --profile silhouette", dir) == 0);
  CHECK(fs::exists(dir.file("sil.pdf")));
  const std::string cut = slurp(dir.file("sil-cut.svg"));
  CHECK(cut.find("width=\"210mm\" height=\"297mm\"") != std::string::npos);
  // The marks need their keep-out zones: a margin that reaches them is refused.
  CHECK(flowfold(cube + " -o " + dir.file("tight.pdf") + " --profile silhouette --margin 10", dir) == 2);
  REQUIRE(flowfold(cube + " -o " + dir.file("cri.png") + " --profile cricut --dpi 100", dir) == 0);
  cairo_surface_t* img = cairo_image_surface_create_from_png(dir.file("cri.png").c_str());
  REQUIRE(cairo_surface_status(img) == CAIRO_STATUS_SUCCESS);
  // The print-then-cut area, 171.45 x 234.95 mm, at 100 dpi; see-through outside the pieces.
  CHECK(cairo_image_surface_get_width(img) == static_cast<int>(std::lround(171.45 / 25.4 * 100)));
  CHECK(cairo_image_surface_get_height(img) == static_cast<int>(std::lround(234.95 / 25.4 * 100)));
  CHECK(cairo_image_surface_get_format(img) == CAIRO_FORMAT_ARGB32);
  cairo_surface_destroy(img);
  CHECK(slurp(dir.file("cri-cut.svg")).find("width=\"171.45mm\" height=\"234.95mm\"") != std::string::npos);
}

TEST_CASE("cutter CLI: a textured glTF prints with its texture, the PDF embeds the image once") {
  TempDir dir;
  REQUIRE(flowfold(box + " -o " + dir.file("box.pdf"), dir) == 0);
  const std::string pdf = slurp(dir.file("box.pdf"));
  size_t images = 0;
  for (size_t at = pdf.find("/Subtype /Image"); at != std::string::npos; at = pdf.find("/Subtype /Image", at + 1)) ++images;
  CHECK(images == 1);
  CHECK(slurp(dir.file("stderr.txt")).find("warning") == std::string::npos);
}
