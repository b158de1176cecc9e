#include "layout/layouter.h"
#include "layout/nesting.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

void Layouter::add_piece_to_page(Page& page, const Local& local, int piece, const Pose& pose) const {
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
  for (Label l : local.labels) {
    l.center = tr(l.center);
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

void Layouter::place_pieces(const std::vector<Local>& locals) {
  if (opt_.packing == Packing::Nest) return nest(locals);
  if (opt_.packing != Packing::Fewest) return pack(locals, opt_.packing);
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
    // packers' 0.1 s. Beyond kNestPagesMax pages (poster sizes) the boxes are kept.
    if (packing == Packing::Nest && best->sheets.pages.size() > kNestPagesMax) continue;
    sheets_ = before;
    page_tile_ = tiles_before;
    if (packing == Packing::Nest) nest(locals);
    else pack(locals, packing);
    if (!best || sheets_.pages.size() < best->sheets.pages.size()) best = Candidate{std::move(sheets_), std::move(page_tile_)};
  }
  sheets_ = std::move(best->sheets);
  page_tile_ = std::move(best->tiles);
}

void Layouter::nest(const std::vector<Local>& locals) {
  std::vector<NestShape> shapes(locals.size());
  for (size_t i = 0; i < locals.size(); ++i) {
    const Local& l = locals[i];
    auto& parts = shapes[i].parts;
    for (const auto& t : l.faces) parts.push_back({t[0], t[1], t[2]});
    for (const Tab& t : l.tabs) parts.push_back(t.polygon);
    for (const auto& box : l.extra_ink) parts.push_back({box.begin(), box.end()});
    for (const Segment& s : l.leaders) parts.push_back({s.a, s.b});  // last: not part of the stated box
  }
  NestOptions no;
  no.gap = opt_.piece_gap;
  const NestResult nested = nest_shapes(shapes, area_first_, area_other_, no);
  std::vector<int> oversized;
  for (size_t i = 0; i < locals.size(); ++i) {
    const NestPlacement& at = nested.placements[i];
    if (at.bin < 0) {
      oversized.push_back(static_cast<int>(i));
      continue;
    }
    while (static_cast<int>(sheets_.pages.size()) <= at.bin) {
      sheets_.pages.push_back(new_page());
      page_tile_.emplace_back();
    }
    add_piece_to_page(sheets_.pages[at.bin], locals[i], static_cast<int>(i), Pose{at.angle, at.offset, Vec2(0, 0)});
    // Its box on the page as the box packers state it (Local::w × h): faces, tabs and label boxes.
    const auto [cos_a, sin_a] = cos_sin(at.angle);
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    const auto& parts = shapes[i].parts;
    for (size_t k = 0; k + locals[i].leaders.size() < parts.size(); ++k)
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
  for (int i : oversized) tile_piece(locals[i], i);
}

void Layouter::pack(const std::vector<Local>& locals, Packing packing) {
  struct Shelf { double y, height, x_next; };
  // Skyline: from left to right, where the filled part of the page ends (y down: the lowest filled y).
  struct Span { double x0, x1, y; };
  struct Bin {
    Rect area;
    double y_next;
    std::vector<Shelf> shelves;
    std::vector<Span> skyline;
  };
  std::vector<Bin> bins;
  const double gap = opt_.piece_gap;
  const bool page_tall = area_other_.height() >= area_other_.width();
  const bool skyline = packing == Packing::Skyline;
  auto fits_empty = [&](const Rect& area, double w, double h) {
    return w <= area.width() + 1e-9 && h <= area.height() + 1e-9;
  };
  auto make_bin = [&](const Rect& area) { return Bin{area, area.y0, {}, {{area.x0, area.x1 + gap, area.y0}}}; };
  // Skyline: the top-most position (then left-most) for a w × h box, at the left end of some span; the
  // box takes w + gap of the skyline so the next piece keeps its distance.
  auto skyline_spot = [&](const Bin& bin, double w, double h) -> std::optional<Vec2> {
    std::optional<Vec2> best;
    for (size_t i = 0; i < bin.skyline.size(); ++i) {
      const double x = bin.skyline[i].x0;
      if (x + w > bin.area.x1 + 1e-9) break;
      double y = bin.area.y0;
      for (const Span& sp : bin.skyline)
        if (sp.x1 > x + 1e-9 && sp.x0 < x + w - 1e-9) y = std::max(y, sp.y);
      if (y + h > bin.area.y1 + 1e-9) continue;
      if (!best || y < best->y() - 1e-9) best = Vec2(x, y);  // lowest bottom edge = lowest top (same h)
    }
    return best;
  };
  auto skyline_take = [&](Bin& bin, const Vec2& at, double w, double h) {
    const double x0 = at.x(), x1 = at.x() + w + gap;
    std::vector<Span> out;
    for (const Span& sp : bin.skyline) {
      if (sp.x1 <= x0 + 1e-12 || sp.x0 >= x1 - 1e-12) {
        out.push_back(sp);
        continue;
      }
      if (sp.x0 < x0 - 1e-9) out.push_back({sp.x0, x0, sp.y});  // no zero-width spans
      if (sp.x1 > x1 + 1e-9) out.push_back({x1, sp.x1, sp.y});
    }
    out.push_back({x0, x1, at.y() + h + gap});
    std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) { return a.x0 < b.x0; });
    bin.skyline.clear();
    for (const Span& sp : out)  // merge neighbours at one height
      if (!bin.skyline.empty() && std::abs(bin.skyline.back().y - sp.y) < 1e-12) bin.skyline.back().x1 = sp.x1;
      else bin.skyline.push_back(sp);
  };
  // Try to place a w × h box in bin b; on success returns its top-left corner.
  auto try_bin = [&](Bin& bin, double w, double h) -> std::optional<Vec2> {
    if (skyline) {
      const std::optional<Vec2> at = skyline_spot(bin, w, h);
      if (at) skyline_take(bin, *at, w, h);
      return at;
    }
    for (Shelf& s : bin.shelves)
      if (s.x_next + w <= bin.area.x1 + 1e-9 && h <= s.height + 1e-9) {
        const Vec2 at(s.x_next, s.y);
        s.x_next += w + gap;
        return at;
      }
    if (bin.y_next + h <= bin.area.y1 + 1e-9 && bin.area.x0 + w <= bin.area.x1 + 1e-9) {
      bin.shelves.push_back({bin.y_next, h, bin.area.x0 + w + gap});
      bin.y_next += h + gap;
      return Vec2(bin.area.x0, bin.shelves.back().y);
    }
    return std::nullopt;
  };

  // Preferred orientation: long side along the page's long side. Tallest first (shelf packing).
  std::vector<int> order(locals.size());
  std::vector<bool> turn(locals.size());
  for (size_t i = 0; i < locals.size(); ++i) {
    order[i] = static_cast<int>(i);
    const bool piece_tall = locals[i].h >= locals[i].w;
    turn[i] = piece_tall != page_tall;
  }
  auto height_of = [&](int i, bool t) { return t ? locals[i].w : locals[i].h; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return height_of(a, turn[a]) > height_of(b, turn[b]); });
  if (skyline)  // largest first: the big boxes shape the skyline, the small ones fill its steps
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return locals[a].w * locals[a].h > locals[b].w * locals[b].h;
    });

  std::vector<int> oversized;
  for (int i : order) {
    const Local& l = locals[i];
    std::optional<Vec2> at;
    int bin_index = -1;
    bool rotated = false;
    if (skyline) {
      // First page where it fits, turned whichever way ends higher up on that page.
      for (size_t b = 0; b < bins.size() && !at; ++b) {
        std::optional<Vec2> best;
        bool best_t = false;
        for (const bool t : {static_cast<bool>(turn[i]), !turn[i]}) {
          const double w = t ? l.h : l.w, h = t ? l.w : l.h;
          const std::optional<Vec2> spot = skyline_spot(bins[b], w, h);
          if (spot && (!best || spot->y() + h < best->y() + (best_t ? l.w : l.h) - 1e-9)) best = spot, best_t = t;
        }
        if (best) {
          skyline_take(bins[b], *best, best_t ? l.h : l.w, best_t ? l.w : l.h);
          at = best, bin_index = static_cast<int>(b), rotated = best_t;
        }
      }
    } else {
      for (int attempt = 0; attempt < 2 && !at; ++attempt) {
        const bool t = attempt == 0 ? turn[i] : !turn[i];
        const double w = t ? l.h : l.w, h = t ? l.w : l.h;
        for (size_t b = 0; b < bins.size() && !at; ++b)
          if ((at = try_bin(bins[b], w, h))) bin_index = static_cast<int>(b), rotated = t;
      }
    }
    for (int attempt = 0; attempt < 2 && !at; ++attempt) {
      const bool t = attempt == 0 ? turn[i] : !turn[i];
      const double w = t ? l.h : l.w, h = t ? l.w : l.h;
      const Rect area = bins.empty() ? area_first_ : area_other_;
      if (!fits_empty(area, w, h)) continue;
      bins.push_back(make_bin(area));
      at = try_bin(bins.back(), w, h);
      bin_index = static_cast<int>(bins.size()) - 1;
      rotated = t;
    }
    if (!at && bins.empty()) {
      // Not even on page 1: open page 1 (for the title block) and keep the piece for the later pages.
      bins.push_back(make_bin(area_first_));
    }
    if (!at) {
      // Try the pages after the first at full height before giving up to tiling.
      for (int attempt = 0; attempt < 2 && !at; ++attempt) {
        const bool t = attempt == 0 ? turn[i] : !turn[i];
        const double w = t ? l.h : l.w, h = t ? l.w : l.h;
        if (!fits_empty(area_other_, w, h)) continue;
        bins.push_back(make_bin(area_other_));
        at = try_bin(bins.back(), w, h);
        bin_index = static_cast<int>(bins.size()) - 1;
        rotated = t;
      }
    }
    if (!at) {
      oversized.push_back(i);
      continue;
    }
    while (static_cast<int>(sheets_.pages.size()) <= bin_index) {
      sheets_.pages.push_back(new_page());
      page_tile_.emplace_back();
    }
    add_piece_to_page(sheets_.pages[bin_index], l, i, box_pose(l, *at, rotated));
    sheets_.pieces[i].pages.push_back(bin_index);
    sheets_.pieces[i].width = rotated ? l.h : l.w;
    sheets_.pieces[i].height = rotated ? l.w : l.h;
  }
  if (sheets_.pages.empty()) {
    sheets_.pages.push_back(new_page());
    page_tile_.emplace_back();
  }
  std::sort(oversized.begin(), oversized.end());
  for (int i : oversized) tile_piece(locals[i], i);
}

}  // namespace flowfold::layout_detail
