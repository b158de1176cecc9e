#include "layout/nesting.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <optional>

#include "core/error.h"

namespace flowfold {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A page that found no spot for this many shapes in a row takes no more (the plain pass: with hundreds of
// pages, scanning every one for every shape made a 600-piece layout take minutes). kNeverClosed: every page
// stays open to every shape, so small shapes that come late still go into the holes of the first pages
// (the search's passes that keep pages open).
constexpr int kClosedAfter = 8;
constexpr int kNeverClosed = INT32_MAX;

struct Span {
  int a, b;  // cells [a, b) of one row
};

/// A shape turned by `angle`, on the grid: `body` its ink cells, `grown` the cells nearer than the gap to
/// them (within g cells), so a body kept off another's grown cells is at least the gap from it.
struct Raster {
  double angle = 0;
  Vec2 min = Vec2(0, 0);  // of the turned ink: cell (0, 0) starts there
  int w = 0, h = 0, g = 0;
  std::vector<std::vector<Span>> body;   // rows 0 .. h-1
  std::vector<std::vector<Span>> grown;  // rows -g .. h+g-1, stored at r + g; columns relative to the body
  long cells = 0;
  int widest_span = 0;  // the longest run of body cells in a row: a page needs a free run that long
  int widest_row = 0;   // the row of that run: a spot whose page row there has no free run as long cannot fit
  int solid_square = 0; // the side of the largest square of body cells: a page needs a free square that large
};

/// The side of the largest square of cells equal to `value` in a w × h bitmap (row-major), by the classic
/// recurrence.
int largest_square(const std::vector<uint8_t>& cells, int w, int h, uint8_t value) {
  std::vector<int> prev(w + 1, 0), cur(w + 1, 0);
  int best = 0;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      cur[i + 1] = cells[static_cast<size_t>(j) * w + i] == value ? 1 + std::min({prev[i], prev[i + 1], cur[i]}) : 0;
      best = std::max(best, cur[i + 1]);
    }
    std::swap(prev, cur);
  }
  return best;
}

Vec2 turned(const Vec2& p, double c, double s) { return Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()); }

/// Marks every cell of `bits` (w × h, row-major) that a convex polygon touches: per row of cells, the polygon's
/// x extent within the row's band (its corners inside the band and its edges' crossings of the band's borders).
void rasterise_convex(const std::vector<Vec2>& poly, double cell, int w, int h, std::vector<uint8_t>& bits) {
  if (poly.empty()) return;
  double ymin = INFINITY, ymax = -INFINITY;
  for (const Vec2& p : poly) ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  const int j0 = std::clamp(static_cast<int>(std::floor(ymin / cell)), 0, h - 1);
  const int j1 = std::clamp(static_cast<int>(std::floor(ymax / cell)), 0, h - 1);
  const size_t n = poly.size();
  for (int j = j0; j <= j1; ++j) {
    const double y0 = j * cell, y1 = (j + 1) * cell;
    double xmin = INFINITY, xmax = -INFINITY;
    auto take = [&](double x) { xmin = std::min(xmin, x), xmax = std::max(xmax, x); };
    for (size_t i = 0; i < n; ++i) {
      const Vec2& p = poly[i];
      const Vec2& q = poly[(i + 1) % n];
      if (p.y() >= y0 && p.y() <= y1) take(p.x());
      for (const double y : {y0, y1})
        if ((p.y() - y) * (q.y() - y) < 0) take(p.x() + (q.x() - p.x()) * (y - p.y()) / (q.y() - p.y()));
    }
    if (!(xmin <= xmax)) continue;
    const int i0 = std::clamp(static_cast<int>(std::floor(xmin / cell)), 0, w - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor(xmax / cell)), 0, w - 1);
    std::fill(bits.begin() + static_cast<long>(j) * w + i0, bits.begin() + static_cast<long>(j) * w + i1 + 1, 1);
  }
}

std::vector<Span> spans_of_row(const uint8_t* row, int w) {
  std::vector<Span> out;
  for (int i = 0; i < w;) {
    if (!row[i]) {
      ++i;
      continue;
    }
    int k = i;
    while (k < w && row[k]) ++k;
    out.push_back({i, k});
    i = k;
  }
  return out;
}

