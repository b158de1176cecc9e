#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "layout/layout.h"
#include "render/cutter_test_util.h"
#include "render/text_outline.h"

using namespace flowfold;
using namespace flowfold::testing;

TEST_CASE("engraved edge ids (DXF ENGRAVE outlines) are as tall as printed ones: never below --min-font") {
  const Mesh m = make_icosphere(2);
  const Net net = tabu_net(m);
  for (double min_font : {6.0, 9.0}) {
    LayoutOptions o;
    o.min_font = min_font;
    const Sheets s = layout_sheets(m, net, o);
    const double cap = min_font * 25.4 / 72 * 0.729;  // DejaVu Sans digits: 0.729 of the font size
    int ids = 0;
    for (const Page& page : s.pages)
      for (const Label& l : page.labels) {
        if (l.kind != LabelKind::EdgeId) continue;
        ++ids;
        CHECK(l.height >= cap - 1e-9);
        // The glyph outlines' extent across the baseline: the digits' height as a laser engraves them.
        const Vec2 up(-std::sin(l.angle_rad), std::cos(l.angle_rad));
        double lo = INFINITY, hi = -INFINITY;
        for (const auto& loop : label_outlines(l, "DejaVu Sans"))
          for (const Vec2& p : loop) lo = std::min(lo, up.dot(p)), hi = std::max(hi, up.dot(p));
        CHECK(hi - lo >= 0.97 * cap);
      }
    CHECK(ids == 2 * s.cut_pairs);
  }
}
