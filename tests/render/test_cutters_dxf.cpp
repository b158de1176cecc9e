#include <doctest/doctest.h>

#include <map>

#include "render/cutter_order.h"
#include "render/cutter_paths.h"
#include "core/error.h"
#include "render/dxf_writer.h"
#include "render/cutter_test_util.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// A Python interpreter with ezdxf (Debian's python3-ezdxf lives in /usr/bin/python3, which a pyenv or venv
/// python3 earlier on PATH may not see), or empty.
std::string ezdxf_python() {
  for (const char* py : {"/usr/bin/python3", "python3"})
    if (std::system((std::string(py) + " -c 'import ezdxf' > /dev/null 2>&1").c_str()) == 0) return py;
  return "";
}

/// Reads a DXF with ezdxf (its own parser and audit) and reports, one "key value..." per line: the header's
/// $INSUNITS, each layer's colour, per layer the LWPOLYLINE count, closed count, bounding box, entity count
/// and segment count, and the audit's error and fix counts.
std::map<std::string, std::vector<double>> read_with_ezdxf(const std::string& py, const std::string& dxf,
                                                           const std::string& dir) {
  const std::string script = dir + "/read_dxf.py", report = dir + "/report.txt";
  std::ofstream(script) << R"PY(
import sys, ezdxf
doc = ezdxf.readfile(sys.argv[1])
out = open(sys.argv[2], "w")
out.write("insunits %d\n" % doc.header.get("$INSUNITS", -1))
auditor = doc.audit()
out.write("audit_errors %d\n" % len(auditor.errors))
out.write("audit_fixes %d\n" % len(auditor.fixes))
for layer in doc.layers:
    out.write("layer_%s %d\n" % (layer.dxf.name, layer.color))
stats = {}
for e in doc.modelspace():
    name = e.dxf.layer
    s = stats.setdefault(name, [0, 0, 1e300, 1e300, -1e300, -1e300, 0, 0])
    s[6] += 1
    if e.dxftype() != "LWPOLYLINE":
        continue
    s[0] += 1
    if e.closed:
        s[1] += 1
    s[7] += len(e) - 1 + (1 if e.closed else 0)
    for x, y in e.vertices():
        s[2] = min(s[2], x); s[3] = min(s[3], y); s[4] = max(s[4], x); s[5] = max(s[5], y)
for name, s in sorted(stats.items()):
    out.write("entities_%s %s\n" % (name, " ".join(repr(v) for v in s)))
)PY";
  REQUIRE(std::system((py + " " + script + " " + dxf + " " + report).c_str()) == 0);
  std::map<std::string, std::vector<double>> r;
  std::istringstream in(slurp(report));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    double v;
    while (ls >> v) r[key].push_back(v);
  }
  return r;
}

}  // namespace

