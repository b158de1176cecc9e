#include "layout/layouter.h"

#include <algorithm>
#include <cmath>

#include "layout/geometry2d.h"
#include "layout/tabs.h"

namespace flowfold::layout_detail {

namespace {

double corner_angle(const Vec3& v, const Vec3& p, const Vec3& q) {
  const Vec3 a = p - v, b = q - v;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

std::vector<std::array<std::optional<PlacedTab>, 2>> Layouter::place_tabs(double s) {
  const int np = static_cast<int>(net_->pieces.size());
  auto C = [&](int f, int k) -> Vec2 { return net_->corners[f][k % 3] * s; };

  // Two grids per piece of one extent: its triangles, and the tabs placed on it.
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

  // Tabs. tab_of[pair][side] is the placed tab or nothing. Each pair (each side with --tabs both) gets a list
  // of candidate shapes, largest first: full height down to the smallest printable one, and narrower side
  // angles (a 45° side runs into the faces next to a corner where the net leaves less room there). The
  // pairs with the fewest candidates clear of their piece choose first, so a pair with no alternative is
  // not blocked by the tab of one that had many.
  std::vector<std::array<std::optional<PlacedTab>, 2>> tab_of(pairs_.size());
  const double max_angle = opt_.tab_angle * kPi / 180;
  struct Candidate {
    std::vector<Vec2> polygon;
    double height, area;
    int side;
    bool full;  // the requested height and angle (clipped only by the glued face's corners)
  };
  auto candidates_on = [&](const CutPair& pair, int side, std::vector<Candidate>& out) {
    const auto [f, k] = pair.side[side];
    const int g = pair.side[1 - side][0];
    const Triangle& tg = mesh_.faces[g];
    // The tab is glued under face g: its sides must not leave g, so clip them to g's corner angles.
    const int va = mesh_.faces[f][k], vb = mesh_.faces[f][(k + 1) % 3];
    auto angle_in_g = [&](int v) {
      for (int c = 0; c < 3; ++c)
        if (tg[c] == v) return corner_angle(positions_[v], positions_[tg[(c + 1) % 3]], positions_[tg[(c + 2) % 3]]);
      return max_angle;
    };
    const double ga = angle_in_g(va), gb = angle_in_g(vb);
    const bool search = opt_.tab_placement == TabPlacement::Search;
    std::vector<double> angles = {max_angle};
    for (double deg : {30.0, 15.0})
      if (search && deg * kPi / 180 < max_angle - 1e-9) angles.push_back(deg * kPi / 180);
    std::vector<double> heights = {1.0, 0.7, 0.5, 0.35, 0.25};
    if (search && opt_.min_tab_width < 0.25 * opt_.tab_width)
      heights.push_back(opt_.min_tab_width / opt_.tab_width * 1.0001);
    for (double angle : angles)
      for (double factor : heights) {
        const double ta = std::clamp(ga, 1e-3, angle), tb = std::clamp(gb, 1e-3, angle);
        std::vector<Vec2> poly = tab_polygon(C(f, k), C(f, k + 1), ta, tb, factor * opt_.tab_width);
        if (poly.size() < 3) continue;
        // The tab's real height (a triangle may be lower than asked): reject slivers.
        const Vec2 a = poly[0], b = poly[1];
        const double len = (b - a).norm();
        double h = 0, area = 0;
        for (size_t i = 2; i < poly.size(); ++i) h = std::max(h, std::abs(cross2(a, b, poly[i])) / len);
        for (size_t i = 0; i < poly.size(); ++i) area += cross2(Vec2(0, 0), poly[i], poly[(i + 1) % poly.size()]);
        if (h < opt_.min_tab_width) continue;
        if (grids[piece_of_[f]].overlaps(poly)) continue;  // into its own piece: never possible
        // First fit tries both sides at one height before the next: order by height only.
        out.push_back({std::move(poly), h, search ? std::abs(area) / 2 : factor, side, factor == 1.0 && angle == max_angle});
      }
  };
  struct Job {
    int pair;
    std::vector<Candidate> candidates;
  };
  std::vector<Job> jobs;
  if (opt_.tabs != TabMode::None) {
    for (const CutPair& pair : pairs_) {
      const int pref = (opt_.tabs == TabMode::Alternate && pair.id % 2 == 0) ? 1 : 0;
      for (int side : {pref, 1 - pref}) {
        if (opt_.tabs == TabMode::Both || side == pref) jobs.push_back({pair.id, {}});
        candidates_on(pair, side, jobs.back().candidates);
      }
    }
    for (Job& job : jobs)
      std::stable_sort(job.candidates.begin(), job.candidates.end(),
                       [](const Candidate& x, const Candidate& y) { return x.area > y.area * (1 + 1e-9); });
    if (opt_.tab_placement == TabPlacement::Search)
      std::stable_sort(jobs.begin(), jobs.end(),
                       [](const Job& x, const Job& y) { return x.candidates.size() < y.candidates.size(); });
  }
  std::vector<int> dropped;
  int shrunk = 0;
  for (Job& job : jobs) {
    bool ok = false;
    for (Candidate& c : job.candidates) {
      const int f = pairs_[job.pair - 1].side[c.side][0];
      PolygonGrid& tabs = tab_grids[piece_of_[f]];
      if (tabs.overlaps(c.polygon)) continue;
      tabs.add(c.polygon);
      shrunk += !c.full;
      tab_of[job.pair - 1][c.side] = PlacedTab{std::move(c.polygon), c.height};
      ok = true;
      break;
    }
    if (!ok) dropped.push_back(job.pair);
  }
  std::sort(dropped.begin(), dropped.end());
  sheets_.tabs_dropped = static_cast<int>(dropped.size());
  sheets_.tabs_shrunk = shrunk;
  // A slit: both sides of the cut are on one piece and meet at one corner, a narrow wedge between them (the
  // angle deficit of a nearly flat vertex). No tab fits there on either side, however small.
  int slits = 0;
  for (int id : dropped) {
    const auto [f, k] = pairs_[id - 1].side[0];
    const auto [g, j] = pairs_[id - 1].side[1];
    if (piece_of_[f] != piece_of_[g]) continue;
    const double tol = 1e-6 * std::max(1.0, (C(f, k + 1) - C(f, k)).norm());
    slits += (C(f, k) - C(g, j + 1)).norm() <= tol || (C(f, k + 1) - C(g, j)).norm() <= tol;
  }
  sheets_.tabs_dropped_slits = slits;
  if (!dropped.empty()) {
    std::string list;
    for (size_t i = 0; i < dropped.size() && i < 12; ++i) list += (i ? ", " : "") + std::to_string(dropped[i]);
    if (dropped.size() > 12) list += ", ...";
    std::string text = std::to_string(dropped.size()) + " of " + std::to_string(pairs_.size() * (opt_.tabs == TabMode::Both ? 2 : 1)) +
                       " glue tab(s) left out for lack of room (edges " + list + "); their ids are still printed on both sides";
    if (slits > 0)
      text += "; " + std::to_string(slits) + " of them close a narrow slit (both sides meet at one corner): join those edge to "
              "edge with tape on the back";
    const int others = static_cast<int>(dropped.size()) - slits;
    if (others * 10 > static_cast<int>(pairs_.size()))
      text += opt_.size_mode == SizeMode::Fit ? "; a larger size (--height MM with --oversize split) leaves room for more"
                                              : "; a larger size leaves room for more";
    sheets_.warnings.push_back(text);
  }
  return tab_of;
}

}  // namespace flowfold::layout_detail
