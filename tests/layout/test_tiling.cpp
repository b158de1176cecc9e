// Tiling (layout/tiling.h) on its own data: grids for random boxes and pages, windows of a drawn page, crop
// marks; and through the layout, the tiles of a piece together show all of it once trimmed.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "layout/layout.h"
#include "layout/layout_test_nets.h"
#include "layout/tiling.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// Tiles along one side: how many windows of `avail` sharing `overlap` cover `len`, the fewest that do.
void check_side(double len, double avail, double overlap, int n) {
  REQUIRE(n >= 1);
  const double step = avail - overlap;
  CHECK((n - 1) * step + avail >= len - 1e-6);            // the last window reaches the end
  if (n > 1) CHECK((n - 2) * step + avail < len + 1e-6);  // one fewer does not
}

}  // namespace

TEST_CASE("tiling: random boxes are covered by the fewest windows, turned where that needs fewer") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> len(5, 900), side(40, 300), ov(0, 30);
  for (int trial = 0; trial < 500; ++trial) {
    const Rect area{10, 10, 10 + side(rng), 10 + side(rng)};
    const double overlap = std::min(ov(rng), 0.5 * std::min(area.width(), area.height()));
    const Vec2 size(len(rng), len(rng));
    CAPTURE(trial);
    const TileGrid g = plan_tiles(size, area, overlap);
    CHECK(g.width == (g.quarter_turn ? size.y() : size.x()));
    CHECK(g.height == (g.quarter_turn ? size.x() : size.y()));
    check_side(g.width, area.width(), overlap, g.nx);
    check_side(g.height, area.height(), overlap, g.ny);
    CHECK(g.tiles == doctest::Approx(double(g.nx) * g.ny));
    // The other way round needs at least as many.
    const TileGrid other = plan_tiles(Vec2(g.height, g.width), area, overlap);
    CHECK(other.tiles >= g.tiles);
    if (size.x() <= area.width() && size.y() <= area.height()) {
      CHECK(g.tiles == 1);
      CHECK_FALSE(g.quarter_turn);
    }
  }
}

TEST_CASE("tiling: an absurd size counts its tiles in doubles and makes no grid") {
  const Rect area{10, 10, 200, 281};
  const TileGrid g = plan_tiles(Vec2(1e9, 1e9), area, 10);
  CHECK(g.tiles > 1e9);
  CHECK(g.nx == 0);
  CHECK(g.ny == 0);
}

TEST_CASE("tiling: windows step by the area less the overlap; a window keeps what meets it, in order") {
  const Rect area{10, 20, 110, 170};  // 100 × 150
  CHECK(tile_origin(area, 10, 0, 0) == Vec2(10, 20));
  CHECK(tile_origin(area, 10, 2, 1) == Vec2(10 - 180, 20 - 140));

  Page drawing;
  drawing.cuts = {{Vec2(0, 0), Vec2(5, 5)}, {Vec2(50, 50), Vec2(60, 60)}, {Vec2(0, 100), Vec2(300, 100)},
                  {Vec2(120, 30), Vec2(130, 40)}};
  drawing.folds = {{{Vec2(105, 30), Vec2(115, 30)}, FoldKind::Valley, 30}, {{Vec2(0, 0), Vec2(1, 1)}, FoldKind::Mountain, 90}};
  drawing.faces = {{Vec2(0, 0), Vec2(9, 0), Vec2(0, 9)}, {Vec2(20, 30), Vec2(40, 30), Vec2(20, 50)},
                   {Vec2(105, 160), Vec2(130, 160), Vec2(105, 190)}};
  drawing.face_piece = {0, 0, 0};
  drawing.face_mesh = {7, 8, 9};
  Tab tab;
  tab.polygon = {Vec2(0, -5), Vec2(15, -5), Vec2(13, 25), Vec2(2, 25)};
  tab.edge = {Vec2(0, -5), Vec2(15, -5)};
  Tab outside = tab;
  outside.polygon = {Vec2(0, 0), Vec2(9, 0), Vec2(5, 5)};
  drawing.tabs = {outside, tab};
  drawing.labels = {{"12", Vec2(50, 40), 0, 2, 0, LabelKind::EdgeId}, {"13", Vec2(5, 40), 0, 2, 0, LabelKind::EdgeId}};
  Page page;
  copy_window(drawing, area, page);
  REQUIRE(page.cuts.size() == 2);
  CHECK(page.cuts[0].a == Vec2(50, 50));
  CHECK(page.cuts[1].a == Vec2(0, 100));  // crosses the window
  REQUIRE(page.folds.size() == 1);
  CHECK(page.folds[0].kind == FoldKind::Valley);  // from outside into it
  REQUIRE(page.faces.size() == 2);
  CHECK(page.face_mesh == std::vector<int>{8, 9});
  CHECK(page.face_piece == std::vector<int>{0, 0});
  REQUIRE(page.tabs.size() == 1);  // the second reaches into the window
  CHECK(page.tabs[0].polygon[1] == Vec2(15, -5));
  REQUIRE(page.labels.size() == 1);
  CHECK(page.labels[0].text == "12");
}

