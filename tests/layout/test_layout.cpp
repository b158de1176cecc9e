#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <set>

#include "core/error.h"
#include "layout/labels.h"
#include "layout/layout.h"
#include "layout/split.h"
#include "layout/layout_test_nets.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// Every point a page draws, label boxes included (a generous box: width estimate and height both ways).
std::vector<Vec2> ink_points(const Page& page) {
  std::vector<Vec2> pts;
  for (const auto& s : page.cuts) pts.insert(pts.end(), {s.a, s.b});
  for (const auto& f : page.folds) pts.insert(pts.end(), {f.line.a, f.line.b});
  for (const auto& t : page.tabs) pts.insert(pts.end(), t.polygon.begin(), t.polygon.end());
  for (const auto& t : page.faces) pts.insert(pts.end(), t.begin(), t.end());
  for (const auto& m : page.marks) pts.insert(pts.end(), {m.line.a, m.line.b});
  for (const auto& l : page.labels) {
    const double w = l.max_width > 0 ? std::min(l.max_width, estimate_text_width(l.text, l.height))
                                     : estimate_text_width(l.text, l.height);
    const Vec2 u(std::cos(l.angle_rad), std::sin(l.angle_rad)), n(-u.y(), u.x());
    for (double su : {-0.5, 0.5})
      for (double sn : {-0.5, 0.5}) pts.push_back(l.center + u * (su * w) + n * (sn * l.height));
  }
  return pts;
}

/// True when segment ab enters the label's text box (shrunk by `inset` mm): Liang-Barsky clipping in the
/// label's own frame.
bool segment_hits_label(const Segment& s, const Label& l, double inset) {
  const double w = std::min(l.max_width > 0 ? l.max_width : 1e300, estimate_text_width(l.text, l.height));
  const Vec2 u(std::cos(l.angle_rad), std::sin(l.angle_rad)), n(-u.y(), u.x());
  const Vec2 a(u.dot(s.a - l.center), n.dot(s.a - l.center)), b(u.dot(s.b - l.center), n.dot(s.b - l.center));
  const double hx = w / 2 - inset, hy = l.height / 2 - inset;
  if (hx <= 0 || hy <= 0) return false;
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() + hx, hx - a.x(), a.y() + hy, hy - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

void check_sheets_valid(const Sheets& sheets, bool expect_no_tiles = true) {
  for (const Page& page : sheets.pages) {
    if (expect_no_tiles) REQUIRE_FALSE(page.tiled);
    for (const Vec2& p : ink_points(page)) {
      CHECK(p.x() >= page.printable.x0 - 1e-9);
      CHECK(p.x() <= page.printable.x1 + 1e-9);
      CHECK(p.y() >= page.printable.y0 - 1e-9);
      CHECK(p.y() <= page.printable.y1 + 1e-9);
    }
    CHECK(page_overlaps(page) == 0);
    // Edge ids never cross a drawn line.
    int crossings = 0;
    for (const Label& l : page.labels) {
      if (l.kind != LabelKind::EdgeId) continue;
      for (const auto& c : page.cuts) crossings += segment_hits_label(c, l, 0.05);
      for (const auto& f : page.folds) crossings += segment_hits_label(f.line, l, 0.05);
    }
    CHECK(crossings == 0);
  }
  // Every cut edge pair's id is printed exactly twice.
  std::map<std::string, int> count;
  for (const Page& page : sheets.pages)
    for (const Label& l : page.labels)
      if (l.kind == LabelKind::EdgeId) ++count[l.text];
  CHECK(static_cast<int>(count.size()) == sheets.cut_pairs);
  for (int id = 1; id <= sheets.cut_pairs; ++id) CHECK(count[edge_id_text(id)] == 2);
}

}  // namespace

