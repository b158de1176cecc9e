// Nesting by outlines (layout/nesting.h) on its own data: random convex parts, concave shapes, long sticks.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/random.h"
#include "layout/geometry2d.h"
#include "layout/nesting.h"

using namespace flowfold;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

std::vector<Vec2> placed(const std::vector<Vec2>& part, const NestPlacement& p) {
  const double c = std::cos(p.angle), s = std::sin(p.angle);
  std::vector<Vec2> out;
  for (const Vec2& q : part) out.push_back(Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y()) + p.offset);
  return out;
}

double point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

/// Distance between two convex polygons (0 when they overlap).
double convex_distance(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  if (convex_overlap(p, q, 0)) return 0;
  double d = INFINITY;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = 0; j < q.size(); ++j) {
      const Vec2 &a = p[i], &b = p[(i + 1) % p.size()], &c = q[j], &e = q[(j + 1) % q.size()];
      d = std::min({d, point_segment(a, c, e), point_segment(b, c, e), point_segment(c, a, b), point_segment(e, a, b)});
    }
  return d;
}

/// Every part of every placed shape inside its page's area, and parts of different shapes at least `gap` apart.
void check_nesting(const std::vector<NestShape>& shapes, const NestResult& r, const Rect& first, const Rect& other,
                   double gap) {
  REQUIRE(r.placements.size() == shapes.size());
  std::vector<std::vector<std::vector<Vec2>>> ink(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) {
    const NestPlacement& p = r.placements[i];
    REQUIRE(p.bin >= 0);
    REQUIRE(p.bin < r.bins);
    const Rect& area = p.bin == 0 ? first : other;
    for (const auto& part : shapes[i].parts) {
      ink[i].push_back(placed(part, p));
      for (const Vec2& v : ink[i].back()) {
        CHECK(v.x() >= area.x0 - 1e-9);
        CHECK(v.x() <= area.x1 + 1e-9);
        CHECK(v.y() >= area.y0 - 1e-9);
        CHECK(v.y() <= area.y1 + 1e-9);
      }
    }
  }
  double closest = INFINITY;
  for (size_t i = 0; i < shapes.size(); ++i)
    for (size_t j = i + 1; j < shapes.size(); ++j)
      if (r.placements[i].bin == r.placements[j].bin)
        for (const auto& a : ink[i])
          for (const auto& b : ink[j]) closest = std::min(closest, convex_distance(a, b));
  CHECK(closest >= gap - 1e-9);
}

double total_area(const std::vector<NestShape>& shapes) {
  double a = 0;
  for (const NestShape& s : shapes)
    for (const auto& part : s.parts)
      for (size_t i = 0; i < part.size(); ++i) a += 0.5 * cross2(Vec2(0, 0), part[i], part[(i + 1) % part.size()]);
  return a;
}

}  // namespace

TEST_CASE("nesting random convex shapes: all ink inside the pages, shapes at least the gap apart, deterministic") {
  Rng rng(7);
  auto uniform = [&](double a, double b) { return a + (b - a) * rng.uniform(); };
  const Rect first{10, 40, 200, 281}, other{10, 10, 200, 281};
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<NestShape> shapes;
    const int n = 5 + trial * 6;
    for (int i = 0; i < n; ++i) {
      NestShape s;
      // Two to four triangles fanned around a centre: a star-like, often concave shape.
      const Vec2 c(uniform(0, 50), uniform(0, 50));
      const int arms = 2 + static_cast<int>(uniform(0, 3));
      for (int k = 0; k < arms; ++k) {
        const double t = uniform(0, 2 * kPi), len = uniform(10, 70);
        const Vec2 tip = c + len * Vec2(std::cos(t), std::sin(t));
        const Vec2 side = 5 * Vec2(-std::sin(t), std::cos(t));
        s.parts.push_back({c - side, tip, c + side});
      }
      shapes.push_back(s);
    }
    const NestOptions opt{3, 0.5, 8};
    const NestResult r = nest_shapes(shapes, first, other, opt);
    CAPTURE(trial);
    check_nesting(shapes, r, first, other, opt.gap);
    const NestResult again = nest_shapes(shapes, first, other, opt);
    for (size_t i = 0; i < shapes.size(); ++i) {
      CHECK(again.placements[i].bin == r.placements[i].bin);
      CHECK(again.placements[i].offset == r.placements[i].offset);
      CHECK(again.placements[i].angle == r.placements[i].angle);
    }
  }
}

