#include "layout/layouter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

#include "layout/geometry2d.h"
#include "layout/labels.h"

namespace flowfold::layout_detail {

namespace {

using Box = std::array<Vec2, 4>;

/// True when every corner of the box lies inside the convex polygon (either orientation), `inset` mm in.
bool box_inside(const Box& box, const std::vector<Vec2>& poly, double inset) {
  double area = 0;
  for (size_t i = 0; i < poly.size(); ++i) area += cross2(Vec2(0, 0), poly[i], poly[(i + 1) % poly.size()]);
  const double sign = area >= 0 ? 1 : -1;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    const double len = (q - p).norm();
    if (len <= 0) continue;
    for (const Vec2& c : box)
      if (sign * cross2(p, q, c) / len < inset) return false;
  }
  return true;
}

/// The text box with baseline direction u, "up" direction n, bottom edge centred at `base`.
Box text_box(const Vec2& base, const Vec2& u, const Vec2& n, double w, double h) {
  return {base - u * (w / 2), base + u * (w / 2), base + u * (w / 2) + n * h, base - u * (w / 2) + n * h};
}

/// `box` grown by `d` mm on every side.
Box grown(const Box& box, double d) {
  const Vec2 u = (box[1] - box[0]).normalized(), n = (box[3] - box[0]).normalized();
  return {box[0] - (u + n) * d, box[1] + (u - n) * d, box[2] + (u + n) * d, box[3] + (n - u) * d};
}

std::vector<Vec2> polygon(const Box& box) { return {box.begin(), box.end()}; }

/// The ink of a drawn line: a thin rectangle along it, `half` mm to each side.
std::vector<Vec2> line_ink(const Segment& s, double half) {
  const Vec2 d = s.b - s.a;
  const double len = d.norm();
  const Vec2 u = len > 0 ? Vec2(d / len) : Vec2(1, 0), n(-u.y(), u.x());
  return {s.a - u * half - n * half, s.b + u * half - n * half, s.b + u * half + n * half, s.a - u * half + n * half};
}

struct Fitted {
  LabelDraft label;
  Box box;
};

/// An edge id's box at `at` on its edge (direction u, n the side it goes to), `gap` mm off the edge: reading
/// along the edge, or across it (reading away from the edge), which on an edge shorter than the id's width
/// keeps it within the edge's own reach, out of its neighbours' way.
Box id_box(const Vec2& at, const Vec2& u, const Vec2& n, double gap, bool across, double w, double h) {
  if (!across) return text_box(at + n * gap, u, n, w, h);
  const Vec2 up(-n.y(), n.x());  // the baseline n, its left side up: the text not mirrored
  return text_box(at + n * (gap + w / 2) - up * (h / 2), n, up, w, h);
}

Fitted id_fitted(const std::string& text, const Box& box, double w, double h) {
  const Vec2 dir = (box[1] - box[0]).normalized();
  return {{text, 0.5 * (box[0] + box[2]), dir, h, w * 1.05, LabelKind::EdgeId}, box};
}

/// Fits a label of `text` into `region` (convex) clear of the boxes `avoid`: baseline along u, text up
/// along n, bottom edge on the line through `base` pushed up by `lift` × height + `lift_fixed`. Shrinks
/// from `start` down to `smallest` (never below it).
template <class Clear>
std::optional<Fitted> fit_label(const std::string& text, const Vec2& base, const Vec2& u, const Vec2& n, double start,
                                double smallest, double lift, double lift_fixed, const std::vector<Vec2>& region,
                                const Clear& clear) {
  for (double h = std::max(start, smallest);; h = std::max(h * 0.85, smallest)) {
    const double w = estimate_text_width(text, h);
    const Vec2 bottom = base + n * (lift * h + lift_fixed);
    const Box box = text_box(bottom, u, n, w, h);
    if (box_inside(box, region, 0.1) && clear(box))
      return Fitted{{text, bottom + n * (h / 2), u, h, w * 1.05, LabelKind::EdgeId}, box};
    if (h <= smallest) return std::nullopt;
  }
}

/// One side of a glued edge on its piece, waiting for its id.
struct IdSlot {
  int glued, side;
};

/// A glued edge's side as drawn (mm): from `a` to `b` along `u`, the piece on its left.
struct SideLine {
  Vec2 a, b, u;
  double len;
  Vec2 inward() const { return {-u.y(), u.x()}; }
  Vec2 outward() const { return {u.y(), -u.x()}; }
  Vec2 at(double t) const { return a + (b - a) * t; }
};

/// Where along an edge (its fraction) an id is tried: the middle first, then out to either side.
constexpr double kAlong[] = {0.5, 0.35, 0.65, 0.2, 0.8, 0.05, 0.95};
constexpr int kAlongOutside = 5;  // outside the cut, not the outermost two (the neighbours' ids go there)

/// How far inside the piece (mm off the edge) an id is tried: clear of lines, then (crowded) over them.
constexpr double kInsideGaps[] = {0.25, 0.6, 1.2, 2.0, 3.0};
constexpr double kCrowdedGaps[] = {0.25, 0.6, 1.2, 2.0, 3.0, 4.5};

/// A spot just outside the cut: `gap` mm off it (from the tab's height when there is a tab), turned by
/// `turn` radians from straight out, `t` along the edge, the id along the edge or across it.
struct OutsideSpot {
  bool across;
  double gap, turn, t;
  bool leader_over_tabs = false;  // its leader may cross the piece's tabs (never a face or an id)
};

/// Every spot outside the cut in the order tried: along the edge before across, near before far; turned
/// (40° to either side) only from 1 mm out, where a leader shows which edge the id belongs to. Then, for an
/// id that found none, the far ones: up to 8 mm out, turned up to 69°, from the edge's ends too (a leader
/// out of a notch of the piece to free paper).
const std::vector<OutsideSpot>& outside_spots() {
  static const std::vector<OutsideSpot> spots = [] {
    std::vector<OutsideSpot> v;
    for (bool across : {false, true})
      for (double gap : {0.3, 0.9, 1.8, 3.0, 4.5})
        for (double turn : {0.0, 0.7, -0.7})
          for (int i = 0; i < kAlongOutside; ++i)
            if (turn == 0 || gap >= 1) v.push_back({across, gap, turn, kAlong[i]});
    const auto tried = [](double gap, double turn, double t) { return gap <= 4.5 && std::abs(turn) < 1 && std::abs(t - 0.5) < 0.4; };
    for (bool across : {false, true})
      for (double gap : {1.8, 3.0, 4.5, 6.0, 8.0})
        for (double turn : {0.0, 0.7, -0.7, 1.2, -1.2})
          for (double t : kAlong)
            if (!tried(gap, turn, t)) v.push_back({across, gap, turn, t});
    return v;
  }();
  return spots;
}

/// Farther out, for an id with no spot near its edge clear of every line: 10 to 16 mm off (the free paper
/// past the neighbouring tabs of a notch or of a fan of slivers), turned every 5° up to 80° either way.
constexpr double kFarGaps[] = {10, 13, 16};
constexpr int kFarTurns = 16;
constexpr double kFarTurnStep = std::numbers::pi / 36;

/// What an id inside the piece keeps clear of, besides the other ids.
enum class Clearance {
  Lines,  ///< every drawn line (cuts, tab outlines, folds)
  Cuts,   ///< cut lines only: a fold's thin dashes through a number leave it readable
  None,   ///< no line: a number across a fold still reads, two numbers on each other not
};

/// The ids with no room clear of lines at the floor, by what they are printed over.
struct CrowdedIds {
  int over_folds = 0;  ///< fold lines only: clear of cuts and ids, they read
  int over_cuts = 0;   ///< cut lines (part of the number is cut off with the scrap), clear of ids
  int over_ids = 0;    ///< other ids too: not clear of anything
};

/// What every piece's ids are placed with.
struct IdContext {
  const Net& net;
  const GluedEdges& glued;
  const Topology& topo;
  const TabPlan& tabs;
  double s;        // mm per net unit
  double floor_h;  // the smallest cap height of an id (mm)
  Sheets& sheets;  // its id counters
  CrowdedIds& crowded;
};

/// Places the name and the edge ids of one piece. Ids inside the piece keep clear of its drawn lines (cuts,
/// tab outlines, folds: not the flat hinges, so an id may span the faces of a flat region) and of the labels
/// placed before them.
class PieceIds {
 public:
  PieceIds(const IdContext& ctx, int piece, Draft& draft, const PolygonGrid& faces, PolygonGrid& tabs)
      : ctx_(ctx), index_(piece), piece_(ctx.net.pieces[piece]), draft_(draft), faces_(faces), tabs_(tabs),
        lines_(grid_for(draft)), cut_lines_(grid_for(draft)), labels_(grid_for(draft)) {
    for (const Segment& seg : draft.cuts) lines_.add(line_ink(seg, 0.15)), cut_lines_.add(line_ink(seg, 0.15));
    for (const FoldLine& f : draft.folds) lines_.add(line_ink(f.line, 0.15));
  }