Raster rasterise(const NestShape& shape, double angle, double cell, double gap, int g) {
  Raster r;
  r.angle = angle;
  r.g = g;
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<std::vector<Vec2>> parts;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& part : shape.parts) {
    std::vector<Vec2>& t = parts.emplace_back();
    for (const Vec2& p : part) {
      t.push_back(turned(p, c, s));
      lo = lo.cwiseMin(t.back()), hi = hi.cwiseMax(t.back());
    }
  }
  if (!(lo.x() <= hi.x())) return r;  // no ink
  r.min = lo;
  r.w = static_cast<int>(std::floor((hi.x() - lo.x()) / cell)) + 1;
  r.h = static_cast<int>(std::floor((hi.y() - lo.y()) / cell)) + 1;
  std::vector<uint8_t> bits(static_cast<size_t>(r.w) * r.h, 0);
  for (auto& part : parts) {
    for (Vec2& p : part) p -= lo;
    rasterise_convex(part, cell, r.w, r.h, bits);
  }
  for (int j = 0; j < r.h; ++j) {
    r.body.push_back(spans_of_row(&bits[static_cast<size_t>(j) * r.w], r.w));
    for (const Span& sp : r.body.back()) {
      r.cells += sp.b - sp.a;
      if (sp.b - sp.a > r.widest_span) r.widest_span = sp.b - sp.a, r.widest_row = j;
    }
  }
  r.solid_square = largest_square(bits, r.w, r.h, 1);
  // Grown: every cell nearer than the gap to a body cell. Cells (dx, dy) apart have points
  // cell · |((|dx| − 1)+, (|dy| − 1)+)| apart at the least, so row dy takes the body's runs of row j − dy
  // widened by the largest dx still nearer than the gap: a rounded square, not the whole (2g+1)² square,
  // which kept pieces up to √2 × the gap apart along diagonals.
  const double reach = gap / cell;
  std::vector<int> widen(g + 1, -1);  // per |dy|: how far the runs widen; -1: the row takes nothing
  for (int d = 0; d <= g; ++d) {
    const double ry = std::max(d - 1, 0);
    for (int dx = 0; dx <= g; ++dx) {
      const double rx = std::max(dx - 1, 0);
      if (rx * rx + ry * ry < reach * reach) widen[d] = dx;
    }
  }
  widen[0] = std::max(widen[0], 0);  // a body's own cells, also without a gap
  std::vector<Span> gathered;
  for (int j = -g; j < r.h + g; ++j) {
    gathered.clear();
    for (int dy = -g; dy <= g; ++dy) {
      const int src = j - dy, wd = widen[std::abs(dy)];
      if (src < 0 || src >= r.h || wd < 0) continue;
      for (const Span& sp : r.body[src]) gathered.push_back({sp.a - wd, sp.b + wd});
    }
    std::sort(gathered.begin(), gathered.end(), [](const Span& x, const Span& y) { return x.a < y.a; });
    std::vector<Span>& row = r.grown.emplace_back();
    for (const Span& sp : gathered) {
      if (!row.empty() && row.back().b >= sp.a) row.back().b = std::max(row.back().b, sp.b);  // runs that meet
      else row.push_back(sp);
    }
  }
  return r;
}

/// The extent (width, height) of a shape's ink turned by `angle`; nullopt without ink.
std::optional<Vec2> turned_extent(const NestShape& shape, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& part : shape.parts)
    for (const Vec2& p : part) {
      const Vec2 t = turned(p, c, s);
      lo = lo.cwiseMin(t), hi = hi.cwiseMax(t);
    }
  if (!(lo.x() <= hi.x())) return std::nullopt;
  return Vec2(hi - lo);
}

/// The cells a shape's box covers turned by `angle`, as rasterise counts them (without drawing it).
std::pair<int, int> box_cells(const NestShape& shape, double angle, double cell) {
  const std::optional<Vec2> extent = turned_extent(shape, angle);
  if (!extent) return {0, 0};
  return {static_cast<int>(std::floor(extent->x() / cell)) + 1, static_cast<int>(std::floor(extent->y() / cell)) + 1};
}

/// Turns in which the shape's ink fits a `w` × `h` area when none of the nesting's turns does (a long thin
/// piece along the page's diagonal, which would otherwise be tiled over pages it leaves mostly empty),
/// searched in steps of a quarter degree over half a turn; empty when none fits. Of each run of turns that
/// fit (a needle has two, leaning either way), the one that leaves the widest band beside it (the most slack
/// across one side, the other filled), then that turned by half a turn: needles lean side by side, several
/// to a page, where turned to the most slack on both sides each took the page's diagonal alone.
/// \pre turn 0 does not fit (so no run wraps around).
std::vector<double> fitting_turns(const NestShape& shape, double w, double h) {
  constexpr int kSteps = 720;
  std::vector<double> out;
  int best = -1;  // of the run under way
  double best_band = 0;
  for (int k = 0; k <= kSteps; ++k) {
    const std::optional<Vec2> extent = k < kSteps ? turned_extent(shape, kPi * k / kSteps) : std::nullopt;
    const double slack_x = extent ? w - extent->x() : -1, slack_y = extent ? h - extent->y() : -1;
    if (std::min(slack_x, slack_y) > 0) {
      const double band = std::max(slack_x, slack_y);
      if (best < 0 || band > best_band) best_band = band, best = k;
    } else if (best >= 0) {  // a run ends
      out.push_back(kPi * best / kSteps);
      out.push_back(kPi * best / kSteps + kPi);
      best = -1;
    }
  }
  return out;
}

