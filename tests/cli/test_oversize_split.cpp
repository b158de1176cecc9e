// `--oversize split` as a user runs it: a model far larger than a page comes out as parts that each fit a page,
// against `--oversize tile` and `shrink` on the same input, read back with qpdf, pdfinfo and pdftoppm.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "support/cli_support.h"

namespace fs = std::filesystem;

namespace {

using flowfold::test::pdf_pages;
using flowfold::test::run_command;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

}  // namespace

TEST_CASE("--oversize split: parts on whole pages, no tiles; tile needs tiles, shrink one page; PDFs parse") {
  const fs::path dir = scratch_dir("split");
  const std::string model = std::string(FLOWFOLD_SOURCE_DIR) + "/examples/icosphere.obj";
  const std::string args = model + " --max-iterations 2000 --time-limit 0 --seed 3 --height 400";
  const auto split = run_flowfold(args + " --oversize split -o " + (dir / "split.pdf").string());
  INFO(split.out);
  REQUIRE(split.code == 0);
  CHECK(split.out.find("split into") != std::string::npos);
  CHECK(split.out.find("tiled") == std::string::npos);
  const auto tile = run_flowfold(args + " --oversize tile -o " + (dir / "tile.pdf").string());
  REQUIRE(tile.code == 0);
  CHECK(tile.out.find("tiled over") != std::string::npos);
  const auto shrink = run_flowfold(args + " --oversize shrink -o " + (dir / "shrink.pdf").string());
  REQUIRE(shrink.code == 0);
  CHECK(shrink.out.find("shrunk") != std::string::npos);
  for (const char* name : {"split.pdf", "tile.pdf", "shrink.pdf"}) {
    CAPTURE(name);
    CHECK(run_command("qpdf --check " + (dir / name).string()).code == 0);
  }
  const int split_pages = pdf_pages(dir / "split.pdf");
  CHECK(split_pages > 1);
  CHECK(pdf_pages(dir / "shrink.pdf") <= 3);  // two sheets at most and the assembly guide
  CHECK(pdf_pages(dir / "tile.pdf") > 1);
  // Page numbers of split parts carry no tiling instructions.
  const auto text = run_command("pdftotext " + (dir / "split.pdf").string() + " -");
  CHECK(text.out.find("join to the right") == std::string::npos);
  CHECK(text.out.find("join below") == std::string::npos);
  CHECK(text.out.find("page " + std::to_string(split_pages) + " of " + std::to_string(split_pages)) != std::string::npos);
  // Same bytes for the same seed.
  REQUIRE(run_flowfold(args + " -q --oversize split -o " + (dir / "again.pdf").string()).code == 0);
  CHECK(flowfold::test::read_file(dir / "split.pdf") == flowfold::test::read_file(dir / "again.pdf"));
  fs::remove_all(dir);
}
