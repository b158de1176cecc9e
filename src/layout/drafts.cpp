#include "layout/layouter.h"

#include <algorithm>
#include <cmath>

#include "layout/geometry2d.h"
#include "layout/labels.h"

namespace flowfold::layout_detail {

namespace {

/// True when every corner of the box lies inside the convex polygon (either orientation), `inset` mm in.
bool box_inside(const std::array<Vec2, 4>& box, const std::vector<Vec2>& poly, double inset) {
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
std::array<Vec2, 4> text_box(const Vec2& base, const Vec2& u, const Vec2& n, double w, double h) {
  return {base - u * (w / 2), base + u * (w / 2), base + u * (w / 2) + n * h, base - u * (w / 2) + n * h};
}

/// Fits a label of `text` into `region` (convex): baseline along u, text up along n, bottom edge on the
/// line through `base` ... pushed up by `lift` × height. Shrinks from `start` down to `smallest`.
std::optional<LabelDraft> fit_label(const std::string& text, const Vec2& base, const Vec2& u, const Vec2& n,
                                    double start, double smallest, double lift, double lift_fixed,
                                    const std::vector<Vec2>& region, LabelKind kind) {
  for (double h = start; h >= smallest * 0.999; h *= 0.85) {
    const double w = estimate_text_width(text, h);
    const Vec2 bottom = base + n * (lift * h + lift_fixed);
    if (box_inside(text_box(bottom, u, n, w, h), region, 0.1)) {
      return LabelDraft{text, bottom + n * (h / 2), u, h, w * 1.05, kind};
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<Draft> Layouter::build_drafts(double scale_mm) {
  const double s = scale_mm / net_->scale;  // mm per net unit
  const int np = static_cast<int>(net_->pieces.size());
  auto C = [&](int f, int k) -> Vec2 { return net_->corners[f][k % 3] * s; };

  const auto tab_of = place_tabs(s);

  // Per face: the piece label's circle, which edge labels must stay clear of.
  std::vector<Draft> drafts(np);
  std::vector<double> label_limit(net_->num_faces(), INFINITY);
  for (int p = 0; p < np; ++p) {
    const NetPiece& piece = net_->pieces[p];
    Draft& d = drafts[p];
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
      d.labels.push_back({name, best_c + Vec2(0, 0), Vec2(1, 0), h, k * h * 1.05, LabelKind::Piece});
      label_limit[best] = 0.5 * best_r;
    }
  }

  for (int p = 0; p < np; ++p) {
    Draft& d = drafts[p];
    for (int f : net_->pieces[p].faces) {
      d.faces.push_back({C(f, 0), C(f, 1), C(f, 2)});
      d.face_mesh.push_back(f);
      const Vec2 a3 = C(f, 0), b3 = C(f, 1), c3 = C(f, 2);
      const double la = (b3 - c3).norm(), lb = (c3 - a3).norm(), lc = (a3 - b3).norm(), per = la + lb + lc;
      const Vec2 incenter = per > 0 ? Vec2((a3 * la + b3 * lb + c3 * lc) / per) : a3;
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
            const int id = edge_id_[e];
            const CutPair& pair = pairs_[id - 1];
            const int side = (pair.side[0][0] == f && pair.side[0][1] == k) ? 0 : 1;
            const std::string text = edge_id_text(id);
            const double len = (b - a).norm();
            if (len <= 0) break;
            const Vec2 u = (b - a) / len, n_in(-u.y(), u.x());
            const Vec2 mid = 0.5 * (a + b);
            if (const auto& tab = tab_of[id - 1][side]) {
              const auto& poly = tab->polygon;
              d.folds.push_back({{a, b}, FoldKind::Tab, 0});
              for (size_t i = 1; i < poly.size(); ++i) d.cuts.push_back({poly[i], poly[(i + 1) % poly.size()]});
              d.tabs.push_back({poly, id, f, k, pair.side[1 - side][0]});
              // On the tab, reading away from the edge.
              auto label = fit_label(text, mid, -u, -n_in, std::min(3.0, 0.5 * tab->height), 0.4, 0, 0.12 * tab->height,
                                     poly, LabelKind::EdgeId);
              if (!label) label = LabelDraft{text, mid - n_in * (0.5 * tab->height), -u, 0.4, 0, LabelKind::EdgeId};
              d.labels.push_back(*label);
            } else {
              d.cuts.push_back({a, b});
              // Inside the face, in the part of it nearest this edge (edge to incenter), so the labels of
              // one face never meet and never cross a line.
              const double start = std::min({3.0, 0.25 * len, (label_limit[f] - 0.15) / 1.25});
              std::vector<Vec2> region = {a, b, incenter};
              auto label = fit_label(text, mid, u, n_in, start, 0.4, 0.25, 0.15, region, LabelKind::EdgeId);
              if (!label) {
                const double h = std::max(0.2, std::min(start, 0.4));
                label = LabelDraft{text, mid + n_in * (0.6 * h), u, h, 0, LabelKind::EdgeId};
              }
              d.labels.push_back(*label);
            }
            break;
          }
        }
      }
    }
  }
  return drafts;
}

}  // namespace flowfold::layout_detail