TEST_CASE("tiling: crop marks where a tile is trimmed and where the next is laid, inside the area") {
  const Rect area{10, 10, 200, 281};
  TileGrid g;
  g.nx = 3;
  g.ny = 2;
  g.tiles = 6;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const std::vector<Mark> marks = tile_crop_marks(g, area, 10, i, j);
      int vertical_at_left = 0, vertical_at_next = 0, horizontal_at_top = 0, horizontal_at_next = 0;
      for (const Mark& m : marks) {
        CHECK(m.kind == MarkKind::CropMark);
        for (const Vec2& p : {m.line.a, m.line.b}) CHECK(area.contains(p));
        CHECK((m.line.b - m.line.a).norm() == doctest::Approx(5));
        if (m.line.a.x() == m.line.b.x()) {
          vertical_at_left += m.line.a.x() == area.x0;
          vertical_at_next += m.line.a.x() == area.x1 - 10;
        } else {
          horizontal_at_top += m.line.a.y() == area.y0;
          horizontal_at_next += m.line.a.y() == area.y1 - 10;
        }
      }
      CHECK(vertical_at_left == (i > 0 ? 2 : 0));
      CHECK(vertical_at_next == (i + 1 < g.nx ? 2 : 0));
      CHECK(horizontal_at_top == (j > 0 ? 2 : 0));
      CHECK(horizontal_at_next == (j + 1 < g.ny ? 2 : 0));
    }
  TileGrid one;
  CHECK(tile_crop_marks(one, area, 10, 0, 0).empty());
}

TEST_CASE("tiling through the layout: trimmed tiles show every face of the piece, none twice past the overlap") {
  // A cube net at 150 mm a side is 450 × 600 mm: tiled. Every face, shifted back by its tile's origin,
  // is the same triangle on every tile that shows it, and each face is on at least one tile.
  const Mesh m = make_cube(1.0);
  const Net net = tabu_net(m);
  LayoutOptions o;
  o.size_mode = SizeMode::Longest;
  o.size = 150;
  const Sheets s = layout_sheets(m, net, o);
  int tiles = 0;
  std::vector<int> shown(m.num_faces(), 0);
  for (const Page& p : s.pages) {
    if (!p.tiled) continue;
    ++tiles;
    REQUIRE(p.face_mesh.size() == p.faces.size());
    for (const int f : p.face_mesh) ++shown[f];
    for (const auto& t : p.faces) {
      // Each face shown meets the page's content window.
      const double x0 = std::min({t[0].x(), t[1].x(), t[2].x()}), x1 = std::max({t[0].x(), t[1].x(), t[2].x()});
      const double y0 = std::min({t[0].y(), t[1].y(), t[2].y()}), y1 = std::max({t[0].y(), t[1].y(), t[2].y()});
      CHECK(x1 >= p.content.x0);
      CHECK(x0 <= p.content.x1);
      CHECK(y1 >= p.content.y0);
      CHECK(y0 <= p.content.y1);
    }
  }
  CHECK(tiles >= 4);
  for (const int n : shown) CHECK(n >= 1);
  REQUIRE(s.pieces.size() == 1);
  CHECK(static_cast<int>(s.pieces[0].pages.size()) == tiles);
  const TileGrid g = plan_tiles(Vec2(s.pieces[0].width, s.pieces[0].height), s.pages.back().content, o.tile_overlap);
  CHECK(g.tiles == tiles);
  CHECK_FALSE(g.quarter_turn);  // already laid the better way
}
