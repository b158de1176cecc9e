#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "layout/layout.h"
#include "layout/layout_test_nets.h"
#include "mesh/decimate.h"
#include "mesh/validate.h"
#include "render/text_outline.h"
#include "support/test_models.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// The ink of a label as printed: the box of its glyph outlines in the label's own frame (centre, angle).
struct InkBox {
  Vec2 center, along, up;
  double x0, x1, y0, y1;
};

InkBox ink_box(const Label& l) {
  const Vec2 along(std::cos(l.angle_rad), std::sin(l.angle_rad)), up(-along.y(), along.x());
  InkBox b{l.center, along, up, INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const auto& loop : label_outlines(l, "DejaVu Sans"))
    for (const Vec2& p : loop) {
      const Vec2 q = p - l.center;
      b.x0 = std::min(b.x0, along.dot(q)), b.x1 = std::max(b.x1, along.dot(q));
      b.y0 = std::min(b.y0, up.dot(q)), b.y1 = std::max(b.y1, up.dot(q));
    }
  return b;
}

/// The segment a-b meets the box shrunk by `inset` mm (Liang-Barsky clipping in the box's frame).
bool crosses(const InkBox& b, const Segment& s, double inset) {
  const Vec2 pa = s.a - b.center, pb = s.b - b.center;
  const Vec2 p(b.along.dot(pa), b.up.dot(pa)), d = Vec2(b.along.dot(pb), b.up.dot(pb)) - p;
  double t0 = 0, t1 = 1;
  const double lo[2] = {b.x0 + inset, b.y0 + inset}, hi[2] = {b.x1 - inset, b.y1 - inset};
  for (int axis = 0; axis < 2; ++axis) {
    if (lo[axis] >= hi[axis]) return false;
    if (std::abs(d[axis]) < 1e-12) {
      if (p[axis] < lo[axis] || p[axis] > hi[axis]) return false;
      continue;
    }
    double a = (lo[axis] - p[axis]) / d[axis], c = (hi[axis] - p[axis]) / d[axis];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a), t1 = std::min(t1, c);
    if (t0 > t1) return false;
  }
  return true;
}

/// Two labels' ink boxes overlap by more than `inset` mm (separating axes of the two rectangles).
bool inks_overlap(const InkBox& a, const InkBox& b, double inset) {
  auto half = [&](const InkBox& x, const Vec2& axis) {
    return 0.5 * ((x.x1 - x.x0) * std::abs(axis.dot(x.along)) + (x.y1 - x.y0) * std::abs(axis.dot(x.up))) - inset;
  };
  auto mid = [](const InkBox& x) { return x.center + x.along * (0.5 * (x.x0 + x.x1)) + x.up * (0.5 * (x.y0 + x.y1)); };
  const Vec2 d = mid(b) - mid(a);
  for (const Vec2& axis : {a.along, a.up, b.along, b.up})
    if (std::abs(axis.dot(d)) >= half(a, axis) + half(b, axis)) return false;
  return true;
}

struct IdCounts {
  int ids = 0, over_cuts = 0, over_lines = 0, below_floor = 0, crowded = 0, over_ids = 0, one_sided = 0;
  int said_over_folds = -1, said_over_cuts = -1, said_over_ids = -1;  // the warning's counts, -1 if none
};

/// The warning's "(F over folds only, C over cuts, I over other ids)" read into `c`.
void read_crowded_warning(const Sheets& sheets, IdCounts& c) {
  for (const std::string& w : sheets.warnings)
    if (w.find("have no room") != std::string::npos) {
      const size_t at = w.find(" pt and are printed over other lines (");
      if (at == std::string::npos) return;
      std::sscanf(w.c_str() + at, " pt and are printed over other lines (%d over folds only, %d over cuts, %d over other ids)",
                  &c.said_over_folds, &c.said_over_cuts, &c.said_over_ids);
    }
}

/// Every edge id of `sheets`: how many have a cut line (piece or tab outline) through their ink, how many
/// any drawn line (cut or fold), how many overlap another id's ink, and how many are below the 6 pt floor.
IdCounts count_ids(const Sheets& sheets) {
  IdCounts c;
  const double floor_cap = 6 * 25.4 / 72 * 0.729;  // DejaVu Sans digits: 0.729 of the font size
  for (const Page& page : sheets.pages) {
    std::vector<InkBox> inks;
    for (const Label& l : page.labels) {
      if (l.kind != LabelKind::EdgeId) continue;
      ++c.ids;
      if (l.height < floor_cap - 1e-9) ++c.below_floor;
      const InkBox box = ink_box(l);
      inks.push_back(box);
      // 0.05 mm in: a line that only grazes the digits' outer edge still leaves them readable.
      auto through = [&](const Segment& s) { return crosses(box, s, 0.05); };
      const bool cut = std::any_of(page.cuts.begin(), page.cuts.end(), through);
      const bool fold = std::any_of(page.folds.begin(), page.folds.end(), [&](const FoldLine& f) { return through(f.line); });
      c.over_cuts += cut;
      c.over_lines += cut || fold;
    }
    for (size_t i = 0; i < inks.size(); ++i)
      for (size_t j = 0; j < inks.size(); ++j)
        if (i != j && inks_overlap(inks[i], inks[j], 0.05)) {
          ++c.over_ids;
          break;
        }
  }
  c.crowded = sheets.ids_crowded;
  c.one_sided = static_cast<int>(sheets.ids_one_sided.size());
  read_crowded_warning(sheets, c);
  return c;
}

