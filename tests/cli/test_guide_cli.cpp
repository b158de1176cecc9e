// The assembly guide as a user gets it: on by default for prints, its pages counted and named in the summary
// and in the PDF, the same bytes for the same seed, refused with cutter files; split parts in the guide.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "support/cli_support.h"

namespace fs = std::filesystem;

namespace {

using flowfold::test::read_file;
using flowfold::test::pdf_pages;
using flowfold::test::run_command;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

std::string model(const char* name) { return std::string(FLOWFOLD_SOURCE_DIR) + "/examples/" + name; }

}  // namespace

TEST_CASE("guide CLI: last page of the PDF, counted in the summary and the page numbers, deterministic") {
  const fs::path dir = scratch_dir("guide-cli");
  const std::string args = model("icosphere.obj") + " --max-iterations 2000 --time-limit 0 --seed 3 --height 400";
  const auto r = run_flowfold(args + " -o " + (dir / "g.pdf").string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  const int pages = pdf_pages(dir / "g.pdf");
  REQUIRE(pages > 2);  // split parts on several sheets, then the guide
  CHECK(r.out.find("(" + std::to_string(pages) + " pages, the last the assembly guide)") != std::string::npos);
  const std::string text = run_command("pdftotext " + (dir / "g.pdf").string() + " -").out;
  CHECK(text.find("page 1 of " + std::to_string(pages)) != std::string::npos);
  CHECK(text.find("page " + std::to_string(pages) + " of " + std::to_string(pages) + ", assembly guide") !=
        std::string::npos);
  // Every split part is listed with its neighbours: "B  page 1  joins A, C".
  CHECK(text.find("Assembly guide") != std::string::npos);
  CHECK(text.find("joins") != std::string::npos);
  CHECK(run_command("qpdf --check " + (dir / "g.pdf").string()).code == 0);
  REQUIRE(run_flowfold(args + " -q -o " + (dir / "again.pdf").string()).code == 0);
  CHECK(read_file(dir / "g.pdf") == read_file(dir / "again.pdf"));
  // --guide none: one page fewer; pieces: cards after the page.
  REQUIRE(run_flowfold(args + " -q --guide none -o " + (dir / "none.pdf").string()).code == 0);
  CHECK(pdf_pages(dir / "none.pdf") == pages - 1);
  REQUIRE(run_flowfold(args + " -q --guide pieces -o " + (dir / "cards.pdf").string()).code == 0);
  // One "joins" line per split part in the guide's list; with `pieces`, one card per part on the pages after.
  auto count_joins = [](const std::string& t) {
    int n = 0;
    for (size_t at = t.find("joins"); at != std::string::npos; at = t.find("joins", at + 1)) ++n;
    return n;
  };
  const int parts = count_joins(text);
  REQUIRE(parts > 20);
  const int with_cards = pdf_pages(dir / "cards.pdf");
  CHECK(with_cards > pages);
  const std::string cards = run_command("pdftotext -f " + std::to_string(pages + 1) + " " + (dir / "cards.pdf").string() + " -").out;
  CHECK(count_joins(cards) == parts);
  fs::remove_all(dir);
}

TEST_CASE("guide CLI: none by default for cutter files, and asking for one with them is a usage error") {
  const fs::path dir = scratch_dir("guide-cutter");
  const auto dxf = run_flowfold(model("icosphere.obj") + " -o " + (dir / "c.dxf").string());
  CHECK(dxf.code == 0);
  CHECK(dxf.out.find("assembly guide") == std::string::npos);
  const auto bad = run_flowfold(model("icosphere.obj") + " --guide page -o " + (dir / "c.dxf").string());
  CHECK(bad.code == 2);
  CHECK(bad.out.find("--guide page needs a printed output") != std::string::npos);
  const auto typo = run_flowfold(model("icosphere.obj") + " --guide pages -o " + (dir / "c.pdf").string());
  CHECK(typo.code == 2);
  fs::remove_all(dir);
}
