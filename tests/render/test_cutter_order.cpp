#include <doctest/doctest.h>

#include <map>
#include <optional>

#include "mesh/decimate.h"
#include "mesh/validate.h"
#include "render/cutter_order.h"
#include "render/cutter_svg.h"
#include "render/hpgl_writer.h"
#include "render/cutter_test_util.h"
#include "support/svg_scan.h"
#include "support/test_models.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// An undirected segment with its ends rounded to 1e-4 mm (what the writers print), smaller end first.
using SegKey = std::array<long long, 4>;
SegKey seg_key(const Vec2& a, const Vec2& b) {
  std::array<long long, 2> p{std::llround(a.x() * 1e4), std::llround(a.y() * 1e4)};
  std::array<long long, 2> q{std::llround(b.x() * 1e4), std::llround(b.y() * 1e4)};
  if (q < p) std::swap(p, q);
  return {p[0], p[1], q[0], q[1]};
}

/// Every segment a polyline draws (the closing one too), into `out` (a multiset: a segment drawn twice counts twice).
void add_segments(const std::vector<Vec2>& pts, bool closed, std::multiset<SegKey>& out) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) out.insert(seg_key(pts[i], pts[i + 1]));
  if (closed && pts.size() > 2) out.insert(seg_key(pts.back(), pts.front()));
}

std::multiset<SegKey> plan_segments(const CutterPlan& plan, std::optional<CutterTool> tool = std::nullopt) {
  std::multiset<SegKey> out;
  for (const CutterStroke& s : plan.strokes)
    if (!tool || s.tool == *tool) add_segments(s.points, s.closed, out);
  return out;
}

/// Pen-up travel recomputed here from the strokes alone (no perforation).
double travel_of(const CutterPlan& plan) {
  double t = 0;
  Vec2 pos = plan.start;
  for (const CutterStroke& s : plan.strokes) {
    t += (s.points.front() - pos).norm();
    pos = s.closed ? s.points.front() : s.points.back();
  }
  return t;
}

/// A piece's outline is drawn after every other stroke of that piece (it is cut free last).
void check_outline_last(const CutterPlan& plan, const Page& page) {
  const CutterPaths paths = cutter_paths(page);
  std::map<int, size_t> last_other, outline;
  for (size_t i = 0; i < plan.strokes.size(); ++i) {
    const CutterStroke& s = plan.strokes[i];
    bool is_outer = false;
    if (s.tool == CutterTool::Cut && s.closed)
      for (const CutterPath& o : paths.outer)
        if (o.piece == s.piece && std::abs(path_length(o) - path_length({s.points, true, s.piece})) < 1e-9) is_outer = true;
    if (is_outer) outline[s.piece] = i;
    else last_other[s.piece] = i;
  }
  for (const auto& [piece, at] : outline) {
    CAPTURE(piece);
    if (last_other.count(piece)) CHECK(last_other[piece] < at);
  }
}

/// A real model laid out at 100 mm tall, as the main job would: the bunny decimated to 562 faces, the spider.
struct RealLayout {
  std::string name;
  Sheets sheets;
};
std::vector<RealLayout> real_layouts() {
  std::vector<RealLayout> out;
  for (const auto& [rel, faces] : std::vector<std::pair<std::string, int>>{
           {"bunny/bunny.obj", 562}, {"assimp-testmodels/root/usr/share/assimp/models/OBJ/spider.obj", 0}}) {
    const std::string path = flowfold::test::fetched_model(rel);
    if (path.empty()) continue;
    Mesh mesh = load_valid_mesh(path);
    if (faces > 0) {
      DecimateOptions d;
      d.target_faces = faces;
      mesh = decimate_mesh(mesh, d);
    }
    const Net net = tabu_net(mesh);
    LayoutOptions o;
    o.size_mode = SizeMode::Height;
    o.size = 100;
    o.title = rel;
    out.push_back({rel, layout_sheets(mesh, net, o)});
  }
  return out;
}

}  // namespace