TEST_CASE("nesting puts a small piece into a large piece's concavity") {
  // A U of 120 × 120 mm with a 60 × 80 mm notch open at the top, and a 40 × 40 square: on a 130 × 130 page
  // no box packer fits both; nesting puts the square inside the U.
  NestShape u;
  u.parts = {rect(0, 0, 30, 120), rect(90, 0, 120, 120), rect(0, 80, 120, 120)};
  NestShape square;
  square.parts = {rect(0, 0, 40, 40)};
  const Rect page{0, 0, 130, 130};
  const NestResult r = nest_shapes({u, square}, page, page, {3, 0.5, 4});
  check_nesting({u, square}, r, page, page, 3);
  CHECK(r.bins == 1);
  CHECK(r.placements[1].bin == 0);
}

TEST_CASE("nesting turns a stick that only fits diagonally, and reports what fits no page") {
  NestShape stick;
  stick.parts = {rect(0, 0, 125, 4)};  // longer than the 100 mm square's side, shorter than its diagonal
  NestShape huge;
  huge.parts = {rect(0, 0, 150, 150)};
  const Rect page{0, 0, 100, 100};
  const NestResult r = nest_shapes({stick, huge}, page, page, {3, 0.5, 8});
  CHECK(r.placements[0].bin == 0);
  CHECK(std::abs(std::remainder(r.placements[0].angle, kPi / 2)) == doctest::Approx(kPi / 4));
  check_nesting({stick}, NestResult{{r.placements[0]}, r.bins}, page, page, 3);
  CHECK(r.placements[1].bin == -1);
}

TEST_CASE("nesting turns sticks that fit in no eighth or sixteenth turn along the diagonal, several to a page") {
  // 318 × 6-11 mm sticks on a 190 × 277 mm page (its diagonal 336 mm): only turns near 56° fit, which none of
  // k · 22.5° is; without the fitting turn each would be reported as fitting no page (and tiled over two).
  std::vector<NestShape> sticks(6);
  for (size_t i = 0; i < sticks.size(); ++i) sticks[i].parts = {rect(0, 0, 318, 6), rect(100, 6, 120, 6.0 + i)};
  const Rect first{10, 10, 200, 287}, other{10, 10, 200, 287};
  NestOptions opt{3, 0.5, 8};
  opt.search = true;
  const NestResult r = nest_shapes(sticks, first, other, opt);
  check_nesting(sticks, r, first, other, opt.gap);
  CHECK(r.bins < static_cast<int>(sticks.size()));  // parallel sticks share pages
  const NestResult again = nest_shapes(sticks, first, other, opt);
  for (size_t i = 0; i < sticks.size(); ++i) {
    CHECK(again.placements[i].bin == r.placements[i].bin);
    CHECK(again.placements[i].offset == r.placements[i].offset);
  }
  NestShape longer;
  longer.parts = {rect(0, 0, 340, 6)};  // longer than the diagonal: fits no page in any turn
  CHECK(nest_shapes({longer}, first, other, opt).placements[0].bin == -1);
}

TEST_CASE("nesting leans needles that fit only off the eighth turns side by side, many to a page") {
  // 16 sticks of 290 × 6 mm on a 190 × 277 mm page: turned to the most slack on both sides (near the
  // diagonal, some 20 mm each) a stick leaves room for few beside it; turned steeply, its ends at the page's
  // top and bottom, it leaves a band some 80 mm wide, where the others lean side by side.
  std::vector<NestShape> sticks(16);
  for (size_t i = 0; i < sticks.size(); ++i) sticks[i].parts = {rect(0, 0, 290, 6), rect(140, 6, 150, 6.0 + 0.5 * i)};
  const Rect page{10, 10, 200, 287};
  const NestOptions opt{3, 0.5, 8};
  const NestResult r = nest_shapes(sticks, page, page, opt);
  check_nesting(sticks, r, page, page, opt.gap);
  CHECK(r.bins <= 3);  // 5 when each took the turn of the most slack on both sides
  for (const NestPlacement& p : r.placements) CHECK(p.bin >= 0);  // none tiled
}