TEST_CASE("cube: one page, folds all mountain, ids twice, tabs clear of everything, ink inside margins") {
  const Mesh cube = make_cube(1.0);
  const Net net = tabu_net(cube);
  REQUIRE(net.overlaps == 0);
  for (TabMode tabs : {TabMode::One, TabMode::Both, TabMode::Alternate, TabMode::None}) {
    LayoutOptions o;
    o.tabs = tabs;
    const Sheets s = layout_sheets(cube, net, o);
    REQUIRE(s.pages.size() == 1);
    check_sheets_valid(s);
    int mountains = 0, tab_folds = 0;
    for (const FoldLine& f : s.pages[0].folds) {
      CHECK(f.kind != FoldKind::Valley);
      mountains += f.kind == FoldKind::Mountain;
      tab_folds += f.kind == FoldKind::Tab;
      if (f.kind == FoldKind::Mountain) CHECK(f.angle_deg == doctest::Approx(90));
    }
    // Independently: the bent hinges are the tree edges between faces with different normals.
    int bent = 0;
    for (int f = 0; f < cube.num_faces(); ++f)
      if (net.parent[f] >= 0 && face_area_vector(cube.positions, cube.faces[f])
                                        .normalized()
                                        .dot(face_area_vector(cube.positions, cube.faces[net.parent[f]]).normalized()) < 0.5)
        ++bent;
    CHECK(mountains == bent);
    CHECK(s.cut_pairs == 18 - 11);  // 18 edges, 11 tree hinges
    if (tabs == TabMode::One || tabs == TabMode::Alternate) CHECK(tab_folds + s.tabs_dropped == 7);
    if (tabs == TabMode::Both) CHECK(tab_folds + s.tabs_dropped == 14);
    if (tabs == TabMode::None) CHECK(s.pages[0].tabs.empty());
    CHECK(static_cast<int>(s.pages[0].tabs.size()) == tab_folds);
  }
}

TEST_CASE("L-shaped prism: the concave edge is a valley, every other bent hinge a mountain") {
  const Mesh m = make_l_prism();
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  const int concave = find_edge(topo, 3, 9);
  REQUIRE(concave >= 0);
  std::vector<char> prefer(topo.num_edges(), 0);
  prefer[concave] = 1;
  const Net net = make_net(m, topo, spanning_forest(topo, prefer));
  LayoutOptions o;
  o.tabs = TabMode::None;
  const Sheets s = layout_sheets(m, net, o);
  // Independently: a hinge is a valley when the child's far corner lies above the parent's plane.
  int expect_valley = 0, expect_mountain = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int p = net.parent[f];
    if (p < 0) continue;
    const Vec3 n = face_area_vector(m.positions, m.faces[p]).normalized();
    int far = -1;
    for (int v : m.faces[f])
      if (std::find(m.faces[p].begin(), m.faces[p].end(), v) == m.faces[p].end()) far = v;
    const double h = n.dot(m.positions[far] - m.positions[m.faces[p][0]]);
    if (h > 1e-9) ++expect_valley;
    if (h < -1e-9) ++expect_mountain;
  }
  CHECK(expect_valley == 1);
  int valley = 0, mountain = 0;
  for (const Page& page : s.pages)
    for (const FoldLine& f : page.folds) {
      valley += f.kind == FoldKind::Valley;
      mountain += f.kind == FoldKind::Mountain;
      if (f.kind == FoldKind::Valley) {
        CHECK(f.angle_deg == doctest::Approx(90));
        // The valley is the concave edge: vertical, length 1 model unit.
        CHECK((f.line.b - f.line.a).norm() == doctest::Approx(s.scale));
      }
    }
  CHECK(valley == expect_valley);
  CHECK(mountain == expect_mountain);
}