/// A real model decimated to `faces` (what `--faces auto` keeps at A4), unfolded and laid out at the defaults.
Sheets default_sheets(const std::string& path, int faces) {
  DecimateOptions d;
  d.target_faces = faces;
  const Mesh mesh = decimate_mesh(load_valid_mesh(path), d);
  LayoutOptions o;
  o.title = path;
  return layout_sheets(mesh, tabu_net(mesh), o);
}

}  // namespace

TEST_CASE("edge ids on fine real meshes at the defaults: few with a line through them, none below the floor") {
  // Measured (session 17) with the placement before it, ids with a cut / any line through them: the bunny
  // 5 / 22 of 284, the spider 7 / 12 of 334, 3DSMaxExport 95 / 331 of 1 402; with it 0 / 11, 1 / 6, 15 / 161;
  // session 18 (ids turned inside a face, farther out with a leader, over a tab before over an id): 0 / 5,
  // 0 / 1, 10 / 103; session 19 (far out with a long leader before over cuts, an id with no room clear of
  // other ids left off a side whose partner shows it): 0 / 5, 0 / 1, 6 / 99, and no id's ink over another's.
  struct Case {
    const char* rel;
    int faces;
    double max_over_cuts, max_over_lines;  // fractions of the ids
  };
  for (const Case& k : {Case{"bunny/bunny.obj", 282, 0.004, 0.03},
                        Case{"assimp-testmodels/root/usr/share/assimp/models/OBJ/spider.obj", 320, 0.002, 0.01},
                        Case{"assimp-testmodels/root/usr/share/assimp/models/STL/3DSMaxExport.STL", 1358, 0.006, 0.1}}) {
    const std::string path = flowfold::test::fetched_model_or_skip(k.rel);
    if (path.empty()) continue;
    CAPTURE(k.rel);
    const IdCounts c = count_ids(default_sheets(path, k.faces));
    MESSAGE(std::string(k.rel) << ": " << c.ids << " ids, " << c.over_cuts << " with a cut through them, "
                               << c.over_lines << " with a line, " << c.over_ids << " over another id, " << c.crowded
                               << " reported crowded, " << c.one_sided << " on one side only");
    CHECK(c.ids > 0);
    CHECK(c.below_floor == 0);
    CHECK(c.over_cuts <= k.max_over_cuts * c.ids);
    CHECK(c.over_lines <= k.max_over_lines * c.ids);
    CHECK(c.over_ids == 0);
    CHECK(c.said_over_ids <= 0);  // -1: nothing crowded
    // The run reports every id it could not keep clear of lines: at least those found here; and what they
    // are over: every id with a cut through it is among those it says are over cuts or over other ids.
    CHECK(c.crowded >= c.over_lines);
    if (c.crowded > 0) {
      CHECK(c.said_over_folds + c.said_over_cuts + c.said_over_ids == c.crowded);
      CHECK(c.over_cuts <= c.said_over_cuts + c.said_over_ids);
    }
  }
}

TEST_CASE("ink boxes of two ids: on each other they overlap, side by side or merely touching they do not") {
  const Label a{"123", Vec2(10, 10), 0.3, 1.54, 4, LabelKind::EdgeId};
  Label b = a;
  CHECK(inks_overlap(ink_box(a), ink_box(b), 0.05));
  b.center = a.center + Vec2(1.0, 0.5);
  CHECK(inks_overlap(ink_box(a), ink_box(b), 0.05));
  b.center = a.center + Vec2(std::cos(a.angle_rad), std::sin(a.angle_rad)) * 5.0;  // beside it along its baseline
  CHECK_FALSE(inks_overlap(ink_box(a), ink_box(b), 0.05));
  b.center = a.center + Vec2(-std::sin(a.angle_rad), std::cos(a.angle_rad)) * 1.6;  // one row up: touching
  CHECK_FALSE(inks_overlap(ink_box(a), ink_box(b), 0.05));
}
