#include <doctest/doctest.h>

#include <map>

#include "render/cutter_order.h"
#include "render/cutter_paths.h"
#include "render/cutter_svg.h"
#include "render/hpgl_writer.h"
#include "render/profile.h"
#include "render/registration.h"
#include "core/error.h"
#include "render/cutter_test_util.h"
#include "support/svg_scan.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// A page with one piece: the square ring between (0,0)–(30,30) and (10,10)–(20,20), shifted by (20,20),
/// as eight triangles whose outer and inner sides are cuts (a piece with a hole).
Page ring_page() {
  Page page;
  const Vec2 o(20, 20);
  const Vec2 outer[4] = {{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  const Vec2 inner[4] = {{10, 10}, {20, 10}, {20, 20}, {10, 20}};
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    page.faces.push_back({o + outer[i], o + outer[j], o + inner[j]});
    page.faces.push_back({o + outer[i], o + inner[j], o + inner[i]});
    page.face_piece.push_back(0);
    page.face_piece.push_back(0);
    // Reverse the inner sides so the input has no consistent direction, and repeat one (a shared edge).
    page.cuts.push_back({o + outer[i], o + outer[j]});
    page.cuts.push_back({o + inner[j], o + inner[i]});
  }
  page.cuts.push_back({o + inner[0], o + inner[1]});
  return page;
}

/// Two triangles of one piece meeting at one corner, joined by a third through a hinge: the outline touches
/// itself at (10, 0) and must still be one closed loop around the piece, plus the pocket between them.
Page pinched_page() {
  Page page;
  const Vec2 a(0, 0), b(10, 0), c(20, 0), d(5, 8), e(15, 8), top(10, 16);
  page.faces = {{a, b, d}, {b, c, e}, {d, e, top}};
  page.face_piece = {0, 0, 0};
  // d–e is not a hinge here: the pocket b–e–d is closed by cuts around it.
  page.cuts = {{a, b}, {b, d}, {d, a}, {b, c}, {c, e}, {e, b}, {e, top}, {top, d}, {d, e}};
  return page;
}

double loop_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += p[i].x() * p[(i + 1) % p.size()].y() - p[(i + 1) % p.size()].x() * p[i].y();
  return 0.5 * a;
}

struct SvgPath {
  std::string style, d, group;
};

/// Every element name, and the paths with their group, of a cutter SVG (a small reader for our own output).
std::vector<SvgPath> svg_paths(const std::string& svg, std::set<std::string>& elements) {
  std::vector<SvgPath> out;
  std::string group;
  for (const flowfold::test::SvgTag& tag : flowfold::test::svg_tags(svg)) {
    if (!tag.closing) elements.insert(tag.name);
    if (tag.name == "g") group = tag.closing ? "" : flowfold::test::svg_attr(tag.attrs, "id");
    if (tag.name == "path" && !tag.closing)
      out.push_back({flowfold::test::svg_attr(tag.attrs, "style"), flowfold::test::svg_attr(tag.attrs, "d"), group});
  }
  return out;
}

double polyline_length(const std::vector<Vec2>& p, bool closed) {
  double len = 0;
  for (size_t i = 0; i + 1 < p.size(); ++i) len += (p[i + 1] - p[i]).norm();
  if (closed && p.size() > 1) len += (p.front() - p.back()).norm();
  return len;
}

}  // namespace

TEST_CASE("cutter paths: a piece with a hole gives one outer and one inner loop, every cut once") {
  const Page page = ring_page();
  const CutterPaths p = cutter_paths(page);
  REQUIRE(p.outer.size() == 1);
  REQUIRE(p.inner.size() == 1);
  CHECK(p.open.empty());
  CHECK(p.outer[0].closed);
  CHECK(p.inner[0].closed);
  CHECK(p.outer[0].piece == 0);
  CHECK(path_length(p.outer[0]) == doctest::Approx(120));
  CHECK(path_length(p.inner[0]) == doctest::Approx(40));
  CHECK(std::abs(loop_area(p.outer[0].points)) == doctest::Approx(900));
  CHECK(std::abs(loop_area(p.inner[0].points)) == doctest::Approx(100));
}

TEST_CASE("cutter paths: an outline that touches itself is one closed loop, the pocket an inner cut") {
  const CutterPaths p = cutter_paths(pinched_page());
  REQUIRE(p.outer.size() == 1);
  REQUIRE(p.inner.size() == 1);
  // Outer: a–b–c–e–top–d and back, through b once; pocket b–e–d.
  const double outer = 10 + 10 + std::hypot(5, 8) * 4;
  CHECK(path_length(p.outer[0]) == doctest::Approx(outer));
  CHECK(path_length(p.inner[0]) == doctest::Approx(10 + 2 * std::hypot(5, 8)));
  CHECK(p.outer[0].points.size() == 6);
}