TEST_CASE("join_segments: a square is one closed polyline, a T two, a star of four arms two, each segment once") {
  const Vec2 a(0, 0), b(10, 0), c(10, 10), d(0, 10), m(5, 5);
  const auto square = join_segments({{a, b}, {c, b}, {c, d}, {d, a}});
  REQUIRE(square.size() == 1);
  CHECK(square[0].closed);
  CHECK(square[0].points.size() == 4);
  const auto tee = join_segments({{a, b}, {b, c}, {b, Vec2(20, 0)}});
  CHECK(tee.size() == 2);  // three ends of odd degree plus the junction: two polylines
  const auto star = join_segments({{m, a}, {m, b}, {m, c}, {m, d}});
  CHECK(star.size() == 2);
  for (const auto* strokes : {&square, &tee, &star}) {
    std::multiset<SegKey> got;
    for (const CutterStroke& s : *strokes) add_segments(s.points, s.closed, got);
    CHECK(got.size() == (strokes == &tee ? 3u : 4u));
  }
  // Two separate segments stay two; a segment given twice is drawn twice (a multigraph, nothing dropped).
  CHECK(join_segments({{a, b}, {c, d}}).size() == 2);
  std::multiset<SegKey> twice;
  for (const CutterStroke& s : join_segments({{a, b}, {b, a}})) add_segments(s.points, s.closed, twice);
  CHECK(twice.count(seg_key(a, b)) == 2);
}