/// One page's grid: occupied cells and, per cell, how many free cells run from it to the right.
struct Bin {
  Rect area;
  int W = 0, H = 0;
  std::vector<uint8_t> occupied;
  /// Saturated at 65 535 cells (33 m at 0.5 mm): a longer span is then taken as blocked, never as free.
  std::vector<uint16_t> free_run;
  std::vector<int> longest_run;  // per row
  long free_cells = 0;
  int rejected_in_a_row = 0;     // shapes that found no spot here since the last one placed
  int free_square = 0;           // side of the largest square of free cells

  double cell = 0;

  Bin(const Rect& a, double c) : area(a), cell(c) {
    W = static_cast<int>(std::floor(a.width() / cell + 1e-9));
    H = static_cast<int>(std::floor(a.height() / cell + 1e-9));
    occupied.assign(static_cast<size_t>(W) * H, 0);
    free_run.resize(occupied.size());
    longest_run.resize(H);
    for (int y = 0; y < H; ++y) update_row(y);
    free_cells = static_cast<long>(W) * H;
    free_square = std::min(W, H);
  }
  void update_row(int y) {
    int run = 0, longest = 0;
    for (int x = W - 1; x >= 0; --x) {
      const size_t k = static_cast<size_t>(y) * W + x;
      run = occupied[k] ? 0 : run + 1;
      free_run[k] = static_cast<uint16_t>(std::min(run, 65535));
      longest = std::max(longest, run);
    }
    longest_run[y] = longest;
  }
  int longest_free_run() const { return H > 0 ? *std::max_element(longest_run.begin(), longest_run.end()) : 0; }
  /// Whether `r` placed with its cell (0, 0) at (cx, cy) keeps its grown cells off every occupied cell; if
  /// not, `next_cx` is the first column where the blocking cell is out of the way. `hint` is the row that
  /// blocked last time, tried first (neighbouring spots are mostly blocked by the same row).
  bool fits(const Raster& r, int cx, int cy, int& next_cx, int& hint) const {
    const int rows = static_cast<int>(r.grown.size());
    for (int n = 0; n < rows; ++n) {
      const int k = (hint + n) % rows;
      const int y = cy + k - r.g;
      if (y < 0 || y >= H) continue;
      const uint16_t* run = &free_run[static_cast<size_t>(y) * W];
      for (const Span& sp : r.grown[k]) {
        const int a = std::max(0, cx + sp.a), b = std::min(W, cx + sp.b);
        if (a >= b || run[a] >= b - a) continue;
        next_cx = a + run[a] - sp.a + 1;  // past the first occupied cell of this span
        hint = k;
        return false;
      }
    }
    return true;
  }
  /// The first spot (topmost, then leftmost) for `r` whose bottom row ends no lower than `bottom_limit`.
  std::optional<std::pair<int, int>> find(const Raster& r, int bottom_limit) const {
    int hint = 0;
    for (int cy = 0; cy + r.h <= H && cy + r.h <= bottom_limit; ++cy) {
      // The body's widest run needs a free run as long in its page row (the same spots, found sooner).
      if (longest_run[cy + r.widest_row] < r.widest_span) continue;
      for (int cx = 0, next = 0; cx + r.w <= W; cx = next) {
        if (fits(r, cx, cy, next, hint)) return std::make_pair(cx, cy);
      }
    }
    return std::nullopt;
  }
  void occupy(const Raster& r, int cx, int cy) {
    for (int j = 0; j < r.h; ++j) {
      const int y = cy + j;
      for (const Span& sp : r.body[j])
        for (int x = cx + sp.a; x < cx + sp.b; ++x) {
          uint8_t& o = occupied[static_cast<size_t>(y) * W + x];
          free_cells -= !o;
          o = 1;
        }
      update_row(y);
    }
    free_square = largest_square(occupied, W, H, 0);
  }
};

