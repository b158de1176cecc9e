#include "layout/layouter.h"

#include <algorithm>
#include <cmath>

#include "layout/geometry2d.h"
#include "layout/labels.h"

namespace flowfold::layout_detail {

namespace {

/// The member of a glued edge's side under the middle of `base` (mm): the face a tab there hangs on.
template <class CornerFn>
int member_under(const std::vector<EdgeSide>& members, const Vec2& mid, const CornerFn& C) {
  int best = 0;
  double best_d = INFINITY;
  for (size_t i = 0; i < members.size(); ++i) {
    const Vec2 a = C(members[i].face, members[i].k), b = C(members[i].face, members[i].k + 1);
    const double d = (0.5 * (a + b) - mid).norm() - 0.5 * (b - a).norm();
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

std::vector<Draft> Layouter::build_drafts(double scale_mm) {
  const double s = scale_mm / net_->scale;  // mm per net unit
  const int np = static_cast<int>(net_->pieces.size());
  auto C = [&](int f, int k) -> Vec2 { return net_->corners[f][k % 3] * s; };

  // Two grids per piece of one extent: its triangles, and the tabs (then the ids outside it) placed on it.
  std::vector<PolygonGrid> grids, tab_grids;
  grids.reserve(np);
  tab_grids.reserve(np);
  for (const NetPiece& piece : net_->pieces) {
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    double edge_sum = 0;
    for (int f : piece.faces)
      for (int k = 0; k < 3; ++k) {
        lo = lo.cwiseMin(C(f, k)), hi = hi.cwiseMax(C(f, k));
        edge_sum += (C(f, k + 1) - C(f, k)).norm();
      }
    const double pad = opt_.tab_width + 1;
    lo -= Vec2(pad, pad), hi += Vec2(pad, pad);
    const double nf = std::max<double>(1, piece.faces.size());
    const double cell = std::max({edge_sum / (3 * nf), std::sqrt((hi - lo).prod() / nf), 1e-6});
    grids.emplace_back(lo, hi, cell);
    tab_grids.emplace_back(lo, hi, cell);
    for (int f : piece.faces) grids.back().add({C(f, 0), C(f, 1), C(f, 2)});
  }
  TabResult tabs = place_tabs({opt_, mesh_.faces, positions_, glued_, piece_of_}, s, grids, tab_grids);
  sheets_.tabs_dropped = tabs.dropped;
  sheets_.tabs_dropped_slits = tabs.dropped_slits;
  sheets_.slits = tabs.slits;
  sheets_.tabs_shrunk = tabs.shrunk;
  sheets_.tabs_narrowed = tabs.narrowed;
  if (tabs.warning) sheets_.warnings.push_back(*tabs.warning);
  const TabPlan& tab_of = tabs.plan;

  std::vector<Draft> drafts(np);
  for (int p = 0; p < np; ++p) {
    Draft& d = drafts[p];
    for (int f : net_->pieces[p].faces) {
      d.faces.push_back({C(f, 0), C(f, 1), C(f, 2)});
      d.face_mesh.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int e = topo_.face_edge[f][k];
        const Vec2 a = C(f, k), b = C(f, k + 1);
        switch (edges_.role[e]) {
          case EdgeRole::Hinge: {
            if (net_->parent[f] != topo_.neighbor[f][k]) break;  // drawn once, from the child's side
            const double deg = std::abs(edges_.bend[e]) * 180 / kPi;
            if (deg < opt_.flat_angle) break;
            d.folds.push_back({{a, b}, edges_.bend[e] > 0 ? FoldKind::Mountain : FoldKind::Valley, deg});
            break;
          }
          case EdgeRole::Boundary:
            d.cuts.push_back({a, b});
            break;
          case EdgeRole::CutPair: {
            const int gi = glued_.glued_of[e];
            if (gi < 0) {
              // A closed cut: both sides are one line of the piece. Inside a flat region nothing is drawn; a
              // bent one (in line with a hinge) is folded like a hinge. Drawn once, from its first side.
              const auto& first = topo_.edges[e].sides[0];
              const double deg = std::abs(edges_.bend[e]) * 180 / kPi;
              if (first[0] == f && first[1] == k && deg >= opt_.flat_angle)
                d.folds.push_back({{a, b}, edges_.bend[e] > 0 ? FoldKind::Mountain : FoldKind::Valley, deg});
              break;
            }
            const GluedEdge& ge = glued_.glued[gi];
            // A glued edge's side is drawn whole, from its first member.
            const int side = ge.sides[0].front() == EdgeSide{f, k} ? 0 : ge.sides[1].front() == EdgeSide{f, k} ? 1 : -1;
            if (side < 0) break;
            const Vec2 A = ge.base[side][0] * s, B = ge.base[side][1] * s;
            if (!((B - A).norm() > 0)) break;
            const auto& tab = tab_of[gi][side];
            if (!tab) {
              d.cuts.push_back({A, B});
              break;
            }
            const auto& poly = tab->polygon;
            const double tol = 1e-9 * std::max(1.0, (B - A).norm());
            if ((poly[0] - A).norm() > tol) d.cuts.push_back({A, poly[0]});  // a narrowed tab: the rest is cut
            if ((B - poly[1]).norm() > tol) d.cuts.push_back({poly[1], B});
            d.folds.push_back({{poly[0], poly[1]}, FoldKind::Tab, 0});
            for (size_t i = 1; i < poly.size(); ++i) d.cuts.push_back({poly[i], poly[(i + 1) % poly.size()]});
            const int m = member_under(ge.sides[side], 0.5 * (poly[0] + poly[1]), C);
            const EdgeSide on = ge.sides[side][m];
            const EdgeSide under = ge.sides[1 - side][ge.sides[side].size() - 1 - m];
            d.tabs.push_back({poly, gi + 1, on.face, on.k, under.face, {C(on.face, on.k), C(on.face, on.k + 1)}});
            break;
          }
        }
      }
    }
  }
  place_edge_labels(s, tab_of, grids, tab_grids, drafts);
  return drafts;
}

}  // namespace flowfold::layout_detail