TEST_CASE("scale: fold lines are the 3D edge length times the scale; --height sets the real height") {
  const Mesh m = make_ellipsoid(1, 1.0, 2.0, 0.7);
  const Net net = tabu_net(m);
  REQUIRE(net.overlaps == 0);
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  LayoutOptions o;
  o.size_mode = SizeMode::Height;
  o.size = 120;  // mm: Y extent of the ellipsoid is 4 units
  const Sheets s = layout_sheets(m, net, o);
  const BoundingBox bb = bounding_box(m.positions);
  CHECK(s.scale == doctest::Approx(120 / (bb.max.y() - bb.min.y())));
  // Drawn hinge lengths, sorted, against the 3D lengths of the hinge edges that bend at least 3°, sorted.
  std::vector<double> drawn, expected;
  for (const Page& page : s.pages)
    for (const FoldLine& f : page.folds)
      if (f.kind != FoldKind::Tab) drawn.push_back((f.line.b - f.line.a).norm());
  for (int f = 0; f < m.num_faces(); ++f) {
    const int p = net.parent[f];
    if (p < 0) continue;
    const int k = shared_edge(topo, f, p);
    const Vec3 a = m.corner(f, k), b = m.corner(f, (k + 1) % 3);
    const Vec3 n1 = face_area_vector(m.positions, m.faces[f]).normalized();
    const Vec3 n2 = face_area_vector(m.positions, m.faces[p]).normalized();
    if (std::acos(std::clamp(n1.dot(n2), -1.0, 1.0)) * 180 / 3.14159265358979 < 3) continue;
    expected.push_back((b - a).norm() * s.scale);
  }
  std::sort(drawn.begin(), drawn.end());
  std::sort(expected.begin(), expected.end());
  REQUIRE(drawn.size() == expected.size());
  for (size_t i = 0; i < drawn.size(); ++i) CHECK(drawn[i] == doctest::Approx(expected[i]).epsilon(1e-9));
  check_sheets_valid(s);
}

TEST_CASE("default scale fits the net on one page; many pieces pack onto few pages without overlap") {
  const Mesh m = make_icosphere(1);
  SUBCASE("one piece, A4 and Letter, portrait and landscape") {
    const Net net = tabu_net(m);
    for (const char* paper : {"a4", "letter"})
      for (bool landscape : {false, true}) {
        LayoutOptions o;
        o.paper = parse_paper(paper);
        o.landscape = landscape;
        const Sheets s = layout_sheets(m, net, o);
        CHECK(s.pages.size() == 1);
        CHECK(s.pages[0].width == doctest::Approx(landscape ? o.paper.height : o.paper.width));
        check_sheets_valid(s);
      }
  }
  SUBCASE("80 single-face pieces at a fixed scale") {
    const Net net = face_pieces_net(m);
    LayoutOptions o;
    o.size_mode = SizeMode::Scale;
    o.size = 80;  // mm per unit: triangles of about 30 mm
    const Sheets s = layout_sheets(m, net, o);
    // Area bound: the pieces' boxes cannot need fewer pages than their total area over one page's.
    double area = 0;
    for (const PlacedPiece& p : s.pieces) area += p.width * p.height;
    const double page_area = (210 - 20) * (297 - 20 - 6);
    CHECK(s.pages.size() >= static_cast<size_t>(std::ceil(area / page_area)));
    CHECK(s.pages.size() <= static_cast<size_t>(std::ceil(area / page_area)) * 2 + 1);
    CHECK(s.pieces.size() == 80);
    for (const PlacedPiece& p : s.pieces) CHECK(p.pages.size() == 1);
    check_sheets_valid(s);
  }
}

TEST_CASE("oversize: tile over several pages with crop marks, shrink warns") {
  const Mesh m = make_cube(1.0);
  const Net net = tabu_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Longest;
  o.size = 150;  // a cube net is 3 × 4 edges: 450 × 600 mm
  const Sheets tiled = layout_sheets(m, net, o);
  CHECK(tiled.pages.size() > 2);
  int tiles = 0;
  for (const Page& p : tiled.pages)
    if (p.tiled) {
      ++tiles;
      bool has_marks = false;
      for (const Mark& mk : p.marks) has_marks |= mk.kind == MarkKind::CropMark;
      CHECK(has_marks);
      for (const Label& l : p.labels)
        if (l.kind == LabelKind::PageNumber) CHECK(l.text.find("tile") != std::string::npos);
      CHECK(p.printable.contains(Vec2(p.content.x0, p.content.y0)));
      CHECK(p.printable.contains(Vec2(p.content.x1, p.content.y1)));
    }
  CHECK(tiles >= 4);
  CHECK_FALSE(tiled.warnings.empty());

  o.oversize = Oversize::Shrink;
  const Sheets shrunk = layout_sheets(m, net, o);
  CHECK(shrunk.pages.size() <= 2);
  CHECK(shrunk.scale < 150);
  CHECK_FALSE(shrunk.warnings.empty());
  check_sheets_valid(shrunk);
}

