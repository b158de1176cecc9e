#include "layout/layouter.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

void Layouter::place_edge_labels(double s, const TabPlan& tab_of, const std::vector<PolygonGrid>& grids,
                                 std::vector<PolygonGrid>& tab_grids, std::vector<Draft>& drafts) {
  auto C = [&](int f, int k) -> Vec2 { return net_->corners[f][k % 3] * s; };
  const double floor_h = cap_height_mm(opt_.min_font);
  const int np = static_cast<int>(net_->pieces.size());
  sheets_.ids_on_tabs = sheets_.ids_in_faces = sheets_.ids_outside = sheets_.ids_crowded = 0;
  std::vector<int> crowded(np, 0);

  for (int p = 0; p < np; ++p) {
    const NetPiece& piece = net_->pieces[p];
    Draft& d = drafts[p];
    // Ids inside the piece keep clear of its drawn lines (cuts, tab outlines, folds: not the flat hinges, so
    // an id may span the faces of a flat region) and of the labels placed before them.
    Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    double edge_sum = 0;
    for (const auto& t : d.faces)
      for (int k = 0; k < 3; ++k) lo = lo.cwiseMin(t[k]), hi = hi.cwiseMax(t[k]), edge_sum += (t[(k + 1) % 3] - t[k]).norm();
    const double cell = std::max(edge_sum / std::max<double>(1, 3.0 * d.faces.size()), 0.5);
    lo -= Vec2(1, 1), hi += Vec2(1, 1);
    PolygonGrid lines(lo, hi, cell), cut_lines(lo, hi, cell), labels(lo, hi, cell);
    for (const Segment& seg : d.cuts) lines.add(line_ink(seg, 0.15)), cut_lines.add(line_ink(seg, 0.15));
    for (const FoldLine& f : d.folds) lines.add(line_ink(f.line, 0.15));
    auto centre_on_piece = [&](const Box& box) {
      const Vec2 c = 0.5 * (box[0] + box[2]);
      return grids[p].overlaps({c + Vec2(-0.01, -0.01), c + Vec2(0.01, -0.01), c + Vec2(0.01, 0.01), c + Vec2(-0.01, 0.01)});
    };
    // Its centre on the piece: with no line crossed, the whole box is.
    auto clear_inside = [&](const Box& box) {
      const std::vector<Vec2> b = polygon(box);
      return !lines.overlaps(b) && !labels.overlaps(b) && centre_on_piece(box);
    };
    // Over folds but clear of cuts and ids: a fold's thin dashes through a number leave it readable, and it
    // stays whole on the piece (a cut through it leaves part of it on the scrap).
    auto clear_of_cuts = [&](const Box& box) {
      const std::vector<Vec2> b = polygon(box);
      return !cut_lines.overlaps(b) && !labels.overlaps(b) && centre_on_piece(box);
    };
    // Over lines but clear of every other id: a number across a fold still reads, two numbers on each other not.
    auto clear_of_labels = [&](const Box& box) { return !labels.overlaps(polygon(box)) && centre_on_piece(box); };
    // Piece label in the face with the largest incircle.
    int best = -1;
    double best_r = 0;
    Vec2 best_c(0, 0);
    for (int f : piece.faces) {
      const Vec2 a = C(f, 0), b = C(f, 1), c = C(f, 2);
      const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm(), per = la + lb + lc;
      if (per <= 0) continue;
      const double r = std::abs(cross2(a, b, c)) / per;
      if (r > best_r) best_r = r, best = f, best_c = (a * la + b * lb + c * lc) / per;
    }
    if (best >= 0) {
      const std::string name = piece_name(p);
      const double k = estimate_text_width(name, 1.0);
      const double h = std::min(10.0, 0.9 * best_r / std::sqrt(1 + k * k));
      d.labels.push_back({name, best_c, Vec2(1, 0), h, k * h * 1.05, LabelKind::Piece});
      labels.add(polygon(text_box(best_c - Vec2(0, h / 2), Vec2(1, 0), Vec2(0, 1), k * h, h)));
    }

    // Each glued side on this piece, in the order its first member is met.
    std::vector<IdSlot> waiting;
    for (int f : piece.faces)
      for (int k = 0; k < 3; ++k) {
        const int gi = glued_.glued_of[topo_.face_edge[f][k]];
        if (gi < 0) continue;
        for (int side = 0; side < 2; ++side)
          if (glued_.glued[gi].sides[side].front() == EdgeSide{f, k}) waiting.push_back({gi, side});
      }

    // On the tab, reading away from the edge.
    std::vector<IdSlot> no_tab;
    for (const IdSlot& slot : waiting) {
      const auto& tab = tab_of[slot.glued][slot.side];
      const std::string text = edge_id_text(slot.glued + 1);
      if (tab) {
        const Vec2 a = tab->polygon[0], b = tab->polygon[1];
        const Vec2 u = (b - a).normalized(), n_in(-u.y(), u.x());
        // Centred a little off the fold first; then low on the tab and off its middle (a triangle clipped to a
        // small corner angle has its room to one side).
        std::optional<Fitted> fit;
        for (const auto& [t, lift] : {std::pair{0.5, 0.12 * tab->height}, std::pair{0.5, 0.25}, std::pair{0.4, 0.25},
                                      std::pair{0.6, 0.25}, std::pair{0.3, 0.25}, std::pair{0.7, 0.25}})
          if (!fit) fit = fit_label(text, a + (b - a) * t, -u, -n_in, std::min(3.0, 0.5 * tab->height), floor_h, 0, lift,
                                    tab->polygon, [](const Box&) { return true; });
        if (fit) {
          d.labels.push_back(fit->label);
          labels.add(polygon(fit->box));  // off the piece: only the ids over lines below can meet it
          ++sheets_.ids_on_tabs;
          continue;
        }
      }
      no_tab.push_back(slot);
    }

    // Inside the piece along the edge:
    auto longest_member = [&](const IdSlot& slot) {
      const auto& members = glued_.glued[slot.glued].sides[slot.side];
      EdgeSide m = members.front();
      for (const EdgeSide& x : members)
        if ((C(x.face, x.k + 1) - C(x.face, x.k)).norm() > (C(m.face, m.k + 1) - C(m.face, m.k)).norm()) m = x;
      return m;
    };
    auto place_inside = [&](const Fitted& fit) {
      drafts[p].labels.push_back(fit.label);
      labels.add(polygon(fit.box));
      ++sheets_.ids_in_faces;
      return true;
    };
    // First in the part of a face nearest the edge (edge to incenter), where the ids of one face never meet.
    auto fit_near_edge = [&](const IdSlot& slot) -> bool {
      const std::string text = edge_id_text(slot.glued + 1);
      const EdgeSide m = longest_member(slot);
      const Vec2 a = C(m.face, m.k), b = C(m.face, m.k + 1), c = C(m.face, m.k + 2);
      const double len = (b - a).norm();
      if (!(len > 0)) return false;
      const Vec2 u = (b - a) / len, n_in(-u.y(), u.x());
      const double la = (b - c).norm(), lb = (c - a).norm(), per = la + lb + len;
      const Vec2 incenter = (a * la + b * lb + c * len) / per;
      const auto fit = fit_label(text, 0.5 * (a + b), u, n_in, std::min(3.0, 0.25 * len), floor_h, 0.1, 0.2,
                                 {a, b, incenter}, [&](const Box& box) { return !labels.overlaps(polygon(box)); });
      return fit && place_inside(*fit);
    };
    // Then anywhere near the edge on the piece, across flat hinges, where `clear` says.
    auto fit_in_piece = [&](const IdSlot& slot, const auto& clear,
                            std::initializer_list<double> gaps) -> std::optional<Fitted> {
      const std::string text = edge_id_text(slot.glued + 1);
      const GluedEdge& ge = glued_.glued[slot.glued];
      const Vec2 A = ge.base[slot.side][0] * s, B = ge.base[slot.side][1] * s;
      const double len = (B - A).norm();
      if (!(len > 0)) return std::nullopt;
      const Vec2 u = (B - A) / len, n_in(-u.y(), u.x());
      for (double h = std::max(std::min(3.0, 0.25 * len), floor_h);; h = std::max(h * 0.85, floor_h)) {
        const double w = estimate_text_width(text, h);
        // Along the edge first; at the floor also across it, for an edge shorter than its id.
        for (bool across : {false, true}) {
          if (across && (h > floor_h || len > w)) continue;
          for (double gap : gaps)
            for (double t : {0.5, 0.35, 0.65, 0.2, 0.8, 0.05, 0.95}) {
              const Box box = id_box(A + (B - A) * t, u, n_in, gap, across, w, h);
              if (clear(box)) return id_fitted(text, box, w, h);
            }
        }
        if (h <= floor_h) return std::nullopt;
      }
    };
    // Just outside the cut, clear of the piece, its tabs and the ids already out there, with a leader when
    // it stands off the cut; along the edge, else across it (reading away from it). A side whose tab is too
    // small for its id has it beyond the tab, its leader (if any) from the tab's height: the tab points to
    // it and no line crosses the tab.
    auto fit_outside = [&](const IdSlot& slot) -> bool {
      const GluedEdge& ge = glued_.glued[slot.glued];
      const Vec2 A = ge.base[slot.side][0] * s, B = ge.base[slot.side][1] * s;
      const double len = (B - A).norm();
      if (!(len > 0)) return false;
      const Vec2 u = (B - A) / len, n_out(u.y(), -u.x());
      const std::string text = edge_id_text(slot.glued + 1);
      const double w = estimate_text_width(text, floor_h);
      const auto& tab = tab_of[slot.glued][slot.side];
      const double start = tab ? tab->height : 0.0;
      for (bool across : {false, true})
        for (double gap : {0.3, 0.9, 1.8, 3.0, 4.5})
          for (double turn : {0.0, 0.7, -0.7})
          for (double t : {0.5, 0.35, 0.65, 0.2, 0.8}) {
            if (turn != 0 && gap < 1) continue;
            const Vec2 at = A + (B - A) * t;
            const Vec2 n_off = n_out * std::cos(turn) + u * std::sin(turn), u_off(-n_off.y(), n_off.x());
            const Box box = id_box(at + n_out * start, -u_off, n_off, gap, across, w, floor_h);
            const Box clear = grown(box, 0.25);
            const std::vector<Vec2> poly(clear.begin(), clear.end());
            if (grids[p].overlaps(poly) || tab_grids[p].overlaps(poly)) continue;
            const Vec2 foot = at + n_out * start + n_off * gap;
            if (gap > 0.5) {
              const Vec2 from = at + n_out * start + n_off * 0.05, to = foot - n_off * 0.25;
              const Vec2 side = u_off * 0.1;
              const std::vector<Vec2> line = {from - side, from + side, to + side, to - side};
              if (grids[p].overlaps(line) || tab_grids[p].overlaps(line)) continue;
              drafts[p].leaders.push_back({at + n_out * start, foot});
            }
            tab_grids[p].add(poly);
            labels.add(polygon(box));  // off the piece, as the tabs' ids
            drafts[p].labels.push_back(id_fitted(text, box, w, floor_h).label);
            drafts[p].extra_ink.insert(drafts[p].extra_ink.end(), box.begin(), box.end());
            ++sheets_.ids_outside;
            return true;
          }
      return false;
    };
    std::vector<IdSlot> rest, last;
    for (const IdSlot& slot : no_tab)
      if (!fit_near_edge(slot)) rest.push_back(slot);
    for (const IdSlot& slot : rest)
      if (const auto fit = fit_in_piece(slot, clear_inside, {0.25, 0.6, 1.2, 2.0, 3.0})) place_inside(*fit);
      else if (!fit_outside(slot)) last.push_back(slot);
    // No room at the floor clear of lines: at the floor over them (a number over a line still reads; a smaller
    // one does not), clear of the other ids where it can be, and reported.
    for (const IdSlot& slot : last) {
      ++crowded[p];
      ++sheets_.ids_crowded;
      auto fit = fit_in_piece(slot, clear_of_cuts, {0.25, 0.6, 1.2, 2.0, 3.0, 4.5});
      if (!fit) fit = fit_in_piece(slot, clear_of_labels, {0.25, 0.6, 1.2, 2.0, 3.0, 4.5});
      if (fit) {
        drafts[p].labels.push_back(fit->label);
        labels.add(polygon(fit->box));
        continue;
      }
      const EdgeSide m = longest_member(slot);
      const Vec2 a = C(m.face, m.k), b = C(m.face, m.k + 1);
      const Vec2 u = (b - a).normalized(), n_in(-u.y(), u.x());
      const std::string text = edge_id_text(slot.glued + 1);
      const double w = estimate_text_width(text, floor_h);
      const Vec2 bottom = 0.5 * (a + b) + n_in * (0.25 * floor_h + 0.15);
      drafts[p].labels.push_back({text, bottom + n_in * (floor_h / 2), u, floor_h, w * 1.05, LabelKind::EdgeId});
      labels.add(polygon(text_box(bottom, u, n_in, w, floor_h)));
    }
  }
  if (sheets_.ids_crowded > 0) {
    std::string names;
    int listed = 0;
    for (int p = 0; p < np; ++p)
      if (crowded[p] > 0 && listed++ < 12) names += (names.empty() ? "" : ", ") + piece_name(p) + " (" + std::to_string(crowded[p]) + ")";
    if (listed > 12) names += ", ...";
    sheets_.warnings.push_back(std::to_string(sheets_.ids_crowded) + " edge id(s) have no room at " +
                               format_number(opt_.min_font, opt_.min_font == std::floor(opt_.min_font) ? 0 : 1) + " pt and are printed over other lines, on piece(s) " + names +
                               "; a larger size gives them room");
  }
}

}  // namespace flowfold::layout_detail
