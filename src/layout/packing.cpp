#include "layout/layouter.h"

#include "layout/box_packing.h"
#include "layout/nesting.h"
#include "layout/option_error.h"
#include "layout/tiling.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace flowfold::layout_detail {

namespace {

constexpr size_t kNestPagesMax = 30;

/// cos and sin of a turn, exact for multiples of a quarter (so quarter turns keep the very same doubles).
std::pair<double, double> cos_sin(double angle) {
  const double quarters = std::round(angle / (kPi / 2));
  if (std::abs(angle - quarters * (kPi / 2)) < 1e-12) {
    constexpr double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    const int k = static_cast<int>(((static_cast<long long>(quarters) % 4) + 4) % 4);
    return {c[k], s[k]};
  }
  return {std::cos(angle), std::sin(angle)};
}

size_t untiled_pages(const Sheets& s) {
  return static_cast<size_t>(std::count_if(s.pages.begin(), s.pages.end(), [](const Page& p) { return !p.tiled; }));
}

}  // namespace

void Layouter::add_piece_to_page(Page& page, const Draft& local, int piece, const Pose& pose) const {
  // A turn keeps handedness.
  const auto [cos_a, sin_a] = cos_sin(pose.angle);
  auto tr = [&](const Vec2& p) {
    return Vec2(pose.offset + Vec2(pose.shift.x() + (cos_a * p.x() - sin_a * p.y()),
                                   pose.shift.y() + (sin_a * p.x() + cos_a * p.y())));
  };
  for (const auto& s : local.cuts) page.cuts.push_back({tr(s.a), tr(s.b)});
  for (const auto& f : local.folds) page.folds.push_back({{tr(f.line.a), tr(f.line.b)}, f.kind, f.angle_deg});
  for (const auto& s : local.leaders) page.leaders.push_back({tr(s.a), tr(s.b)});
  for (const auto& t : local.tabs) {
    Tab tab = t;
    tab.polygon.clear();
    for (const Vec2& p : t.polygon) tab.polygon.push_back(tr(p));
    tab.edge = {tr(t.edge.a), tr(t.edge.b)};
    page.tabs.push_back(std::move(tab));
  }
  for (size_t k = 0; k < local.faces.size(); ++k) {
    const auto& t = local.faces[k];
    page.faces.push_back({tr(t[0]), tr(t[1]), tr(t[2])});
    page.face_piece.push_back(piece);
    page.face_mesh.push_back(local.face_mesh[k]);
  }
  for (const LabelDraft& d : local.labels) {
    Label l{d.text, tr(d.center), std::atan2(d.dir.y(), d.dir.x()), d.height, d.max_width, d.kind};
    l.angle_rad += pose.angle;
    // Readable on the page: piece names upright (they sit in a circle, any angle fits), edge ids never
    // upside down (turning a box about its centre by 180° covers the same box).
    if (l.kind == LabelKind::Piece) l.angle_rad = 0;
    l.angle_rad = std::remainder(l.angle_rad, 2 * kPi);
    if (l.angle_rad > kPi / 2 + 1e-9) l.angle_rad -= kPi;
    if (l.angle_rad < -kPi / 2 - 1e-9) l.angle_rad += kPi;
    page.labels.push_back(std::move(l));
  }
}

void Layouter::place_pieces(const std::vector<Draft>& pieces) {
  if (opt_.packing == Packing::Nest) {
    nest(pieces);
    return;
  }
  if (opt_.packing != Packing::Fewest) return pack(pieces, opt_.packing == Packing::Shelf ? BoxRule::Shelf : BoxRule::Skyline);
  // Every packing (milliseconds to a second each), keeping the one with the fewest pages: skyline on a tie,
  // then shelf, so that nesting changes a layout only where it saves a page.
  const Sheets before = sheets_;
  const auto tiles_before = page_tile_;
  struct Candidate {
    Sheets sheets;
    std::vector<std::optional<Tile>> tiles;
  };
  std::optional<Candidate> best;
  for (const Packing packing : {Packing::Skyline, Packing::Shelf, Packing::Nest}) {
    // Nesting scans every open page for every piece: 600 pieces on 100 pages took 3.7 s against the box
    // packers' 0.1 s. Beyond kNestPagesMax pages (poster sizes) the boxes are kept (at 60, Wuson at 400 mm
    // nested 40 -> 39 pages in 8.6 s against 0.1 s); its search (7 passes) runs up to
    // NestOptions::search_pages pages.
    // Tiled pages do not count: they are not nested, and a long thin piece the boxes tile may fit a page
    // along its diagonal (NestShape turns).
    if (packing == Packing::Nest && untiled_pages(best->sheets) > kNestPagesMax) continue;
    sheets_ = before;
    page_tile_ = tiles_before;
    // Over the caller's page budget the nesting stops early and the boxes stay.
    if (packing == Packing::Nest) {
      if (!nest(pieces, page_budget_)) continue;
    } else {
      pack(pieces, packing == Packing::Shelf ? BoxRule::Shelf : BoxRule::Skyline);
    }
    if (!best || sheets_.pages.size() < best->sheets.pages.size()) best = Candidate{std::move(sheets_), std::move(page_tile_)};
  }
  sheets_ = std::move(best->sheets);
  page_tile_ = std::move(best->tiles);
}