TEST_CASE("oversize split: parts fit the page at the requested scale, every face once, lengths kept; vs tile, shrink") {
  const Mesh m = make_ellipsoid(2, 1.0, 1.6, 0.8);
  const Net net = tabu_net(m);
  REQUIRE(net.overlaps == 0);
  REQUIRE(net.pieces.size() == 1);
  LayoutOptions o;
  o.size_mode = SizeMode::Height;
  o.size = 250;  // mm: the one-piece net is several pages wide
  o.oversize = Oversize::Split;
  const Sheets split = layout_sheets(m, net, o);
  o.oversize = Oversize::Tile;
  const Sheets tiled = layout_sheets(m, net, o);
  o.oversize = Oversize::Shrink;
  const Sheets shrunk = layout_sheets(m, net, o);

  // The same requested scale for split and tile; shrink goes below it and keeps one piece.
  CHECK(split.scale == doctest::Approx(tiled.scale));
  CHECK(shrunk.scale < split.scale * 0.9);
  CHECK(shrunk.pieces.size() == 1);
  bool any_tile = false;
  for (const Page& p : tiled.pages) any_tile |= p.tiled;
  CHECK(any_tile);

  REQUIRE(split.pieces.size() > 1);
  CHECK(split.split_cuts == static_cast<int>(split.pieces.size()) - 1);
  CHECK(split.cut_pairs == tiled.cut_pairs + split.split_cuts);  // each cut tree edge is one more pair
  CHECK_FALSE(split.warnings.empty());
  // Ids twice, no overlaps, ink inside the margins, no tiles: every part fits a page at the requested scale.
  check_sheets_valid(split);
  for (size_t i = 0; i < split.pieces.size(); ++i) {
    const PlacedPiece& pp = split.pieces[i];
    CHECK(pp.net_piece == 0);
    CHECK(pp.part == static_cast<int>(i));
    REQUIRE(pp.pages.size() == 1);
    const Rect& c = split.pages[pp.pages[0]].content;
    CHECK(std::max(pp.width, pp.height) <= std::max(c.width(), c.height()) + 1e-9);
    CHECK(std::min(pp.width, pp.height) <= std::min(c.width(), c.height()) + 1e-9);
  }
  // Every face exactly once, each triangle's sides = its 3D sides × the scale.
  std::vector<int> seen(m.num_faces(), 0);
  std::set<int> pieces_drawn;
  for (const Page& page : split.pages)
    for (size_t k = 0; k < page.faces.size(); ++k) {
      const int f = page.face_mesh[k];
      ++seen[f];
      pieces_drawn.insert(page.face_piece[k]);
      for (int a = 0; a < 3; ++a) {
        const double l3 = (m.corner(f, (a + 1) % 3) - m.corner(f, a)).norm();
        CHECK((page.faces[k][(a + 1) % 3] - page.faces[k][a]).norm() == doctest::Approx(l3 * split.scale).epsilon(1e-9));
      }
    }
  for (int f = 0; f < m.num_faces(); ++f) CHECK(seen[f] == 1);
  CHECK(pieces_drawn.size() == split.pieces.size());
  // Piece labels: one per part.
  int piece_labels = 0;
  for (const Page& page : split.pages)
    for (const Label& l : page.labels) piece_labels += l.kind == LabelKind::Piece;
  CHECK(piece_labels == static_cast<int>(split.pieces.size()));
  // A net that fits is left whole.
  o.oversize = Oversize::Split;
  o.size = 60;
  const Sheets small = layout_sheets(m, net, o);
  CHECK(small.pieces.size() == 1);
  CHECK(small.split_cuts == 0);
}

