#include "layout/tiling.h"

#include <algorithm>
#include <cmath>

namespace flowfold {

TileGrid plan_tiles(const Vec2& size, const Rect& area, double overlap) {
  // In doubles: an absurd size (--scale 1e6) must reach the page ceiling, not overflow an int.
  auto count = [&](double len, double avail) {
    return len <= avail + 1e-9 ? 1.0 : std::ceil((len - overlap) / (avail - overlap) - 1e-9);
  };
  const double w = size.x(), h = size.y();
  const double n_straight = count(w, area.width()) * count(h, area.height());
  const double n_turned = count(h, area.width()) * count(w, area.height());
  TileGrid g;
  g.quarter_turn = n_turned < n_straight;
  g.tiles = std::min(n_straight, n_turned);
  g.width = g.quarter_turn ? h : w;
  g.height = g.quarter_turn ? w : h;
  if (g.tiles <= 1e9) {
    g.nx = static_cast<int>(count(g.width, area.width()));
    g.ny = static_cast<int>(count(g.height, area.height()));
  } else {
    g.nx = g.ny = 0;
  }
  return g;
}

Vec2 tile_origin(const Rect& area, double overlap, int i, int j) {
  return Vec2(area.x0 - i * (area.width() - overlap), area.y0 - j * (area.height() - overlap));
}

void copy_window(const Page& drawing, const Rect& window, Page& page) {
  auto in_window = [&](const Vec2& lo, const Vec2& hi) {
    return hi.x() >= window.x0 && lo.x() <= window.x1 && hi.y() >= window.y0 && lo.y() <= window.y1;
  };
  auto seg_in = [&](const Segment& s) { return in_window(s.a.cwiseMin(s.b), s.a.cwiseMax(s.b)); };
  for (const auto& s : drawing.cuts)
    if (seg_in(s)) page.cuts.push_back(s);
  for (const auto& f : drawing.folds)
    if (seg_in(f.line)) page.folds.push_back(f);
  for (const auto& s : drawing.leaders)
    if (seg_in(s)) page.leaders.push_back(s);
  for (const auto& t : drawing.tabs) {
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    for (const Vec2& p : t.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (in_window(lo, hi)) page.tabs.push_back(t);
  }
  for (size_t k = 0; k < drawing.faces.size(); ++k) {
    const auto& t = drawing.faces[k];
    if (in_window(t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2]))) {
      page.faces.push_back(t);
      page.face_piece.push_back(drawing.face_piece[k]);
      page.face_mesh.push_back(drawing.face_mesh[k]);
    }
  }
  for (const auto& lab : drawing.labels)
    if (window.contains(lab.center)) page.labels.push_back(lab);
}

std::vector<Mark> tile_crop_marks(const TileGrid& grid, const Rect& area, double overlap, int i, int j) {
  constexpr double kTick = 5;
  std::vector<Mark> marks;
  auto vmark = [&](double x) {
    marks.push_back({{Vec2(x, area.y0), Vec2(x, area.y0 + kTick)}, MarkKind::CropMark});
    marks.push_back({{Vec2(x, area.y1 - kTick), Vec2(x, area.y1)}, MarkKind::CropMark});
  };
  auto hmark = [&](double y) {
    marks.push_back({{Vec2(area.x0, y), Vec2(area.x0 + kTick, y)}, MarkKind::CropMark});
    marks.push_back({{Vec2(area.x1 - kTick, y), Vec2(area.x1, y)}, MarkKind::CropMark});
  };
  if (i > 0) vmark(area.x0);
  if (i + 1 < grid.nx) vmark(area.x1 - overlap);
  if (j > 0) hmark(area.y0);
  if (j + 1 < grid.ny) hmark(area.y1 - overlap);
  return marks;
}

}  // namespace flowfold