TEST_CASE("cutter paths: dashes cover the pattern's share of a fold, an odd pattern repeats") {
  const Segment s{{0, 0}, {10, 0}};
  double on = 0;
  for (const Segment& d : dash_segment(s, {1, 1})) on += (d.b - d.a).norm();
  CHECK(on == doctest::Approx(5));
  CHECK(dash_segment(s, {1, 1}).size() == 5);
  on = 0;
  for (const Segment& d : dash_segment(s, {2})) on += (d.b - d.a).norm();
  CHECK(on == doctest::Approx(6));  // 2 on, 2 off: 0–2, 4–6, 8–10
  CHECK(dash_segment(s, {}).size() == 1);
}

TEST_CASE("cutter SVG: parses, only g/path, closed outlines, exact colours, mm page, outline = perimeter + tab sides") {
  REQUIRE_MESSAGE(have_program("xmllint"), "xmllint is needed by this test: apt-get install libxml2-utils");
  CutterTempDir dir("cutters-svg");
  for (const LaidOut* l : {&cube_layout(), &ico_one_piece_layout(), &ico_pieces_layout()}) {
    const RenderResult r = write_cutter_svg(l->sheets, dir.file("cut.svg"));
    REQUIRE(r.files.size() == l->sheets.pages.size());
    for (size_t pi = 0; pi < l->sheets.pages.size(); ++pi) {
      const Page& page = l->sheets.pages[pi];
      CAPTURE(pi);
      const std::string svg = slurp(r.files[pi]);
      CHECK(std::system(("xmllint --noout " + r.files[pi] + " > /dev/null 2>&1").c_str()) == 0);
      CHECK(svg.find("width=\"" + format_mm(page.width) + "mm\"") != std::string::npos);
      CHECK(svg.find("height=\"" + format_mm(page.height) + "mm\"") != std::string::npos);
      CHECK(svg.find("viewBox=\"0 0 " + format_mm(page.width) + " " + format_mm(page.height) + "\"") !=
            std::string::npos);
      std::set<std::string> elements;
      const std::vector<SvgPath> paths = svg_paths(svg, elements);
      CHECK(elements == std::set<std::string>{"svg", "g", "path"});
      // Every stroke colour is exactly one of the four (cut, mountain, valley, tab hinge); no fill.
      const std::set<std::string> colours = {kCutColor, kMountainColor, kValleyColor, kTabColor};
      for (const SvgPath& p : paths) {
        const size_t at = p.style.find("stroke:#");
        REQUIRE(at != std::string::npos);
        CHECK(colours.count(p.style.substr(at + 7, 7)) == 1);
      }
      CHECK(svg.find("fill:none") != std::string::npos);
      CHECK(svg.find("fill:#") == std::string::npos);
      CHECK(svg.find("xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\"") != std::string::npos);
      // Score layers first, then the cut layer; every cut path closed and red.
      bool seen_cut = false;
      double outline_total = 0;
      int outlines = 0;
      for (const SvgPath& p : paths) {
        if (p.group == "cut") {
          seen_cut = true;
          CHECK(p.style.find("stroke:#FF0000") != std::string::npos);
          CHECK(p.style.find("stroke-width:0.025") != std::string::npos);
          const auto [pts, closed] = parse_d(p.d);
          CHECK(closed);
          outline_total += polyline_length(pts, closed);
          ++outlines;
        } else {
          CHECK(p.group.rfind("score_", 0) == 0);
          CHECK_FALSE(seen_cut);
        }
      }
      // Independently: pieces on this page from the 3D mesh, tabs from the layout.
      double expected = 0;
      int pieces = 0;
      for (const PlacedPiece& pp : l->sheets.pieces)
        if (std::find(pp.pages.begin(), pp.pages.end(), static_cast<int>(pi)) != pp.pages.end()) {
          expected += piece_cut_perimeter(*l, pp.net_piece);
          ++pieces;
        }
      for (const Tab& t : page.tabs) {
        const auto [sides, base] = tab_sides_and_bases(t);
        expected += sides - base;
      }
      CHECK(outlines == pieces);
      CHECK(outline_total == doctest::Approx(expected).epsilon(1e-5));
    }
  }
}