TEST_CASE("split_net: parts are subtrees that fit, every face once, corners untouched; all strategies") {
  const Mesh m = make_ellipsoid(2, 1.0, 1.6, 0.8);
  const Net net = tabu_net(m);
  REQUIRE(net.overlaps == 0);
  for (SplitStrategy strategy : {SplitStrategy::BottomUp, SplitStrategy::BottomUpLargestFirst, SplitStrategy::BfsChunks,
                                 SplitStrategy::Compact}) {
    SplitOptions so;
    so.width = 120, so.height = 80, so.scale = 60 / net.scale, so.pad = 3, so.strategy = strategy;
    const SplitResult r = split_net(net, so);
    CHECK(r.too_large == 0);
    REQUIRE(r.net.pieces.size() > 1);
    CHECK(r.cuts == static_cast<int>(r.net.pieces.size()) - 1);
    REQUIRE(r.source.size() == r.net.pieces.size());
    std::vector<int> part(m.num_faces(), -1);
    for (size_t p = 0; p < r.net.pieces.size(); ++p) {
      const NetPiece& piece = r.net.pieces[p];
      CHECK(r.source[p] == 0);
      CHECK(r.net.parent[piece.root] == -1);
      REQUIRE_FALSE(piece.faces.empty());
      CHECK(piece.faces[0] == piece.root);
      std::vector<Vec2> pts;
      for (int f : piece.faces) {
        CHECK(part[f] == -1);
        part[f] = static_cast<int>(p);
        for (const Vec2& c : r.net.corners[f]) pts.push_back(c * so.scale);
        // Parents come first and stay in the part; a kept hinge is one of the input's.
        if (f != piece.root) {
          CHECK(r.net.parent[f] == net.parent[f]);
          CHECK(part[r.net.parent[f]] == static_cast<int>(p));
        }
      }
      CHECK(fits_area(pts, so.width, so.height, so.pad));
    }
    for (int f = 0; f < m.num_faces(); ++f) {
      CHECK(part[f] >= 0);
      CHECK(r.net.corners[f] == net.corners[f]);
      // Every hinge cut is an input hinge: the new roots are exactly the faces whose parent differs.
      if (r.net.parent[f] != net.parent[f]) CHECK(r.net.parent[f] == -1);
    }
    int new_roots = 0;
    for (int f = 0; f < m.num_faces(); ++f) new_roots += r.net.parent[f] != net.parent[f];
    CHECK(new_roots == r.cuts);
  }
}

TEST_CASE("bad options and mismatched nets are typed errors") {
  const Mesh m = make_cube(1.0);
  const Net net = tabu_net(m);
  LayoutOptions o;
  o.margin = 5;
  CHECK_THROWS_AS(layout_sheets(m, net, o), UsageError);
  o = {};
  o.margin = 100;
  CHECK_THROWS_AS(layout_sheets(m, net, o), UsageError);
  o = {};
  o.tab_angle = 0;
  CHECK_THROWS_AS(layout_sheets(m, net, o), UsageError);
  o = {};
  o.size_mode = SizeMode::Scale;
  o.size = -1;
  CHECK_THROWS_AS(layout_sheets(m, net, o), UsageError);
  Net bad = net;
  bad.parent.pop_back();
  CHECK_THROWS_AS(layout_sheets(m, bad, LayoutOptions{}), TopologyError);
}