  /// Places the piece's name and ids; returns how many are printed over lines (no room clear of them).
  int place_all() {
    place_name();
    std::vector<IdSlot> no_tab, rest, crowded;
    for (const IdSlot& slot : slots())
      if (!on_tab(slot)) no_tab.push_back(slot);
    for (const IdSlot& slot : no_tab)
      if (!near_edge(slot)) rest.push_back(slot);
    for (const IdSlot& slot : rest)
      if (const auto fit = in_piece(slot, Clearance::Lines, kInsideGaps)) place_inside(*fit);
      else if (outside(slot, false)) ++ctx_.sheets.ids_outside;
      else crowded.push_back(slot);
    int over = 0;
    for (const IdSlot& slot : crowded) over += over_lines(slot);
    return over;
  }

 private:
  /// A grid over the piece's drawing, its cells about an edge long.
  static PolygonGrid grid_for(const Draft& d) {
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    double edge_sum = 0;
    for (const auto& t : d.faces)
      for (int k = 0; k < 3; ++k) lo = lo.cwiseMin(t[k]), hi = hi.cwiseMax(t[k]), edge_sum += (t[(k + 1) % 3] - t[k]).norm();
    const double cell = std::max(edge_sum / std::max<double>(1, 3.0 * d.faces.size()), 0.5);
    return PolygonGrid(lo - Vec2(1, 1), hi + Vec2(1, 1), cell);
  }