TEST_CASE("nesting fills pages: triangles of a strip pair up, page area used well beyond their boxes") {
  // 60 right triangles 40 × 40 mm: their boxes cover 1 600 mm² each, the triangles half that; pairs turned
  // against each other fill a box each. A 190 × 270 page holds 4 × 6 = 24 boxes, so boxes need 3 pages.
  std::vector<NestShape> shapes(60);
  for (NestShape& s : shapes) s.parts = {{Vec2(0, 0), Vec2(40, 0), Vec2(0, 40)}};
  const Rect page{0, 0, 190, 270};
  const NestResult r = nest_shapes(shapes, page, page, {2, 0.5, 8});
  check_nesting(shapes, r, page, page, 2);
  CHECK(r.bins <= 2);
  CHECK(total_area(shapes) / (r.bins * page.width() * page.height()) > 0.45);
}

TEST_CASE("nesting refuses a cell or gap that makes no sense") {
  const Rect page{0, 0, 100, 100};
  CHECK_THROWS(nest_shapes({}, page, page, {3, 0, 8}));
  CHECK_THROWS(nest_shapes({}, page, page, {-1, 0.5, 8}));
  CHECK_THROWS(nest_shapes({}, Rect{0, 0, 0.1, 100}, page, {3, 0.5, 8}));
  CHECK(nest_shapes({}, page, page).bins == 1);
}

TEST_CASE("nesting keeps the gap as a distance, not a square: two squares meet corner to corner diagonally") {
  // Two 7 mm squares, 4 mm apart, on an 18 mm page: side by side they need 18 mm plus the raster's rounding
  // either way; corner to corner they are 3 mm apart in x and in y, 4.2 mm apart as the crow flies.
  NestShape square;
  square.parts = {rect(0, 0, 7, 7)};
  const Rect page{0, 0, 18, 18};
  const NestResult r = nest_shapes({square, square}, page, page, {4, 0.5, 4});
  check_nesting({square, square}, r, page, page, 4);
  CHECK(r.bins == 1);
}

TEST_CASE("nesting's search: never more pages than the plain pass, fewer on some random sets, same rules") {
  Rng rng(23);
  auto uniform = [&](double a, double b) { return a + (b - a) * rng.uniform(); };
  const Rect first{10, 40, 200, 281}, other{10, 10, 200, 281};
  int fewer = 0, plain_pages = 0, search_pages = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<NestShape> shapes;
    const int n = 6 + 2 * trial;
    for (int i = 0; i < n; ++i) {
      NestShape s;
      const Vec2 c(uniform(0, 60), uniform(0, 60));
      const int arms = 2 + static_cast<int>(uniform(0, 3));
      for (int k = 0; k < arms; ++k) {
        const double t = uniform(0, 2 * kPi), len = uniform(30, 90);
        const Vec2 tip = c + len * Vec2(std::cos(t), std::sin(t));
        const Vec2 side = 12 * Vec2(-std::sin(t), std::cos(t));
        s.parts.push_back({c - side, tip, c + side});
      }
      shapes.push_back(s);
    }
    NestOptions opt{3, 0.5, 8};
    const NestResult plain = nest_shapes(shapes, first, other, opt);
    opt.search = true;
    const NestResult searched = nest_shapes(shapes, first, other, opt);
    CAPTURE(trial);
    check_nesting(shapes, searched, first, other, opt.gap);
    CHECK(searched.bins <= plain.bins);
    fewer += searched.bins < plain.bins;
    plain_pages += plain.bins, search_pages += searched.bins;
    // Every page it counts holds a shape.
    std::vector<int> on_page(searched.bins, 0);
    for (const NestPlacement& p : searched.placements) ++on_page[p.bin];
    for (const int k : on_page) CHECK(k > 0);
    const NestResult again = nest_shapes(shapes, first, other, opt);
    for (size_t i = 0; i < shapes.size(); ++i) {
      CHECK(again.placements[i].bin == searched.placements[i].bin);
      CHECK(again.placements[i].offset == searched.placements[i].offset);
    }
  }
  MESSAGE("pages: plain " << plain_pages << ", search " << search_pages);
  CHECK(fewer >= 1);
}