TEST_CASE("option errors name the option, never a command-line flag") {
  const Mesh m = make_cube(1.0);
  const Net net = tabu_net(m);
  struct Bad {
    const char* option;
    LayoutOptions o;
  };
  std::vector<Bad> bad;
  auto with = [&](const char* option, auto set) {
    LayoutOptions o;
    set(o);
    bad.push_back({option, o});
  };
  with("margin", [](LayoutOptions& o) { o.margin = 5; });
  with("margin", [](LayoutOptions& o) { o.margin = 100; });
  with("tab_width", [](LayoutOptions& o) { o.tab_width = 0; });
  with("tab_angle", [](LayoutOptions& o) { o.tab_angle = 0; });
  with("flat_angle", [](LayoutOptions& o) { o.flat_angle = 180; });
  with("min_font", [](LayoutOptions& o) { o.min_font = 40; });
  for (const Bad& b : bad) {
    INFO(b.option);
    try {
      layout_sheets(m, net, b.o);
      FAIL("no error");
    } catch (const LayoutOptionError& e) {
      CHECK(e.option == b.option);
      CHECK(std::string(e.what()).find("--") == std::string::npos);
      CHECK(std::string(e.what()).size() > e.detail.size());  // the subject in words, then the detail
      CHECK(std::string(e.what()).find(e.detail) != std::string::npos);
      CHECK(e.code() == kExitUsage);
    }
  }
  for (const char* spec : {"b5", "10x10"}) {
    try {
      parse_paper(spec);
      FAIL("no error");
    } catch (const LayoutOptionError& e) {
      CHECK(e.option == "paper");
      CHECK(std::string(e.what()).find("--") == std::string::npos);
    }
  }
}

TEST_CASE("layout is deterministic") {
  const Mesh m = make_icosphere(1);
  const Net net = face_pieces_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Scale;
  o.size = 60;
  const Sheets a = layout_sheets(m, net, o), b = layout_sheets(m, net, o);
  REQUIRE(a.pages.size() == b.pages.size());
  for (size_t p = 0; p < a.pages.size(); ++p) {
    REQUIRE(a.pages[p].cuts.size() == b.pages[p].cuts.size());
    for (size_t i = 0; i < a.pages[p].cuts.size(); ++i) CHECK(a.pages[p].cuts[i].a == b.pages[p].cuts[i].a);
  }
}

TEST_CASE("tab placement: both strategies keep tabs clear, printable and no steeper than asked; counts add up") {
  const Mesh m = make_ellipsoid(2, 1.0, 1.6, 0.8);
  const Net net = tabu_net(m);
  REQUIRE(net.overlaps == 0);
  for (TabPlacement placement : {TabPlacement::Search, TabPlacement::FirstFit}) {
    LayoutOptions o;  // fit to one page: dense, many tabs do not fit at full size
    o.tab_placement = placement;
    const Sheets s = layout_sheets(m, net, o);
    check_sheets_valid(s);
    int tabs = 0;
    for (const Page& page : s.pages)
      for (const Tab& t : page.tabs) {
        ++tabs;
        const Vec2 a = t.polygon[0], b = t.polygon[1];
        const Vec2 u = (b - a).normalized();
        double h = 0;
        for (size_t i = 2; i < t.polygon.size(); ++i) h = std::max(h, std::abs(u.x() * (t.polygon[i] - a).y() - u.y() * (t.polygon[i] - a).x()));
        CHECK(h >= o.min_tab_width - 1e-9);
        CHECK(h <= o.tab_width + 1e-9);
        // The sides leave the base at no more than the tab angle.
        const Vec2 first_side = t.polygon.back() - a, last_side = t.polygon[2] - b;
        const double ang_a = std::atan2(std::abs(u.x() * first_side.y() - u.y() * first_side.x()), u.dot(first_side));
        const double ang_b = std::atan2(std::abs(u.x() * last_side.y() - u.y() * last_side.x()), -u.dot(last_side));
        CHECK(ang_a * 180 / 3.14159265358979 <= o.tab_angle + 1e-6);
        CHECK(ang_b * 180 / 3.14159265358979 <= o.tab_angle + 1e-6);
      }
    CHECK(tabs + s.tabs_dropped == s.cut_pairs);
    CHECK(s.tabs_shrunk <= tabs);
    CHECK(s.tabs_dropped_slits <= s.tabs_dropped);
    if (s.tabs_dropped > 0) CHECK_FALSE(s.warnings.empty());
  }
}