  Vec2 corner(int f, int k) const { return ctx_.net.corners[f][k % 3] * ctx_.s; }

  SideLine side_line(const IdSlot& slot) const {
    const GluedEdge& ge = ctx_.glued.glued[slot.glued];
    const Vec2 a = ge.base[slot.side][0] * ctx_.s, b = ge.base[slot.side][1] * ctx_.s;
    const double len = (b - a).norm();
    return {a, b, len > 0 ? Vec2((b - a) / len) : Vec2(0, 0), len};
  }

  /// The longest mesh edge of the slot's side: the face its id is put in.
  EdgeSide longest_member(const IdSlot& slot) const {
    const auto& members = ctx_.glued.glued[slot.glued].sides[slot.side];
    auto length = [&](const EdgeSide& x) { return (corner(x.face, x.k + 1) - corner(x.face, x.k)).norm(); };
    EdgeSide m = members.front();
    for (const EdgeSide& x : members)
      if (length(x) > length(m)) m = x;
    return m;
  }

  /// Each glued side on this piece, in the order its first member is met.
  std::vector<IdSlot> slots() const {
    std::vector<IdSlot> waiting;
    for (int f : piece_.faces)
      for (int k = 0; k < 3; ++k) {
        const int gi = ctx_.glued.glued_of[ctx_.topo.face_edge[f][k]];
        if (gi < 0) continue;
        for (int side = 0; side < 2; ++side)
          if (ctx_.glued.glued[gi].sides[side].front() == EdgeSide{f, k}) waiting.push_back({gi, side});
      }
    return waiting;
  }