bool Layouter::nest(const std::vector<Draft>& pieces, int max_bins) {
  std::vector<NestShape> shapes(pieces.size());
  for (size_t i = 0; i < pieces.size(); ++i) {
    const Draft& l = pieces[i];
    auto& parts = shapes[i].parts;
    for (const auto& t : l.faces) parts.push_back({t[0], t[1], t[2]});
    for (const Tab& t : l.tabs) parts.push_back(t.polygon);
    for (size_t k = 0; k + 3 < l.extra_ink.size(); k += 4)
      parts.push_back({l.extra_ink.begin() + k, l.extra_ink.begin() + k + 4});
    for (const Segment& s : l.leaders) parts.push_back({s.a, s.b});  // last: not part of the stated box
  }
  NestOptions no;
  no.gap = opt_.piece_gap;
  no.search = true;
  no.max_bins = max_bins;
  const NestResult nested = nest_shapes(shapes, area_first_, area_other_, no);
  if (nested.over_budget) return false;
  std::vector<int> oversized;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const NestPlacement& at = nested.placements[i];
    if (at.bin < 0) {
      oversized.push_back(static_cast<int>(i));
      continue;
    }
    while (static_cast<int>(sheets_.pages.size()) <= at.bin) {
      sheets_.pages.push_back(new_page());
      page_tile_.emplace_back();
    }
    add_piece_to_page(sheets_.pages[at.bin], pieces[i], static_cast<int>(i), Pose{at.angle, at.offset, Vec2(0, 0)});
    // Its box on the page as the box packers state it (Draft::w × h): faces, tabs and label boxes.
    const auto [cos_a, sin_a] = cos_sin(at.angle);
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    const auto& parts = shapes[i].parts;
    for (size_t k = 0; k + pieces[i].leaders.size() < parts.size(); ++k)
      for (const Vec2& p : parts[k]) {
        const Vec2 q = at.offset + Vec2(cos_a * p.x() - sin_a * p.y(), sin_a * p.x() + cos_a * p.y());
        lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      }
    sheets_.pieces[i].pages.push_back(at.bin);
    sheets_.pieces[i].width = lo.x() <= hi.x() ? hi.x() - lo.x() : 0;
    sheets_.pieces[i].height = lo.y() <= hi.y() ? hi.y() - lo.y() : 0;
  }
  if (sheets_.pages.empty()) {
    sheets_.pages.push_back(new_page());
    page_tile_.emplace_back();
  }
  for (int i : oversized) tile_piece(pieces[i], i);
  return true;
}

void Layouter::pack(const std::vector<Draft>& pieces, BoxRule rule) {
  std::vector<Vec2> sizes;
  for (const Draft& d : pieces) sizes.emplace_back(d.w, d.h);
  const BoxPacking packed = pack_boxes(sizes, area_first_, area_other_, opt_.piece_gap, rule);
  std::vector<int> oversized;
  for (const int i : packed.order) {
    const BoxPlacement& at = packed.placements[i];
    if (at.bin < 0) {
      oversized.push_back(i);
      continue;
    }
    while (static_cast<int>(sheets_.pages.size()) <= at.bin) {
      sheets_.pages.push_back(new_page());
      page_tile_.emplace_back();
    }
    const Draft& d = pieces[i];
    add_piece_to_page(sheets_.pages[at.bin], d, i, box_pose(d, at.origin, at.quarter_turn));
    sheets_.pieces[i].pages.push_back(at.bin);
    sheets_.pieces[i].width = at.quarter_turn ? d.h : d.w;
    sheets_.pieces[i].height = at.quarter_turn ? d.w : d.h;
  }
  if (sheets_.pages.empty()) {
    sheets_.pages.push_back(new_page());
    page_tile_.emplace_back();
  }
  std::sort(oversized.begin(), oversized.end());
  for (int i : oversized) tile_piece(pieces[i], i);
}

void Layouter::tile_piece(const Draft& l, int piece) {
  const Rect area = area_other_;
  const double ov = opt_.tile_overlap;
  const TileGrid grid = plan_tiles(Vec2(l.w, l.h), area, ov);
  const std::string& name = sheets_.pieces[piece].name;
  if (!(grid.tiles + static_cast<double>(sheets_.pages.size()) <= opt_.max_pages))
    throw LayoutLimitError("max_pages", "at this size piece " + (name.empty() ? std::to_string(piece + 1) : name) +
                                            " would be tiled over " +
                                            std::to_string(static_cast<long long>(std::min(grid.tiles, 1e18))) +
                                            " pages, more than the " + std::to_string(opt_.max_pages) +
                                            " pages flowfold lays out; choose a smaller size");
  sheets_.pieces[piece].width = grid.width;
  sheets_.pieces[piece].height = grid.height;
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      Page page = new_page();
      page.tiled = true;
      page.content = area;
      Page drawing = new_page();
      add_piece_to_page(drawing, l, piece, box_pose(l, tile_origin(area, ov, i, j), grid.quarter_turn));
      copy_window(drawing, area, page);
      const std::vector<Mark> marks = tile_crop_marks(grid, area, ov, i, j);
      page.marks.insert(page.marks.end(), marks.begin(), marks.end());
      sheets_.pieces[piece].pages.push_back(static_cast<int>(sheets_.pages.size()));
      sheets_.pages.push_back(std::move(page));
      page_tile_.push_back(Tile{piece, i, j, grid.nx, grid.ny});
    }
  sheets_.warnings.push_back("piece " + name + " (" + format_size(grid.width) + " × " + format_size(grid.height) +
                             " mm) is larger than a page: tiled over " + std::to_string(grid.nx * grid.ny) +
                             " pages with " + format_size(ov) + " mm overlap");
}

}  // namespace flowfold::layout_detail
