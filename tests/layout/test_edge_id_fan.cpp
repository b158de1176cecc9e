#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "layout/labels.h"
#include "layout/layout.h"
#include "layout/layout_test_nets.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// A closed cone: make_fan's `n` slivers around the apex, closed by a flat fan of `n` more round the base's
/// centre. Unfolded, both are fans of slivers side by side, their short edges 2π/n long.
Mesh make_closed_cone(int n, double apex) {
  Mesh m = make_fan(n, apex);
  const int centre = m.num_vertices();
  m.positions.push_back(Vec3(0, 0, 0));
  for (int i = 0; i < n; ++i) m.add_face(centre, 1 + (i + 1) % n, 1 + i);
  return m;
}

/// An edge id's box as the layout reserves it: `max_width` is 1.05 of the text's width.
struct IdRect {
  Vec2 c, u, v;
  double hw, hh;
};

IdRect id_rect(const Label& l, double inset) {
  const Vec2 u(std::cos(l.angle_rad), std::sin(l.angle_rad));
  return {l.center, u, Vec2(-u.y(), u.x()), l.max_width / 1.05 / 2 - inset, l.height / 2 - inset};
}

/// Separating axes: the two boxes overlap when no axis of either separates their projections.
bool rects_overlap(const IdRect& a, const IdRect& b) {
  const Vec2 d = b.c - a.c;
  for (const Vec2& axis : {a.u, a.v, b.u, b.v}) {
    const double ra = a.hw * std::abs(axis.dot(a.u)) + a.hh * std::abs(axis.dot(a.v));
    const double rb = b.hw * std::abs(axis.dot(b.u)) + b.hh * std::abs(axis.dot(b.v));
    if (std::abs(axis.dot(d)) >= ra + rb) return false;
  }
  return true;
}

/// Edge ids whose box overlaps another id's on the same page by more than 0.1 mm on each side.
int ids_over_ids(const Sheets& sheets) {
  int over = 0;
  for (const Page& page : sheets.pages) {
    std::vector<IdRect> ids;
    for (const Label& l : page.labels)
      if (l.kind == LabelKind::EdgeId) ids.push_back(id_rect(l, 0.1));
    for (size_t i = 0; i < ids.size(); ++i)
      for (size_t j = 0; j < ids.size(); ++j)
        if (i != j && rects_overlap(ids[i], ids[j])) {
          ++over;
          break;
        }
  }
  return over;
}

}  // namespace

TEST_CASE("a fan of 1.3 mm slivers: no edge id printed over another, none below the floor, each at least once") {
  // 80 slivers around the apex and 80 around the base centre, at 16 mm per unit: short edges of 1.26 mm,
  // a third of a three-digit id's width at 6 pt; the net is a comb of slits. Measured (session 19) with the
  // far spots but every id on both sides: 25 ids overlapping another, 62 over lines; with ids left off a side
  // that has no room where the partner's side shows them: 0, 47 over lines, 15 ids on one side only.
  const Mesh cone = make_closed_cone(80, 4);
  LayoutOptions o;
  o.size_mode = SizeMode::Scale;
  o.size = 16;
  const Sheets sheets = layout_sheets(cone, tabu_net(cone), o);
  std::map<std::string, int> printed;
  int below_floor = 0;
  const double floor_cap = 6 * 25.4 / 72 * 0.729;  // DejaVu Sans digits: 0.729 of the font size
  for (const Page& page : sheets.pages)
    for (const Label& l : page.labels)
      if (l.kind == LabelKind::EdgeId) ++printed[l.text], below_floor += l.height < floor_cap - 1e-9;
  const int over = ids_over_ids(sheets);
  MESSAGE(printed.size() << " of " << sheets.cut_pairs << " glued edges' ids printed, " << over
                         << " over another id, " << sheets.ids_one_sided.size() << " on one side only, "
                         << sheets.ids_crowded << " over lines");
  CHECK(sheets.ids_crowded > 0);  // a hard case: ids do crowd here
  CHECK(below_floor == 0);
  CHECK(over == 0);
  // Every glued edge's id is printed: twice, or once where one side had no room (and then that is said).
  CHECK(static_cast<int>(printed.size()) == sheets.cut_pairs);
  for (int id = 1; id <= sheets.cut_pairs; ++id) {
    const bool one_sided = std::ranges::count(sheets.ids_one_sided, id, &OneSidedId::id) > 0;
    CHECK(printed[edge_id_text(id)] == (one_sided ? 1 : 2));
  }
  if (!sheets.ids_one_sided.empty()) {
    std::string footers;
    for (const Page& page : sheets.pages)
      for (const Label& l : page.labels)
        if (l.kind == LabelKind::PageNumber) footers += l.text + "\n";
    CHECK(footers.find("edge id(s) " + edge_id_text(sheets.ids_one_sided.front().id)) != std::string::npos);
  }
}