  bool centre_on_piece(const Box& box) const {
    const Vec2 c = 0.5 * (box[0] + box[2]);
    return faces_.overlaps({c + Vec2(-0.01, -0.01), c + Vec2(0.01, -0.01), c + Vec2(0.01, 0.01), c + Vec2(-0.01, 0.01)});
  }

  /// Its centre on the piece and no line of `clearance` crossed (with none crossed, the whole box is on it).
  bool clear(const Box& box, Clearance clearance) const {
    const std::vector<Vec2> b = polygon(box);
    const PolygonGrid* ink = clearance == Clearance::Lines ? &lines_ : clearance == Clearance::Cuts ? &cut_lines_ : nullptr;
    return (!ink || !ink->overlaps(b)) && !labels_.overlaps(b) && centre_on_piece(box);
  }

  void add(const Fitted& fit) {
    draft_.labels.push_back(fit.label);
    labels_.add(polygon(fit.box));
  }

  void place_inside(const Fitted& fit) {
    add(fit);
    ++ctx_.sheets.ids_in_faces;
  }

  /// The piece's name in the face with the largest incircle.
  void place_name() {
    int best = -1;
    double best_r = 0;
    Vec2 best_c(0, 0);
    for (int f : piece_.faces) {
      const Vec2 a = corner(f, 0), b = corner(f, 1), c = corner(f, 2);
      const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm(), per = la + lb + lc;
      if (per <= 0) continue;
      const double r = std::abs(cross2(a, b, c)) / per;
      if (r > best_r) best_r = r, best = f, best_c = (a * la + b * lb + c * lc) / per;
    }
    if (best < 0) return;
    const std::string name = piece_name(index_);
    const double k = estimate_text_width(name, 1.0);
    const double h = std::min(10.0, 0.9 * best_r / std::sqrt(1 + k * k));
    draft_.labels.push_back({name, best_c, Vec2(1, 0), h, k * h * 1.05, LabelKind::Piece});
    labels_.add(polygon(text_box(best_c - Vec2(0, h / 2), Vec2(1, 0), Vec2(0, 1), k * h, h)));
  }

  /// On the tab, reading away from the edge: centred a little off the fold first; then low on the tab and
  /// off its middle (a triangle clipped to a small corner angle has its room to one side).
  bool on_tab(const IdSlot& slot) {
    const auto& tab = ctx_.tabs[slot.glued][slot.side];
    if (!tab) return false;
    const std::string text = edge_id_text(slot.glued + 1);
    const Vec2 a = tab->polygon[0], b = tab->polygon[1];
    const Vec2 u = (b - a).normalized(), n_in(-u.y(), u.x());
    std::optional<Fitted> fit;
    for (const auto& [t, lift] : {std::pair{0.5, 0.12 * tab->height}, std::pair{0.5, 0.25}, std::pair{0.4, 0.25},
                                  std::pair{0.6, 0.25}, std::pair{0.3, 0.25}, std::pair{0.7, 0.25}})
      if (!fit) fit = fit_label(text, a + (b - a) * t, -u, -n_in, std::min(3.0, 0.5 * tab->height), ctx_.floor_h, 0,
                                lift, tab->polygon, [](const Box&) { return true; });
    if (!fit) return false;
    add(*fit);  // off the piece: only the ids over lines can meet it
    ++ctx_.sheets.ids_on_tabs;
    return true;
  }

  /// In the part of a face nearest the edge (edge to incenter), where the ids of one face never meet.
  bool near_edge(const IdSlot& slot) {
    const EdgeSide m = longest_member(slot);
    const Vec2 a = corner(m.face, m.k), b = corner(m.face, m.k + 1), c = corner(m.face, m.k + 2);
    const double len = (b - a).norm();
    if (!(len > 0)) return false;
    const Vec2 u = (b - a) / len, n_in(-u.y(), u.x());
    const double la = (b - c).norm(), lb = (c - a).norm(), per = la + lb + len;
    const Vec2 incenter = (a * la + b * lb + c * len) / per;
    const auto fit = fit_label(edge_id_text(slot.glued + 1), 0.5 * (a + b), u, n_in, std::min(3.0, 0.25 * len),
                               ctx_.floor_h, 0.1, 0.2, {a, b, incenter},
                               [&](const Box& box) { return !labels_.overlaps(polygon(box)); });
    if (!fit) return false;
    place_inside(*fit);
    return true;
  }