/// How one greedy pass goes: the shapes' order, every `step`-th raster of each (step 2 over 16 rasters:
/// the 8 eighth turns), and after how many shapes refused in a row a page is closed.
struct Pass {
  std::vector<int> order;
  int step = 1;
  int close_after = kClosedAfter;
};

/// One greedy pass: the shapes in `pass.order`, each on the first page where it fits, in the turn that
/// reaches least far down it. A pass that would open more than `max_bins` pages stops there and returns
/// nullopt (it cannot win).
std::optional<NestResult> nest_in_order(const std::vector<std::vector<Raster>>& rasters, const Pass& pass,
                                        const Bin& empty_first, const Bin& empty_other, int max_bins = INT32_MAX) {
  const int step = pass.step;
  const Rect& first = empty_first.area;
  const double cell = empty_first.cell;
  NestResult result;
  result.placements.resize(rasters.size());
  std::vector<Bin> bins;
  bins.reserve(rasters.size() + 1);  // no copies of whole pages as it grows
  bins.push_back(empty_first);
  auto fits_empty = [&](const Raster& r) { return r.w <= empty_other.W && r.h <= empty_other.H; };
  for (const int i : pass.order) {
    NestPlacement& out = result.placements[i];
    const std::vector<Raster>& turns = rasters[i];
    if (turns[0].cells == 0) {  // nothing to draw: anywhere on page 0
      out = {0, 0, Vec2(first.x0, first.y0)};
      continue;
    }
    if (std::none_of(turns.begin(), turns.end(), fits_empty)) continue;  // fits no page: the caller tiles it
    int narrowest = INT32_MAX, smallest_square = INT32_MAX;
    for (size_t k = 0; k < turns.size(); k += step)
      narrowest = std::min(narrowest, turns[k].widest_span), smallest_square = std::min(smallest_square, turns[k].solid_square);
    bool placed = false;
    for (size_t b = 0; b <= bins.size() && !placed; ++b) {
      const bool fresh = b == bins.size();
      if (fresh) {
        // A new page, if the shape fits an empty one in some turn.
        if (std::none_of(turns.begin(), turns.end(), fits_empty)) break;
        if (static_cast<int>(bins.size()) >= max_bins) return std::nullopt;
        bins.push_back(empty_other);  // a copy: cheaper than filling a page's runs again
      }
      Bin& bin = bins[b];
      // Quick refusals: a page with less free area, or no free run as long as the shape's widest row in
      // its narrowest turn, or no free square as large as the shape's solid one, or a page that refused the
      // last `close_after` shapes (it is taken as full).
      if (bin.rejected_in_a_row >= pass.close_after || bin.free_cells < turns[0].cells) continue;
      if (bin.longest_free_run() < narrowest || bin.free_square < smallest_square) continue;
      std::optional<std::pair<int, int>> best;
      // The turn that reaches least far down the page, then the leftmost (a triangle turned into the
      // hypotenuse of the one before, rather than beside it).
      size_t best_turn = 0;
      int best_bottom = bin.H;
      for (size_t k = 0; k < turns.size(); k += step) {
        const Raster& r = turns[k];
        const auto spot = bin.find(r, best_bottom);
        if (!spot) continue;
        const int bottom = spot->second + r.h;
        if (!best || bottom < best_bottom || (bottom == best_bottom && spot->first < best->first))
          best = spot, best_turn = k, best_bottom = bottom;
      }
      if (!best) {
        if (fresh) {  // it fits no page after all: that page is not used
          bins.pop_back();
          break;
        }
        ++bin.rejected_in_a_row;
        continue;
      }
      bin.rejected_in_a_row = 0;
      const Raster& r = turns[best_turn];
      bin.occupy(r, best->first, best->second);
      out.bin = static_cast<int>(b);
      out.angle = r.angle;
      out.offset = Vec2(bin.area.x0 + cell * best->first, bin.area.y0 + cell * best->second) - r.min;
      placed = true;
    }
  }
  result.bins = static_cast<int>(bins.size());
  return result;
}

/// `order` with the shapes that `r` put on its last page moved to the front (in their order): a page left
/// with little on it holds shapes that came late and found no room; placed first, the others fill in
/// around them.
std::vector<int> last_page_first(const std::vector<int>& order, const NestResult& r) {
  std::vector<int> out;
  for (const int i : order)
    if (r.placements[i].bin == r.bins - 1) out.push_back(i);
  for (const int i : order)
    if (r.placements[i].bin != r.bins - 1) out.push_back(i);
  return out;
}

}  // namespace

