#include "layout/tab_placement.h"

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

/// Parts of a glued edge a narrowed tab may take (fractions along its base): where a slit or a neighbour's
/// tab leaves no room along the whole edge, the far end of a wedge or the middle usually still has some.
constexpr std::array<std::array<double, 2>, 7> kNarrowSpans = {
    {{0.15, 0.85}, {0.3, 1.0}, {0.0, 0.7}, {0.5, 1.0}, {0.0, 0.5}, {0.3, 0.7}, {0.6, 1.0}}};

}  // namespace

TabResult place_tabs(const TabInput& in, double s, const std::vector<PolygonGrid>& grids,
                     std::vector<PolygonGrid>& tab_grids) {
  const LayoutOptions& opt = in.options;
  const GluedEdges& glued = in.glued;
  // tab_of[glued edge][side] is the placed tab or nothing. Each glued edge (each side with --tabs both) gets
  // a list of candidate shapes, largest first: full height down to the smallest printable one, and narrower
  // side angles (a 45° side runs into the faces next to a corner where the net leaves less room there). The
  // edges with the fewest candidates clear of their piece choose first, so an edge with no alternative is
  // not blocked by the tab of one that had many. What is left without a tab then tries tabs on part of its
  // edge only (kNarrowSpans), between the tabs already placed.
  const double max_angle = opt.tab_angle * kPi / 180;
  const bool search = opt.tab_placement == TabPlacement::Search;
  struct Candidate {
    std::vector<Vec2> polygon;
    double height, area;
    int side;
    bool full;    // the requested height and angle (clipped only by the glued face's corners)
    bool narrow;  // on part of the edge only
  };
  // Candidates for side `side` of glued edge `gi` on the part [t0, t1] of its base.
  auto candidates_on = [&](int gi, int side, double t0, double t1, std::vector<Candidate>& out) {
    const GluedEdge& ge = glued.glued[gi];
    const EdgeSide first = ge.sides[side].front(), last = ge.sides[side].back();
    // The tab is glued under the other side's faces: at the edge's ends its sides must not leave the face
    // there, so they are clipped to that face's corner angle; inside the edge only the requested angle holds.
    const int va = in.faces[first.face][first.k], vb = in.faces[last.face][(last.k + 1) % 3];
    auto angle_in = [&](int g, int v) {
      const Triangle& tg = in.faces[g];
      for (int c = 0; c < 3; ++c)
        if (tg[c] == v) return corner_angle(in.positions[v], in.positions[tg[(c + 1) % 3]], in.positions[tg[(c + 2) % 3]]);
      return max_angle;
    };
    const double ga = t0 > 0 ? max_angle : angle_in(ge.sides[1 - side].back().face, va);
    const double gb = t1 < 1 ? max_angle : angle_in(ge.sides[1 - side].front().face, vb);
    const Vec2 A = ge.base[side][0] * s, B = ge.base[side][1] * s;
    const Vec2 a0 = A + (B - A) * t0, b0 = A + (B - A) * t1;
    const int piece = in.piece_of[first.face];
    std::vector<double> angles = {max_angle};
    for (double deg : {30.0, 15.0})
      if (search && deg * kPi / 180 < max_angle - 1e-9) angles.push_back(deg * kPi / 180);
    std::vector<double> heights = {1.0, 0.7, 0.5, 0.35, 0.25};
    if (search && opt.min_tab_width < 0.25 * opt.tab_width)
      heights.push_back(opt.min_tab_width / opt.tab_width * 1.0001);
    for (double angle : angles)
      for (double factor : heights) {
        const double ta = std::clamp(ga, 1e-3, angle), tb = std::clamp(gb, 1e-3, angle);
        std::vector<Vec2> poly = tab_polygon(a0, b0, ta, tb, factor * opt.tab_width);
        if (poly.size() < 3) continue;
        // The tab's real height (a triangle may be lower than asked): reject slivers.
        const Vec2 a = poly[0], b = poly[1];
        const double len = (b - a).norm();
        double h = 0, area = 0;
        for (size_t i = 2; i < poly.size(); ++i) h = std::max(h, std::abs(cross2(a, b, poly[i])) / len);
        for (size_t i = 0; i < poly.size(); ++i) area += cross2(Vec2(0, 0), poly[i], poly[(i + 1) % poly.size()]);
        if (h < opt.min_tab_width) continue;
        if (grids[piece].overlaps(poly)) continue;  // into its own piece: never possible
        // First fit tries both sides at one height before the next: order by height only.
        const bool narrow = t0 > 0 || t1 < 1;
        out.push_back({std::move(poly), h, search ? std::abs(area) / 2 : factor, side,
                       !narrow && factor == 1.0 && angle == max_angle, narrow});
      }
  };
  struct Job {
    int glued;
    std::vector<int> sides;
    std::vector<Candidate> candidates;
  };
  auto by_area = [](std::vector<Candidate>& c) {
    std::stable_sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) { return x.area > y.area * (1 + 1e-9); });
  };
  std::vector<Job> jobs;
  if (opt.tabs != TabMode::None) {
    for (int gi = 0; gi < static_cast<int>(glued.glued.size()); ++gi) {
      const int pref = (opt.tabs == TabMode::Alternate && (gi + 1) % 2 == 0) ? 1 : 0;
      for (int side : {pref, 1 - pref}) {
        if (opt.tabs == TabMode::Both || side == pref) jobs.push_back({gi, {}, {}});
        jobs.back().sides.push_back(side);
        candidates_on(gi, side, 0, 1, jobs.back().candidates);
      }
    }
    for (Job& job : jobs) by_area(job.candidates);
    if (search)
      std::stable_sort(jobs.begin(), jobs.end(),
                       [](const Job& x, const Job& y) { return x.candidates.size() < y.candidates.size(); });
  }
  // One placement of every job in `order`: each takes its largest candidate clear of the tabs placed before
  // it, else (searching) its largest narrowed one, computed once when first needed.
  std::vector<std::vector<Candidate>> narrow(jobs.size());
  std::vector<char> narrow_done(jobs.size(), 0);
  struct Attempt {
    TabPlan tab_of;
    std::vector<PolygonGrid> grids;
    std::vector<int> dropped;  // job indices
    int shrunk = 0, narrowed = 0;
  };
  const std::vector<PolygonGrid> empty_grids = tab_grids;
  auto attempt = [&](const std::vector<int>& order) {
    Attempt a{TabPlan(glued.glued.size()), empty_grids, {}, 0, 0};
    auto take = [&](const Job& job, const std::vector<Candidate>& candidates) {
      for (const Candidate& c : candidates) {
        const int f = glued.glued[job.glued].sides[c.side].front().face;
        PolygonGrid& tabs = a.grids[in.piece_of[f]];
        if (tabs.overlaps(c.polygon)) continue;
        tabs.add(c.polygon);
        a.shrunk += !c.full;
        a.narrowed += c.narrow;
        a.tab_of[job.glued][c.side] = PlacedTab{c.polygon, c.height};
        return true;
      }
      return false;
    };
    std::vector<int> left;
    for (int j : order)
      if (!take(jobs[j], jobs[j].candidates)) left.push_back(j);
    for (int j : left) {
      if (!narrow_done[j] && search) {
        for (const auto& [t0, t1] : kNarrowSpans)
          for (int side : jobs[j].sides) candidates_on(jobs[j].glued, side, t0, t1, narrow[j]);
        by_area(narrow[j]);
      }
      narrow_done[j] = 1;
      if (!take(jobs[j], narrow[j])) a.dropped.push_back(j);
    }
    return a;
  };
  // A job left out may have lost its room to a neighbour that had other choices: place the left-out ones
  // first and the rest after them, a few times, keeping the placement that leaves out the fewest.
  std::vector<int> order(jobs.size());
  for (size_t j = 0; j < jobs.size(); ++j) order[j] = static_cast<int>(j);
  Attempt best = attempt(order);
  for (int round = 0; round < 3 && search && !best.dropped.empty(); ++round) {
    std::vector<char> first(jobs.size(), 0);
    for (int j : best.dropped) first[j] = 1;
    std::vector<int> again = best.dropped;
    for (int j : order)
      if (!first[j]) again.push_back(j);
    Attempt next = attempt(again);
    if (next.dropped.size() >= best.dropped.size()) break;
    best = std::move(next);
    order = std::move(again);
  }
  TabResult result;
  result.plan = std::move(best.tab_of);
  tab_grids = std::move(best.grids);
  const int shrunk = best.shrunk, narrowed = best.narrowed;
  std::vector<int> dropped;
  for (int j : best.dropped) dropped.push_back(jobs[j].glued + 1);
  std::sort(dropped.begin(), dropped.end());
  result.dropped = static_cast<int>(dropped.size());
  result.shrunk = shrunk;
  result.narrowed = narrowed;
  // A slit: both sides of the cut are on one piece and meet at one corner, a narrow wedge between them (the
  // angle deficit of a nearly flat vertex). No tab fits there on either side, however small.
  int slits = 0;
  for (int id : dropped) {
    const GluedEdge& ge = glued.glued[id - 1];
    if (in.piece_of[ge.sides[0].front().face] != in.piece_of[ge.sides[1].front().face]) continue;
    const Vec2 a = ge.base[0][0] * s, b = ge.base[0][1] * s, c = ge.base[1][0] * s, d = ge.base[1][1] * s;
    const double tol = 1e-6 * std::max(1.0, (b - a).norm());
    // Side 0 runs a -> b, side 1 c -> d (the other way along the edge): the apex is where a meets d or b meets c.
    const EdgeSide first0 = ge.sides[0].front(), last0 = ge.sides[0].back();
    const EdgeSide first1 = ge.sides[1].front(), last1 = ge.sides[1].back();
    if ((a - d).norm() <= tol)
      result.slits.push_back({first0.face, last1.face, in.faces[first0.face][first0.k]});
    else if ((b - c).norm() <= tol)
      result.slits.push_back({last0.face, first1.face, in.faces[last0.face][(last0.k + 1) % 3]});
    else
      continue;
    ++slits;
  }
  result.dropped_slits = slits;
  if (!dropped.empty()) {
    std::string list;
    for (size_t i = 0; i < dropped.size() && i < 12; ++i) list += (i ? ", " : "") + std::to_string(dropped[i]);
    if (dropped.size() > 12) list += ", ...";
    const size_t wanted = glued.glued.size() * (opt.tabs == TabMode::Both ? 2 : 1);
    std::string text = std::to_string(dropped.size()) + " of " + std::to_string(wanted) +
                       " glue tab(s) left out for lack of room (edges " + list + "); their ids are still printed on both sides";
    if (slits > 0)
      text += "; " + std::to_string(slits) + " of them close a narrow slit (both sides meet at one corner): join those edge to "
              "edge with tape on the back";
    const int others = static_cast<int>(dropped.size()) - slits;
    if (others * 10 > static_cast<int>(glued.glued.size()))
      text += opt.size_mode == SizeMode::Fit ? "; a larger model size (an explicit one, pieces split to fit the page) "
                                                "leaves room for more"
                                              : "; a larger size leaves room for more";
    result.warning = text;
  }
  return result;
}

}  // namespace flowfold::layout_detail