  /// Anywhere near the edge on the piece, across flat hinges, clear of what `clearance` says: along the edge
  /// from 3 mm high down to the floor, and at the floor also across an edge shorter than its id.
  std::optional<Fitted> in_piece(const IdSlot& slot, Clearance clearance, std::span<const double> gaps) const {
    const SideLine e = side_line(slot);
    if (!(e.len > 0)) return std::nullopt;
    const std::string text = edge_id_text(slot.glued + 1);
    for (double h = std::max(std::min(3.0, 0.25 * e.len), ctx_.floor_h);; h = std::max(h * 0.85, ctx_.floor_h)) {
      const double w = estimate_text_width(text, h);
      for (bool across : {false, true}) {
        if (across && (h > ctx_.floor_h || e.len > w)) continue;
        if (const auto box = first_clear(e, across, w, h, clearance, gaps)) return id_fitted(text, *box, w, h);
      }
      if (h <= ctx_.floor_h) break;
    }
    const double w = estimate_text_width(text, ctx_.floor_h);
    if (const auto box = first_clear_turned(e, w, ctx_.floor_h, clearance, gaps)) return id_fitted(text, *box, w, ctx_.floor_h);
    return std::nullopt;
  }

  /// At the floor, turned from the edge by up to 60° (its top away from the edge): a sliver of a fan has its
  /// room along the fan's folds, not along its short outer edge.
  std::optional<Box> first_clear_turned(const SideLine& e, double w, double h, Clearance clearance,
                                        std::span<const double> gaps) const {
    for (double turn : {0.35, -0.35, 0.7, -0.7, 1.05, -1.05}) {
      const Vec2 u = e.u * std::cos(turn) + e.inward() * std::sin(turn), up(-u.y(), u.x());
      const double reach = 0.5 * (w * std::abs(std::sin(turn)) + h * std::cos(turn));  // half its extent off the edge
      for (double gap : gaps)
        for (double t : kAlong) {
          const Vec2 centre = e.at(t) + e.inward() * (gap + reach);
          const Box box = text_box(centre - up * (h / 2), u, up, w, h);
          if (clear(box, clearance)) return box;
        }
    }
    return std::nullopt;
  }

  /// The first of the spots `gaps` × kAlong inside the piece whose w × h box is clear.
  std::optional<Box> first_clear(const SideLine& e, bool across, double w, double h, Clearance clearance,
                                 std::span<const double> gaps) const {
    for (double gap : gaps)
      for (double t : kAlong) {
        const Box box = id_box(e.at(t), e.u, e.inward(), gap, across, w, h);
        if (clear(box, clearance)) return box;
      }
    return std::nullopt;
  }

  /// Just outside the cut, clear of the piece, its tabs and the ids already out there, with a leader when
  /// it stands off the cut. A side whose tab is too small for its id has it beyond the tab, its leader (if
  /// any) from the tab's height: the tab points to it and no line crosses the tab. `over_tabs`: it may lie
  /// over the piece's tabs (still clear of its faces and every id), for an id that has no other place.
  bool outside(const IdSlot& slot, bool over_tabs) {
    const SideLine e = side_line(slot);
    if (!(e.len > 0)) return false;
    const OutsideId id = outside_id(slot, e);
    for (const OutsideSpot& spot : outside_spots())
      if (place_outside(id, spot, over_tabs)) return true;
    return false;
  }

  /// Clear of the piece and its tabs (and the ids outside); `over_tabs`: of the piece and every id only.
  bool ink_free(const std::vector<Vec2>& poly, bool over_tabs) const {
    return !faces_.overlaps(poly) && (over_tabs ? !labels_.overlaps(poly) : !tabs_.overlaps(poly));
  }