TEST_CASE("nesting's search keeps pages open: small shapes that come late fill the holes of the first pages") {
  // One 170 mm square and sixteen of 150 mm, each alone on an A4 page (190 × 257 mm), leave a band of one
  // row of three 60 mm squares below each (the search's plain pass closes a page after it refused 8 shapes
  // in a row, here every page but the last eight, so late small squares open new pages there). 51 small
  // squares fit the bands exactly: 17 pages, which a pass with every page kept open reaches.
  const Rect area{10, 10, 200, 267};
  std::vector<NestShape> shapes;
  auto square = [&](double side) { shapes.push_back(NestShape{{rect(0, 0, side, side)}}); };
  square(170);
  for (int i = 0; i < 16; ++i) square(150);
  for (int i = 0; i < 51; ++i) square(60);
  NestOptions opt{3, 0.5, 8};
  opt.search = true;
  const NestResult r = nest_shapes(shapes, area, area, opt);
  check_nesting(shapes, r, area, area, opt.gap);
  CHECK(r.bins == 17);
  std::vector<int> small_on_page(r.bins, 0);
  for (size_t i = 17; i < shapes.size(); ++i) ++small_on_page[r.placements[i].bin];
  for (const int k : small_on_page) CHECK(k == 3);
}

TEST_CASE("nesting without a gap: shapes touch at most, never overlap") {
  // Twenty 30 × 20 mm rectangles and as many right triangles on 100 × 100 mm pages, gap 0.
  std::vector<NestShape> shapes;
  for (int i = 0; i < 20; ++i) {
    NestShape r, t;
    r.parts = {rect(0, 0, 30, 20)};
    t.parts = {{Vec2(0, 0), Vec2(25, 0), Vec2(0, 25)}};
    shapes.push_back(r);
    shapes.push_back(t);
  }
  const Rect page{0, 0, 100, 100};
  for (const bool search : {false, true}) {
    NestOptions opt{0, 0.5, 8};
    opt.search = search;
    const NestResult r = nest_shapes(shapes, page, page, opt);
    CAPTURE(search);
    check_nesting(shapes, r, page, page, 0);
    // Overlap, not only distance: no two shapes' parts share interior points.
    int overlapping = 0;
    for (size_t i = 0; i < shapes.size(); ++i)
      for (size_t j = i + 1; j < shapes.size(); ++j)
        if (r.placements[i].bin == r.placements[j].bin)
          overlapping += convex_overlap(placed(shapes[i].parts[0], r.placements[i]),
                                        placed(shapes[j].parts[0], r.placements[j]), 1e-6);
    CHECK(overlapping == 0);
  }
}

TEST_CASE("nesting's page budget: over it nothing is placed; at it or above, the same placements as without") {
  // The 60 triangles of the strip test: two pages (measured there).
  std::vector<NestShape> shapes(60);
  for (NestShape& s : shapes) s.parts = {{Vec2(0, 0), Vec2(40, 0), Vec2(0, 40)}};
  const Rect page{0, 0, 190, 270};
  NestOptions opt{2, 0.5, 8};
  opt.search = true;
  const NestResult free = nest_shapes(shapes, page, page, opt);
  REQUIRE(free.bins >= 2);
  CHECK_FALSE(free.over_budget);
  opt.max_bins = free.bins - 1;
  CHECK(nest_shapes(shapes, page, page, opt).over_budget);
  for (const int budget : {free.bins, free.bins + 3}) {
    opt.max_bins = budget;
    const NestResult r = nest_shapes(shapes, page, page, opt);
    CAPTURE(budget);
    CHECK_FALSE(r.over_budget);
    CHECK(r.bins == free.bins);
    for (size_t i = 0; i < shapes.size(); ++i) {
      CHECK(r.placements[i].bin == free.placements[i].bin);
      CHECK(r.placements[i].offset == free.placements[i].offset);
    }
  }
}