NestResult nest_shapes(const std::vector<NestShape>& shapes, const Rect& first, const Rect& other,
                       const NestOptions& opt) {
  if (!(opt.cell > 0 && std::isfinite(opt.cell))) throw UsageError("nesting: the cell size must be positive");
  if (!(opt.gap >= 0 && std::isfinite(opt.gap))) throw UsageError("nesting: the gap must not be negative");
  if (!(std::min({first.width(), first.height(), other.width(), other.height()}) >= opt.cell))
    throw UsageError("nesting: a page area is smaller than one cell");
  const int turns = std::max(1, opt.rotations);
  const int g = static_cast<int>(std::ceil(opt.gap / opt.cell - 1e-9));
  // With the search, rasters for twice the turns: the even ones are the plain turns.
  const int step = opt.search ? 2 : 1;
  const Bin empty_first(first, opt.cell), empty_other(other, opt.cell);
  std::vector<std::vector<Raster>> rasters(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    auto fits_empty_turned = [&](double angle) {
      const auto [w, h] = box_cells(shapes[i], angle, opt.cell);
      return w <= empty_other.W && h <= empty_other.H;
    };
    bool fits = false;
    for (int k = 0; k < turns * step && !fits; ++k) fits = fits_empty_turned(2 * kPi * k / (turns * step));
    if (fits) {
      for (int k = 0; k < turns * step; ++k)
        rasters[i].push_back(rasterise(shapes[i], 2 * kPi * k / (turns * step), opt.cell, opt.gap, g));
      continue;
    }
    // Else only turns that fit (two cells short of the page: the raster rounds up); with the search's step 2
    // the plain passes take one of each lean.
    for (const double angle : fitting_turns(shapes[i], (empty_other.W - 2) * opt.cell, (empty_other.H - 2) * opt.cell))
      rasters[i].push_back(rasterise(shapes[i], angle, opt.cell, opt.gap, g));
    // Fitting no page: turn 0 alone, whose cells order the shapes (a large piece's 16 turns took most of a
    // layout's time where many were tiled).
    if (rasters[i].empty()) rasters[i].push_back(rasterise(shapes[i], 0, opt.cell, opt.gap, g));
  }
  auto sorted_by = [&](auto key) {
    std::vector<int> order(shapes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) > key(b); });
    return order;
  };
  const std::vector<int> by_ink = sorted_by([&](int i) { return double(rasters[i][0].cells); });
  std::optional<NestResult> plain = nest_in_order(rasters, Pass{by_ink, step}, empty_first, empty_other, opt.max_bins);
  if (!plain) {
    NestResult over;
    over.over_budget = true;
    return over;
  }
  NestResult best = std::move(*plain);
  if (!opt.search || best.bins <= 1 || best.bins > opt.search_pages) return best;
  // The search: twice the turns, other orders (the box's area, the longest side), the plain order with every
  // page kept open to every shape, then the last page's shapes first, a few rounds from the best of those;
  // the fewest pages win, the first on a tie.
  const std::vector<int> by_box = sorted_by([&](int i) { return double(rasters[i][0].w) * rasters[i][0].h; });
  const std::vector<int> by_side = sorted_by([&](int i) { return double(std::max(rasters[i][0].w, rasters[i][0].h)); });
  Pass best_pass{by_ink, step};
  // These only count when they win: a pass stops as soon as it needs as many pages as the best.
  auto attempt = [&](const Pass& pass) {
    if (auto r = nest_in_order(rasters, pass, empty_first, empty_other, best.bins - 1))
      best = std::move(*r), best_pass = pass;
  };
  attempt(Pass{by_ink, 1});
  attempt(Pass{by_box, step});
  attempt(Pass{by_side, step});
  // The plain pass's order with every page open (the same with the other orders or 16 turns open too
  // moved pages either way on the benchmark's layouts: the tardis at 200 mm 41 -> 45).
  attempt(Pass{by_ink, step, kNeverClosed});
  // The rounds each start from the whole of the round before.
  Pass pass = best_pass;
  NestResult current = best;
  for (int round = 0; round < opt.last_page_rounds; ++round) {
    pass.order = last_page_first(pass.order, current);
    // Over the budget, the rounds after it have no order to start from.
    std::optional<NestResult> next = nest_in_order(rasters, pass, empty_first, empty_other, opt.max_bins);
    if (!next) break;
    current = std::move(*next);
    if (current.bins < best.bins) best = current;
  }
  return best;
}

}  // namespace flowfold