  /// An id to go outside the cut of side `e`, from `start` mm out (the tab's height), `w` mm wide.
  struct OutsideId {
    SideLine e;
    double start;
    std::string text;
    double w;
  };

  OutsideId outside_id(const IdSlot& slot, const SideLine& e) const {
    const auto& tab = ctx_.tabs[slot.glued][slot.side];
    const std::string text = edge_id_text(slot.glued + 1);
    return {e, tab ? tab->height : 0.0, text, estimate_text_width(text, ctx_.floor_h)};
  }

  /// Where the leader to `spot` starts (the cut, or the tab's height) and the direction it goes out.
  static std::pair<Vec2, Vec2> leader_start(const OutsideId& id, const OutsideSpot& spot) {
    const SideLine& e = id.e;
    return {e.at(spot.t) + e.outward() * id.start, e.outward() * std::cos(spot.turn) + e.u * std::sin(spot.turn)};
  }

  /// The leader to `spot` keeps off the piece's ink (and its tabs unless it may cross them).
  bool leader_free(const OutsideId& id, const OutsideSpot& spot, bool over_tabs) const {
    const auto [from, n_off] = leader_start(id, spot);
    const Vec2 p = from + n_off * 0.05, q = from + n_off * (spot.gap - 0.25), side = Vec2(-n_off.y(), n_off.x()) * 0.1;
    return ink_free({p - side, p + side, q + side, q - side}, over_tabs || spot.leader_over_tabs);
  }

  /// The id's box at `spot`.
  Box spot_box(const OutsideId& id, const OutsideSpot& spot) const {
    const auto [from, n_off] = leader_start(id, spot);
    return id_box(from, Vec2(n_off.y(), -n_off.x()), n_off, spot.gap, spot.across, id.w, ctx_.floor_h);
  }

  /// The id at `spot` if it and its leader keep 0.25 mm off the piece's ink.
  bool place_outside(const OutsideId& id, const OutsideSpot& spot, bool over_tabs) {
    const double w = id.w;
    const auto [from, n_off] = leader_start(id, spot);
    const Box box = spot_box(id, spot);
    const std::vector<Vec2> room = polygon(grown(box, 0.25));
    if (!ink_free(room, over_tabs)) return false;
    if (spot.gap > 0.5) {
      if (!leader_free(id, spot, over_tabs)) return false;
      draft_.leaders.push_back({from, from + n_off * spot.gap});
    }
    tabs_.add(room);
    labels_.add(polygon(box));  // off the piece, as the tabs' ids
    draft_.labels.push_back(id_fitted(id.text, box, w, ctx_.floor_h).label);
    draft_.extra_ink.insert(draft_.extra_ink.end(), box.begin(), box.end());
    return true;
  }

  /// The convex hull of the piece's ink so far (faces, tabs, the ids outside): far out ids stay in it, so the
  /// piece's box in any turn, and with it the scale that fits the pieces on a page, stays as it was.
  std::vector<Vec2> ink_hull() const {
    std::vector<Vec2> pts(draft_.extra_ink);
    for (const auto& f : draft_.faces) pts.insert(pts.end(), f.begin(), f.end());
    for (const Tab& t : draft_.tabs) pts.insert(pts.end(), t.polygon.begin(), t.polygon.end());
    return convex_hull(std::move(pts));
  }

  /// The id's box at `spot`, with its 0.25 mm of room, inside the hull (its leader then is too).
  bool inside_hull(const OutsideId& id, const OutsideSpot& spot) const {
    return hull_.size() >= 3 && box_inside(grown(spot_box(id, spot), 0.25), hull_, 0);
  }