TEST_CASE("DXF: ezdxf reads and audits it clean: mm, a layer per tool, closed outlines, bbox = the layout's, Y up") {
  const std::string py = ezdxf_python();
  REQUIRE_MESSAGE(!py.empty(), "python3 with ezdxf is needed by this test: apt-get install python3-ezdxf");
  CutterTempDir dir("cutters-dxf");
  for (const LaidOut* l : {&cube_layout(), &ico_one_piece_layout(), &ico_pieces_layout()}) {
    const RenderResult res = write_dxf(l->sheets, dir.file("cut.dxf"));
    REQUIRE(res.files.size() == l->sheets.pages.size());
    for (size_t pi = 0; pi < res.files.size(); ++pi) {
      const Page& page = l->sheets.pages[pi];
      CAPTURE(pi);
      auto r = read_with_ezdxf(py, res.files[pi], dir.path.string());
      CHECK(r["insunits"] == std::vector<double>{4});
      CHECK(r["audit_errors"] == std::vector<double>{0});
      CHECK(r["audit_fixes"] == std::vector<double>{0});  // every object with the owner strict readers expect
      CHECK(r["layer_CUT"] == std::vector<double>{1});
      CHECK(r["layer_SCORE_MOUNTAIN"] == std::vector<double>{5});
      CHECK(r["layer_SCORE_VALLEY"] == std::vector<double>{3});
      CHECK(r["layer_SCORE_TAB"] == std::vector<double>{6});
      CHECK(r["layer_ENGRAVE"] == std::vector<double>{7});
      const CutterPaths paths = cutter_paths(page);
      const auto& cut = r["entities_CUT"];
      REQUIRE(cut.size() == 8);
      CHECK(cut[0] == paths.outer.size() + paths.inner.size());
      CHECK(cut[1] == cut[0]);  // every cut polyline closed
      CHECK(cut[6] == cut[0]);  // nothing else on CUT
      // Bounding box of the cuts, from the page's own segments, y flipped (Y up, origin bottom-left).
      double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
      for (const Segment& s : page.cuts)
        for (const Vec2& p : {s.a, s.b}) {
          x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
          y0 = std::min(y0, page.height - p.y()), y1 = std::max(y1, page.height - p.y());
        }
      CHECK(cut[2] == doctest::Approx(x0).epsilon(1e-9));
      CHECK(cut[3] == doctest::Approx(y0).epsilon(1e-9));
      CHECK(cut[4] == doctest::Approx(x1).epsilon(1e-9));
      CHECK(cut[5] == doctest::Approx(y1).epsilon(1e-9));
      // Each fold kind on its own layer: as many segments as the print draws folds of that kind.
      std::map<FoldKind, double> printed;
      for (const FoldLine& f : page.folds) printed[f.kind] += 1;
      for (const auto& [layer, kind] : std::vector<std::pair<std::string, FoldKind>>{
               {"SCORE_MOUNTAIN", FoldKind::Mountain}, {"SCORE_VALLEY", FoldKind::Valley}, {"SCORE_TAB", FoldKind::Tab}}) {
        CAPTURE(layer);
        const auto& e = r["entities_" + layer];
        if (printed[kind] == 0) {
          CHECK(e.empty());
          continue;
        }
        REQUIRE(e.size() == 8);
        CHECK(e[7] == printed[kind]);
        CHECK(e[6] == e[0]);  // only polylines
      }
      // Engraved labels: closed glyph outlines, inside the printable area.
      const auto& engrave = r["entities_ENGRAVE"];
      REQUIRE(engrave.size() == 8);
      CHECK(engrave[0] > 0);
      CHECK(engrave[1] == engrave[0]);
      CHECK(engrave[2] >= page.printable.x0);
      CHECK(engrave[4] <= page.printable.x1);
      CHECK(engrave[3] >= page.height - page.printable.y1);
      CHECK(engrave[5] <= page.height - page.printable.y0);
    }
  }
}

TEST_CASE("DXF: perforated folds become dashes on SCORE, same sheets same bytes") {
  const std::string py = ezdxf_python();
  REQUIRE_MESSAGE(!py.empty(), "python3 with ezdxf is needed by this test: apt-get install python3-ezdxf");
  CutterTempDir dir("cutters-dxf2");
  const LaidOut& l = cube_layout();
  DxfOptions o;
  o.cutter.perforation = {1, 1};
  o.cutter.mountain = o.cutter.valley = o.cutter.tab = FoldAction::Perforate;
  write_dxf(l.sheets, dir.file("a.dxf"), o);
  write_dxf(l.sheets, dir.file("b.dxf"), o);
  CHECK(slurp(dir.file("a.dxf")) == slurp(dir.file("b.dxf")));
  auto r = read_with_ezdxf(py, dir.file("a.dxf"), dir.path.string());
  std::map<CutterTool, double> dashes;
  const CutterPlan plan = plan_cutter_page(l.sheets.pages[0], o.cutter);
  for (const CutterStroke& s : plan.strokes)
    if (s.tool != CutterTool::Cut)
      dashes[s.tool] += static_cast<double>(dash_polyline(s.points, s.closed, o.cutter.perforation).size());
  double total = 0;
  for (const auto& [layer, tool] : std::vector<std::pair<std::string, CutterTool>>{
           {"SCORE_MOUNTAIN", CutterTool::Mountain}, {"SCORE_VALLEY", CutterTool::Valley}, {"SCORE_TAB", CutterTool::Tab}}) {
    if (dashes[tool] == 0) continue;
    REQUIRE(r["entities_" + layer].size() == 8);
    CHECK(r["entities_" + layer][0] == dashes[tool]);
    total += dashes[tool];
  }
  CHECK(total > cutter_paths(l.sheets.pages[0]).scores.size());
  CHECK_THROWS_AS(write_dxf(l.sheets, "/nonexistent-dir/x.dxf"), OutputError);
}