TEST_CASE("cutter SVG: one piece per outline, perforated folds dashed, same sheets same bytes") {
  const LaidOut& l = ico_one_piece_layout();
  REQUIRE(l.sheets.pages.size() == 1);
  const Page& page = l.sheets.pages[0];
  const CutterPaths p = cutter_paths(page);
  REQUIRE(p.outer.size() == 1);
  CHECK(p.inner.empty());
  CHECK(p.open.empty());
  double expected = piece_cut_perimeter(l, 0);
  for (const Tab& t : page.tabs) expected += tab_sides_and_bases(t).first - tab_sides_and_bases(t).second;
  CHECK(path_length(p.outer[0]) == doctest::Approx(expected).epsilon(1e-6));
  // The loop goes round the piece once: |area| = faces + tabs.
  double area = 0;
  for (const auto& t : page.faces) area += std::abs(loop_area({t[0], t[1], t[2]}));
  for (const Tab& t : page.tabs) area += std::abs(loop_area(t.polygon));
  CHECK(std::abs(loop_area(p.outer[0].points)) == doctest::Approx(area).epsilon(1e-6));

  CutterOptions perforated;
  perforated.perforation = {1, 0.5};
  perforated.mountain = perforated.valley = perforated.tab = FoldAction::Perforate;
  const std::string svg = cutter_svg(page, perforated);
  CHECK(svg.find("stroke:#0000FF;stroke-width:0.025;stroke-linecap:butt;stroke-linejoin:miter;stroke-dasharray:1,0.5") !=
        std::string::npos);
  CHECK(cutter_svg(page) == cutter_svg(page));
  CHECK(cutter_svg(page).find("stroke-dasharray") == std::string::npos);
}