  /// Far out (kFarGaps), clear of the piece, its tabs and every id, the leader allowed across the piece's
  /// tabs: nearest first, a direction whose leader meets a face or an id given up for the longer ones too.
  bool far_out(const IdSlot& slot) {
    const SideLine e = side_line(slot);
    if (!(e.len > 0)) return false;
    if (hull_.empty()) hull_ = ink_hull();
    const OutsideId id = outside_id(slot, e);
    constexpr size_t kTs = std::size(kAlong);
    std::vector<char> blocked(kTs * (2 * kFarTurns + 1), 0);
    for (double gap : kFarGaps)
      for (int step = 0; step <= 2 * kFarTurns; ++step) {
        const double turn = (step % 2 ? 1 : -1) * ((step + 1) / 2) * kFarTurnStep;  // 0, +5°, -5°, +10°, ...
        for (size_t i = 0; i < kTs; ++i) {
          char& dead = blocked[step * kTs + i];
          if (dead || (dead = !leader_free(id, {false, gap, turn, kAlong[i], true}, false))) continue;
          for (bool across : {false, true})
            if (inside_hull(id, {across, gap, turn, kAlong[i], true}) && place_outside(id, {across, gap, turn, kAlong[i], true}, false))
              return true;
        }
      }
    return false;
  }

  /// No room at the floor clear of lines: at the floor over folds (a number over a line still reads; a smaller
  /// one does not), else far out with a long leader, else over cuts, clear of the other ids where it can be,
  /// else it waits in `unplaced_` (settle_unplaced). Returns whether it is printed over lines now.
  bool over_lines(const IdSlot& slot) {
    if (const auto fit = in_piece(slot, Clearance::Cuts, kCrowdedGaps)) {
      ++ctx_.crowded.over_folds;
      return add(*fit), true;
    }
    if (far_out(slot)) return ++ctx_.sheets.ids_outside, false;
    if (const auto fit = in_piece(slot, Clearance::None, kCrowdedGaps)) {
      ++ctx_.crowded.over_cuts;
      return add(*fit), true;
    }
    if (outside(slot, true)) {
      ++ctx_.crowded.over_cuts;
      return true;
    }
    unplaced_.push_back(slot);
    return false;
  }

 public:
  /// The ids that found no room clear of other ids, waiting for their partners' to be known.
  const std::vector<IdSlot>& unplaced() const { return unplaced_; }

  /// Each id with no room clear of other ids is left off where its partner's side shows it (clear of other
  /// ids, or already printed over them: one clash, not two), its edge number added to `one_sided`; else it is
  /// printed over the other ids. `unplaced[2 × glued + side]`: 1 that side waits, 2 it is printed over ids.
  /// Returns how many are printed over ids.
  int settle_unplaced(std::vector<char>& unplaced, std::vector<OneSidedId>& one_sided) {
    int over = 0;
    for (const IdSlot& slot : unplaced_)
      if (unplaced[2 * slot.glued + 1 - slot.side] != 1) one_sided.push_back({slot.glued + 1, index_});
      else print_over_ids(slot), ++over, unplaced[2 * slot.glued + slot.side] = 2;
    return over;
  }

 private:
  /// On the middle of its edge, whatever is there.
  void print_over_ids(const IdSlot& slot) {
    ++ctx_.crowded.over_ids;
    const EdgeSide m = longest_member(slot);
    const Vec2 a = corner(m.face, m.k), b = corner(m.face, m.k + 1);
    const Vec2 u = (b - a).normalized(), n_in(-u.y(), u.x());
    const std::string text = edge_id_text(slot.glued + 1);
    const double w = estimate_text_width(text, ctx_.floor_h);
    const Vec2 bottom = 0.5 * (a + b) + n_in * (0.25 * ctx_.floor_h + 0.15);
    draft_.labels.push_back({text, bottom + n_in * (ctx_.floor_h / 2), u, ctx_.floor_h, w * 1.05, LabelKind::EdgeId});
    labels_.add(polygon(text_box(bottom, u, n_in, w, ctx_.floor_h)));
  }