TEST_CASE("packing: skyline and shelf place every piece once without overlap; the default keeps the fewer pages") {
  const Mesh m = make_icosphere(2);
  const Net net = face_pieces_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Scale;
  o.size = 40;
  o.tabs = TabMode::None;
  std::map<Packing, size_t> pages;
  for (Packing packing : {Packing::Skyline, Packing::Shelf, Packing::Fewest}) {
    o.packing = packing;
    const Sheets s = layout_sheets(m, net, o);
    check_sheets_valid(s);
    std::vector<int> seen(m.num_faces(), 0);
    for (const Page& page : s.pages)
      for (int f : page.face_mesh) ++seen[f];
    for (int f = 0; f < m.num_faces(); ++f) CHECK(seen[f] == 1);
    pages[packing] = s.pages.size();
  }
  CHECK(pages[Packing::Fewest] == std::min(pages[Packing::Skyline], pages[Packing::Shelf]));
}

TEST_CASE("packing by outlines in the layout: split parts with tabs and ids nested without overlap, inside the "
          "margins, every face once, no more pages than the boxes") {
  // An icosphere at 250 mm is split into parts over several pages, so the nesting's search runs (2-30 pages).
  const Mesh m = make_icosphere(2);
  const Net net = tabu_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Longest;
  o.size = 250;
  o.oversize = Oversize::Split;
  o.smaller_parts = false;  // the same parts for every packer
  std::map<Packing, size_t> pages;
  for (Packing packing : {Packing::Skyline, Packing::Shelf, Packing::Nest, Packing::Fewest}) {
    o.packing = packing;
    const Sheets s = layout_sheets(m, net, o);
    CAPTURE(static_cast<int>(packing));
    check_sheets_valid(s);
    std::vector<int> seen(m.num_faces(), 0);
    for (const Page& page : s.pages)
      for (int f : page.face_mesh) ++seen[f];
    for (int f = 0; f < m.num_faces(); ++f) CHECK(seen[f] == 1);
    pages[packing] = s.pages.size();
  }
  CHECK(pages[Packing::Skyline] >= 2);
  CHECK(pages[Packing::Nest] <= std::max(pages[Packing::Skyline], pages[Packing::Shelf]));
  CHECK(pages[Packing::Fewest] == std::min({pages[Packing::Skyline], pages[Packing::Shelf], pages[Packing::Nest]}));
}

TEST_CASE("packing: pieces that fit a page only along its diagonal are nested whole, not tiled, on fewer pages") {
  // A prism 300 mm long on an 8 mm triangle, one piece per face: its six side triangles (300 × 8 mm) fit A4's
  // printable 190 × 277 mm only turned near 56°, which the box packers never do (they tile each over two
  // pages); the nesting turns them to a turn that fits.
  Mesh m;
  const double xy[3][2] = {{0, 0}, {8, 0}, {4, 7}};
  for (const double z : {0.0, 300.0})
    for (const auto& p : xy) m.positions.push_back(Vec3(p[0], p[1], z));
  m.add_face(0, 2, 1);
  m.add_face(3, 4, 5);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    m.add_face(i, j, 3 + j);
    m.add_face(i, 3 + j, 3 + i);
  }
  const Net net = face_pieces_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Scale;
  o.size = 1;
  o.tabs = TabMode::None;
  o.oversize = Oversize::Tile;
  o.packing = Packing::Skyline;
  const Sheets boxes = layout_sheets(m, net, o);
  CHECK(std::count_if(boxes.pages.begin(), boxes.pages.end(), [](const Page& p) { return p.tiled; }) >= 12);
  for (const Packing packing : {Packing::Nest, Packing::Fewest}) {
    o.packing = packing;
    const Sheets s = layout_sheets(m, net, o);
    CAPTURE(static_cast<int>(packing));
    check_sheets_valid(s);  // no tiles, ink inside the margins, no overlaps
    std::vector<int> seen(m.num_faces(), 0);
    for (const Page& page : s.pages)
      for (int f : page.face_mesh) ++seen[f];
    for (int f = 0; f < m.num_faces(); ++f) CHECK(seen[f] == 1);
    CHECK(s.pages.size() < boxes.pages.size());
  }
}