namespace {

struct HpglStroke {
  int pen = 0;
  std::vector<Vec2> points;  ///< mm, page coordinates (y down again)
};

/// Reads back our HPGL: IN, SPn, PUx,y, PDx,y,... (absolute plotting), 40 units per mm.
std::vector<HpglStroke> parse_hpgl(const std::string& text, double page_height, std::string& first_commands) {
  std::vector<HpglStroke> out;
  int pen = 0;
  std::istringstream in(text);
  std::string cmd;
  int n = 0;
  while (std::getline(in, cmd, ';')) {
    cmd.erase(0, cmd.find_first_not_of(" \n\r\t"));
    if (cmd.empty()) continue;
    if (n++ < 2) first_commands += cmd + ";";
    const std::string op = cmd.substr(0, 2), args = cmd.substr(2);
    std::vector<double> nums;
    std::istringstream a(args);
    std::string item;
    while (std::getline(a, item, ',')) nums.push_back(std::stod(item));
    if (op == "SP") pen = static_cast<int>(nums.at(0));
    else if (op == "PU" && nums.size() == 2) out.push_back({pen, {Vec2(nums[0] / 40, page_height - nums[1] / 40)}});
    else if (op == "PD") {
      REQUIRE(!out.empty());
      REQUIRE(nums.size() % 2 == 0);
      for (size_t i = 0; i < nums.size(); i += 2) out.back().points.emplace_back(nums[i] / 40, page_height - nums[i + 1] / 40);
    } else {
      CHECK((op == "IN" || op == "PU"));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("HPGL: IN;SP1; header, the plan's strokes on their tools' pens, each outline one closed stroke") {
  CutterTempDir dir("cutters-hpgl");
  const LaidOut& l = ico_pieces_layout();
  const RenderResult r = write_hpgl(l.sheets, dir.file("cut.plt"));
  REQUIRE(r.files.size() == l.sheets.pages.size());
  double travel = 0;
  for (size_t pi = 0; pi < l.sheets.pages.size(); ++pi) {
    const Page& page = l.sheets.pages[pi];
    std::string head;
    const auto strokes = parse_hpgl(slurp(r.files[pi]), page.height, head);
    CHECK(head == "IN;SP1;");
    const CutterPlan plan = plan_cutter_page(page);
    travel += plan.pen_up_mm;
    REQUIRE(strokes.size() == plan.strokes.size());
    for (size_t i = 0; i < strokes.size(); ++i) {
      const CutterStroke& want = plan.strokes[i];
      CHECK(strokes[i].pen == hpgl_pen(want.tool));
      const auto& pts = strokes[i].points;
      REQUIRE(pts.size() == want.points.size() + (want.closed ? 1 : 0));
      if (want.closed) CHECK((pts.front() - pts.back()).norm() == doctest::Approx(0));  // one closed stroke
      for (size_t k = 0; k < want.points.size(); ++k)
        CHECK((pts[k] - want.points[k]).norm() <= 0.5 / 40 * std::sqrt(2.0) + 1e-12);
    }
    // Each piece (one face each here) is cut out last: its outline after its tab hinges.
    std::map<int, size_t> outline_at, last_fold;
    for (size_t i = 0; i < plan.strokes.size(); ++i)
      (plan.strokes[i].tool == CutterTool::Cut ? outline_at : last_fold)[plan.strokes[i].piece] = i;
    for (const auto& [piece, at] : last_fold) {
      CHECK(piece >= 0);
      REQUIRE(outline_at.count(piece));
      CHECK(at < outline_at[piece]);
    }
    // The cuts: inner and outer loops of the page, each once.
    const CutterPaths paths = cutter_paths(page);
    size_t cuts = 0;
    for (const CutterStroke& s : plan.strokes) cuts += s.tool == CutterTool::Cut;
    CHECK(cuts == paths.inner.size() + paths.outer.size() + paths.open.size());
  }
  CHECK(r.pen_up_mm == doctest::Approx(travel));
}

TEST_CASE("registration: Silhouette type-1 marks where Studio puts them, keep-outs clear of the layout") {
  const SilhouetteMarkOptions o;
  const RegistrationMarks m = silhouette_type1_marks(210, 297, o);
  REQUIRE(m.filled.size() == 7);
  REQUIRE(m.keep_out.size() == 4);
  CHECK(m.filled[0].x0 == 10);
  CHECK(m.filled[0].y0 == 10);
  CHECK(m.filled[0].width() == 5);
  CHECK(m.filled[0].height() == 5);
  // L-mark arms: 20 mm along the paper edges, their outer sides 10 mm in.
  for (int i = 1; i < 7; ++i) {
    CHECK(std::max(m.filled[i].width(), m.filled[i].height()) == doctest::Approx(20));
    CHECK(std::min(m.filled[i].width(), m.filled[i].height()) == doctest::Approx(o.thickness));
    CHECK((m.filled[i].x0 == doctest::Approx(10) || m.filled[i].x1 == doctest::Approx(200)));
    CHECK((m.filled[i].y0 == doctest::Approx(10) || m.filled[i].y1 == doctest::Approx(287)));
  }
  for (const Rect& mark : m.filled) {
    bool covered = false;
    for (const Rect& k : m.keep_out) covered = covered || (k.contains({mark.x0, mark.y0}) && k.contains({mark.x1, mark.y1}));
    CHECK(covered);
  }
  // A layout with the margin they need prints nothing in the keep-outs; the default margin does.
  const LaidOut& l = cube_layout();
  LayoutOptions lo;
  lo.margin = silhouette_margin(o);
  const Sheets clear = layout_sheets(l.mesh, l.net, lo);
  for (const Page& p : clear.pages) CHECK(keeps_clear(p, m));
  Page crowded = l.sheets.pages[0];
  crowded.cuts.push_back({{12, 12}, {14, 14}});
  CHECK_FALSE(keeps_clear(crowded, m));
  CHECK_THROWS_AS(silhouette_type1_marks(40, 40, o), UsageError);
  CHECK(fits_cricut_area(171.45, 234.95));
  CHECK(fits_cricut_area(234.95, 171.45));
  CHECK_FALSE(fits_cricut_area(210, 297));
}

TEST_CASE("profiles: the cutter profiles are built in and parse") {
  const std::vector<std::string> names = builtin_profile_names();
  for (const char* want : {"cricut", "laser", "plotter", "print", "silhouette"})
    CHECK(std::find(names.begin(), names.end(), want) != names.end());
  for (const std::string& n : names) {
    CAPTURE(n);
    CHECK_NOTHROW(load_profile(n));
  }
  CHECK(load_profile("cricut").background.a == 0);  // transparent outside the pieces: Design Space cuts around them
  CHECK(load_profile("laser").cut.color.r == 1.0);
}

TEST_CASE("cutter paths: a tiled piece's page windows give chains that cover every cut once") {
  const LaidOut& l = cube_layout();
  LayoutOptions o;
  o.size_mode = SizeMode::Longest;
  o.size = 250;
  const Sheets s = layout_sheets(l.mesh, l.net, o);
  REQUIRE(s.pages.size() > 1);
  int open_chains = 0;
  for (const Page& page : s.pages) {
    // Distinct cut segments of the page, written independently: end points rounded to 1e-7 mm.
    std::set<std::array<long long, 4>> distinct;
    double expected = 0;
    for (const Segment& seg : page.cuts) {
      std::array<long long, 2> a{std::llround(seg.a.x() * 1e7), std::llround(seg.a.y() * 1e7)};
      std::array<long long, 2> b{std::llround(seg.b.x() * 1e7), std::llround(seg.b.y() * 1e7)};
      if (b < a) std::swap(a, b);
      if (a != b && distinct.insert({a[0], a[1], b[0], b[1]}).second) expected += (seg.b - seg.a).norm();
    }
    const CutterPaths p = cutter_paths(page);
    double total = 0;
    for (const auto* group : {&p.outer, &p.inner, &p.open})
      for (const CutterPath& c : *group) total += path_length(c);
    CHECK(total == doctest::Approx(expected).epsilon(1e-9));
    open_chains += static_cast<int>(p.open.size());
    // A tile inside a large face has nothing to cut.
    CHECK((cutter_svg(page).find("<path") != std::string::npos) == !(page.cuts.empty() && page.folds.empty()));
  }
  CHECK(open_chains > 0);
}