  const IdContext& ctx_;
  int index_;
  const NetPiece& piece_;
  Draft& draft_;
  const PolygonGrid& faces_;
  PolygonGrid& tabs_;
  PolygonGrid lines_, cut_lines_, labels_;
  std::vector<IdSlot> unplaced_;
  std::vector<Vec2> hull_;  // ink_hull, once the first id goes far out
};

/// The warning for ids printed over lines: how many, at what size, over what, on which pieces (the first 12).
std::string crowded_warning(const std::vector<int>& per_piece, const CrowdedIds& kinds, int total, double min_font) {
  std::string names;
  int listed = 0;
  for (size_t p = 0; p < per_piece.size(); ++p)
    if (per_piece[p] > 0 && listed++ < 12)
      names += (names.empty() ? "" : ", ") + piece_name(static_cast<int>(p)) + " (" + std::to_string(per_piece[p]) + ")";
  if (listed > 12) names += ", ...";
  return std::to_string(total) + " edge id(s) have no room at " +
         format_number(min_font, min_font == std::floor(min_font) ? 0 : 1) + " pt and are printed over other lines (" +
         std::to_string(kinds.over_folds) + " over folds only, " + std::to_string(kinds.over_cuts) + " over cuts, " +
         std::to_string(kinds.over_ids) + " over other ids), on piece(s) " + names + "; a larger size gives them room";
}

/// The warning for ids printed on one side of their edge only.
std::string one_sided_warning(const std::vector<OneSidedId>& ids) {
  std::string list;
  for (size_t i = 0; i < ids.size() && i < 12; ++i)
    list += (i ? ", " : "") + edge_id_text(ids[i].id) + " (not on " + piece_name(ids[i].piece) + ")";
  if (ids.size() > 12) list += ", ...";
  return std::to_string(ids.size()) + " edge id(s) have no room clear of other ids on one side and are printed on " +
         "the other side only (" + list + "), as each page's footer says: there the edge is the one the " +
         "partner's tab or shape fits";
}

}  // namespace

void Layouter::place_edge_labels(double s, const TabPlan& tab_of, const std::vector<PolygonGrid>& grids,
                                 std::vector<PolygonGrid>& tab_grids, std::vector<Draft>& drafts) {
  const int np = static_cast<int>(net_->pieces.size());
  sheets_.ids_on_tabs = sheets_.ids_in_faces = sheets_.ids_outside = sheets_.ids_crowded = 0;
  CrowdedIds kinds;
  const IdContext ctx{*net_, glued_, topo_, tab_of, s, cap_height_mm(opt_.min_font), sheets_, kinds};
  std::vector<int> crowded(np, 0);
  std::vector<PieceIds> pieces;
  pieces.reserve(np);
  std::vector<char> unplaced(2 * glued_.glued.size(), 0);
  for (int p = 0; p < np; ++p) {
    crowded[p] = pieces.emplace_back(ctx, p, drafts[p], grids[p], tab_grids[p]).place_all();
    for (const IdSlot& slot : pieces.back().unplaced()) unplaced[2 * slot.glued + slot.side] = 1;
  }
  sheets_.ids_one_sided.clear();
  for (int p = 0; p < np; ++p) {
    crowded[p] += pieces[p].settle_unplaced(unplaced, sheets_.ids_one_sided);
    sheets_.ids_crowded += crowded[p];
  }
  std::ranges::sort(sheets_.ids_one_sided, {}, &OneSidedId::id);
  if (sheets_.ids_crowded > 0) sheets_.warnings.push_back(crowded_warning(crowded, kinds, sheets_.ids_crowded, opt_.min_font));
  if (!sheets_.ids_one_sided.empty()) sheets_.warnings.push_back(one_sided_warning(sheets_.ids_one_sided));
}

std::string Layouter::one_sided_note(int page) const {
  std::string ids;
  for (const OneSidedId& o : sheets_.ids_one_sided)
    if (std::ranges::count(sheets_.pieces[o.piece].pages, page)) ids += (ids.empty() ? "" : ", ") + edge_id_text(o.id);
  return ids.empty() ? "" : "; edge id(s) " + ids + " printed on one piece only, no room on the other";
}

}  // namespace flowfold::layout_detail