TEST_CASE("dash_polyline: the pattern runs on across corners and covers its share of the length") {
  // An L of 5 + 5 mm, 2 on 1 off: on 0-2, 3-5, 6-8, 9-10 -> 7 mm in four dashes, the second turning the corner.
  const auto dashes = dash_polyline({{0, 0}, {5, 0}, {5, 5}}, false, {2, 1});
  REQUIRE(dashes.size() == 4);
  double on = 0;
  for (const auto& d : dashes)
    for (size_t i = 0; i + 1 < d.size(); ++i) on += (d[i + 1] - d[i]).norm();
  CHECK(on == doctest::Approx(7));
  CHECK(dashes[1].size() == 3);  // (3,0) -> (5,0) -> (5,0)... through the corner
  CHECK(dash_polyline({{0, 0}, {5, 0}}, false, {}).size() == 1);
  // A closed square of 40 mm, 1 on 1 off: 20 dashes.
  CHECK(dash_polyline({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true, {1, 1}).size() == 20);
}

TEST_CASE("cutter plan: mountain, valley and tab folds on their own tools, counts equal to the print's folds") {
  for (const LaidOut* l : {&cube_layout(), &ico_one_piece_layout(), &ico_pieces_layout()}) {
    for (const Page& page : l->sheets.pages) {
      const CutterPlan plan = plan_cutter_page(page);
      std::map<FoldKind, std::multiset<SegKey>> printed;
      for (const FoldLine& f : page.folds) printed[f.kind].insert(seg_key(f.line.a, f.line.b));
      CHECK(plan_segments(plan, CutterTool::Mountain) == printed[FoldKind::Mountain]);
      CHECK(plan_segments(plan, CutterTool::Valley) == printed[FoldKind::Valley]);
      CHECK(plan_segments(plan, CutterTool::Tab) == printed[FoldKind::Tab]);
      // The SVG: one Inkscape layer per tool, its colour on every path, the same segments.
      std::map<std::string, std::multiset<SegKey>> layer_segments;
      std::string layer;
      for (const flowfold::test::SvgTag& tag : flowfold::test::svg_tags(cutter_svg(plan, page, {}))) {
        if (tag.name == "g" && !tag.closing) {
          layer = flowfold::test::svg_attr(tag.attrs, "id");
          CHECK(flowfold::test::svg_attr(tag.attrs, "inkscape:groupmode") == "layer");
          CHECK(flowfold::test::svg_attr(tag.attrs, "inkscape:label") == layer);
        }
        if (tag.name != "path" || tag.closing) continue;
        const std::string style = flowfold::test::svg_attr(tag.attrs, "style");
        const char* want = layer == "score_mountain" ? kMountainColor
                           : layer == "score_valley" ? kValleyColor
                           : layer == "score_tab"    ? kTabColor
                                                     : kCutColor;
        CHECK(style.find(std::string("stroke:") + want) != std::string::npos);
        const auto [pts, closed] = parse_d(flowfold::test::svg_attr(tag.attrs, "d"));
        add_segments(pts, closed, layer_segments[layer]);
      }
      CHECK(layer_segments["score_mountain"] == printed[FoldKind::Mountain]);
      CHECK(layer_segments["score_valley"] == printed[FoldKind::Valley]);
      CHECK(layer_segments["score_tab"] == printed[FoldKind::Tab]);
      // HPGL: pen 2 mountains, pen 3 valleys, pen 4 tab hinges, pen 1 cuts; the same strokes as the plan.
      const std::string hpgl = hpgl_program(plan, page, {});
      std::map<int, size_t> pen_strokes;
      int pen = 1;
      for (size_t at = 0; at < hpgl.size();) {
        const size_t end = hpgl.find(';', at);
        if (end == std::string::npos) break;
        const std::string cmd = hpgl.substr(at, end - at);
        at = end + 1;
        const size_t op = cmd.find_first_not_of("\n");
        if (op == std::string::npos) continue;
        if (cmd.compare(op, 2, "SP") == 0) pen = std::stoi(cmd.substr(op + 2));
        if (cmd.compare(op, 2, "PU") == 0 && cmd.size() > op + 2) ++pen_strokes[pen];
      }
      std::map<int, size_t> want;
      for (const CutterStroke& s : plan.strokes) ++want[hpgl_pen(s.tool)];
      CHECK(pen_strokes == want);
    }
  }
}

TEST_CASE("cutter plan: a skipped kind is left out, perforated kinds are dashed, the rest scored") {
  const Page& page = ico_one_piece_layout().sheets.pages[0];
  CutterOptions o;
  o.valley = FoldAction::Skip;
  o.mountain = FoldAction::Perforate;
  o.perforation = {1, 0.5};
  const CutterPlan plan = plan_cutter_page(page, o);
  size_t mountains = 0;
  for (const CutterStroke& s : plan.strokes) {
    CHECK(s.tool != CutterTool::Valley);
    CHECK(s.perforated == (s.tool == CutterTool::Mountain));
    mountains += s.tool == CutterTool::Mountain;
  }
  CHECK(mountains > 0);
  const std::string svg = cutter_svg(plan, page, o);
  CHECK(svg.find("id=\"score_valley\"") == std::string::npos);
  CHECK(svg.find("stroke:#0000FF;stroke-width:0.025;stroke-linecap:butt;stroke-linejoin:miter;stroke-dasharray:1,0.5") !=
        std::string::npos);
  CHECK(svg.find("stroke:#FF00FF;stroke-width:0.025;stroke-linecap:butt;stroke-linejoin:miter\"") != std::string::npos);
  // HPGL dashes: more pen-down strokes on pen 2 than polylines, travel counts their gaps.
  CHECK(plan.pen_up_mm > pen_up_travel(plan.strokes, plan.start, {}));
}

TEST_CASE("cutter plan: on real models the order cuts pen-up travel, draws every segment once, outlines last") {
  const std::vector<RealLayout> layouts = real_layouts();
  if (layouts.empty()) {
    MESSAGE("FLOWFOLD_TEST_MODELS not set or without the bunny and the spider: skipped");
    return;
  }
  for (const RealLayout& r : layouts) {
    CAPTURE(r.name);
    double before = 0, after = 0;
    for (const Page& page : r.sheets.pages) {
      CutterOptions page_order;
      page_order.order_paths = false;
      const CutterPlan plain = plan_cutter_page(page, page_order);
      const CutterPlan ordered = plan_cutter_page(page);
      // Same multiset of segments, and those are the page's folds and distinct cuts.
      CHECK(plan_segments(ordered) == plan_segments(plain));
      std::multiset<SegKey> page_segments;
      for (const FoldLine& f : page.folds) page_segments.insert(seg_key(f.line.a, f.line.b));
      std::set<SegKey> cuts;
      for (const Segment& s : page.cuts)
        if (seg_key(s.a, s.b)[0] != seg_key(s.a, s.b)[2] || seg_key(s.a, s.b)[1] != seg_key(s.a, s.b)[3])
          cuts.insert(seg_key(s.a, s.b));
      page_segments.insert(cuts.begin(), cuts.end());
      CHECK(plan_segments(ordered) == page_segments);
      CHECK(ordered.strokes.size() <= plain.strokes.size());  // folds joined into polylines
      CHECK(ordered.pen_up_mm == doctest::Approx(travel_of(ordered)));
      check_outline_last(ordered, page);
      CHECK(hpgl_program(plan_cutter_page(page), page, {}) == hpgl_program(ordered, page, {}));  // deterministic
      before += plain.pen_up_mm;
      after += ordered.pen_up_mm;
    }
    MESSAGE(r.name << ": pen-up travel " << before / 1000 << " m in page order, " << after / 1000 << " m ordered");
    CHECK(after < 0.25 * before);
  }
}
