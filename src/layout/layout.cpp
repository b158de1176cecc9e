#include "layout/layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "layout/folds.h"
#include "layout/geometry2d.h"
#include "layout/labels.h"
#include "layout/split.h"
#include "layout/tabs.h"
#include "mesh/topology.h"

namespace flowfold {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinMargin = 6.35;   // the printable limit of common printers (1/4 inch)
constexpr double kFooter = 6;         // band at the bottom of the printable area for page numbers
constexpr double kBandGap = 3;        // between the title block and the pieces on page 1

/// A label while the piece is still in the net's frame (y up): `dir` is the baseline direction.
struct LabelDraft {
  std::string text;
  Vec2 center, dir;
  double height, max_width;
  LabelKind kind;
};

/// One piece in the net's frame, in mm, y up.
struct Draft {
  std::vector<Segment> cuts;
  std::vector<FoldLine> folds;
  std::vector<Tab> tabs;
  std::vector<std::array<Vec2, 3>> faces;
  std::vector<int> face_mesh;  // mesh face of each entry of faces
  std::vector<LabelDraft> labels;
};

/// One piece on its own sheet frame: y down, bounding box [0, w] × [0, h].
struct Local {
  std::vector<Segment> cuts;
  std::vector<FoldLine> folds;
  std::vector<Tab> tabs;
  std::vector<std::array<Vec2, 3>> faces;
  std::vector<int> face_mesh;  // mesh face of each entry of faces
  std::vector<Label> labels;
  double w = 0, h = 0;
};

/// The factor by which `l` must shrink to fit `area` turned the better way (>= 1: it fits).
double fit_ratio(const Rect& area, const Local& l) {
  auto ratio = [&](double w, double h) {
    return std::min(w > 0 ? area.width() / w : INFINITY, h > 0 ? area.height() / h : INFINITY);
  };
  return std::max(ratio(l.w, l.h), ratio(l.h, l.w));
}

struct CutPair {
  int id = 0;
  std::array<std::array<int, 2>, 2> side{};  ///< (face, k) of each side; side 0 is met first
};

struct PlacedTab {
  std::vector<Vec2> polygon;
  double height;
};

std::string format_number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Significant figures that a person can read off: 12.3, 0.482, 153.
std::string format_size(double v) {
  const double a = std::abs(v);
  return format_number(v, a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3);
}

double corner_angle(const Vec3& v, const Vec3& p, const Vec3& q) {
  const Vec3 a = p - v, b = q - v;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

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

class Layouter {
 public:
  Layouter(const Mesh& mesh, const Net& net, const LayoutOptions& opt) : mesh_(mesh), input_(net), net_(&net), opt_(opt) {}
  Sheets run();

 private:
  void validate() const;
  void setup_pages();
  void prepare_net();
  void number_cut_pairs();
  double requested_scale() const;
  std::vector<Local> build_locals(double& scale);
  double fit_scale() const;
  std::vector<Draft> build_drafts(double scale_mm);
  Local orient(const Draft& d) const;
  void title_block(Page& page, double scale_mm, int num_pieces) const;
  void place_pieces(const std::vector<Local>& locals);
  void pack(const std::vector<Local>& locals, Packing packing);
  void add_piece_to_page(Page& page, const Local& local, int piece, const Vec2& origin, bool rotated) const;
  void tile_piece(const Local& local, int piece);
  Page new_page() const;

  const Mesh& mesh_;
  const Net& input_;
  const Net* net_;       // the input, or its split when `--oversize split` cut pieces apart
  SplitResult split_;
  const LayoutOptions& opt_;
  Sheets sheets_;
  std::vector<Vec3> positions_;
  Topology topo_;
  NetEdges edges_;
  std::vector<int> piece_of_;
  std::vector<int> edge_id_;  // per mesh edge: cut pair id, 0 for none
  std::vector<CutPair> pairs_;
  double page_w_ = 0, page_h_ = 0;
  Rect printable_, area_first_, area_other_;
  double title_h_ = 0;
  struct Tile { int piece, i, j, nx, ny; };
  std::vector<std::optional<Tile>> page_tile_;
};

void Layouter::validate() const {
  if (!(opt_.margin >= kMinMargin - 1e-9))
    throw UsageError("--margin must be at least " + format_number(kMinMargin, 2) + " mm (printers cannot print closer "
                     "to the edge), got " + format_number(opt_.margin, 2));
  if (!(opt_.tab_width > 0 && opt_.tab_width <= 50)) throw UsageError("--tab-width must be in (0, 50] mm");
  if (!(opt_.tab_angle >= 5 && opt_.tab_angle <= 90)) throw UsageError("--tab-angle must be in [5, 90] degrees");
  if (!(opt_.flat_angle >= 0 && opt_.flat_angle < 180)) throw UsageError("--flat-angle must be in [0, 180) degrees");
  if (!(opt_.piece_gap >= 0 && opt_.piece_gap <= 50)) throw UsageError("piece gap must be in [0, 50] mm");
  if (!(opt_.tile_overlap >= 0 && opt_.tile_overlap <= 50)) throw UsageError("tile overlap must be in [0, 50] mm");
  if (opt_.size_mode != SizeMode::Fit && !(opt_.size > 0 && std::isfinite(opt_.size) && opt_.size < 1e9))
    throw UsageError("the model size or scale must be a positive number");
  const int nf = mesh_.num_faces();
  if (net_->num_faces() != nf || static_cast<int>(net_->corners.size()) != nf)
    throw TopologyError(mesh_.source_path, "the net does not match the mesh (face counts differ)");
  if (nf == 0) throw TopologyError(mesh_.source_path, "nothing to lay out: the net has no faces");
  if (!net_->positions.empty() && net_->positions.size() != mesh_.positions.size())
    throw TopologyError(mesh_.source_path, "the net does not match the mesh (vertex counts differ)");
  if (!(net_->scale > 0 && std::isfinite(net_->scale))) throw TopologyError(mesh_.source_path, "the net has no scale");
  for (const auto& c : net_->corners)
    for (const Vec2& p : c)
      if (!p.allFinite()) throw TopologyError(mesh_.source_path, "the net has a non-finite corner");
}

void Layouter::setup_pages() {
  page_w_ = opt_.landscape ? opt_.paper.height : opt_.paper.width;
  page_h_ = opt_.landscape ? opt_.paper.width : opt_.paper.height;
  const double m = opt_.margin;
  if (page_w_ - 2 * m < 40 || page_h_ - 2 * m - kFooter < 40)
    throw UsageError("--margin " + format_number(m, 1) + " mm leaves no room on a " + format_number(page_w_, 1) + " × " +
                     format_number(page_h_, 1) + " mm page");
  printable_ = {m, m, page_w_ - m, page_h_ - m};
  // The title block: two text rows, then the scale bar and the legend, wrapped to the printable width.
  const double width = printable_.width();
  double legend = 0;  // the legend items' widths as title_block sets them
  for (const char* text : {"cut", "mountain", "valley", "tab fold"})
    legend += 16 + estimate_text_width(text, 2.2);
  const int legend_rows = width >= 70 + legend ? 1 : width >= 70 + legend / 2 ? 2 : 4;
  title_h_ = 13 + 6 * legend_rows + 1;
  area_other_ = {m, m, page_w_ - m, page_h_ - m - kFooter};
  area_first_ = {m, m + title_h_ + kBandGap, page_w_ - m, page_h_ - m - kFooter};
}

void Layouter::number_cut_pairs() {
  pairs_.clear();
  edge_id_.assign(topo_.edges.size(), 0);
  for (const NetPiece& piece : net_->pieces)
    for (int f : piece.faces)
      for (int k = 0; k < 3; ++k) {
        const int e = topo_.face_edge[f][k];
        if (edges_.role[e] != EdgeRole::CutPair || edge_id_[e] != 0) continue;
        CutPair pair;
        pair.id = static_cast<int>(pairs_.size()) + 1;
        pair.side[0] = {f, k};
        const auto& sides = topo_.edges[e].sides;
        pair.side[1] = (sides[0][0] == f && sides[0][1] == k) ? sides[1] : sides[0];
        edge_id_[e] = pair.id;
        pairs_.push_back(pair);
      }
  sheets_.cut_pairs = static_cast<int>(pairs_.size());
}

double Layouter::fit_scale() const {
  const double inv = 1.0 / net_->scale;  // net units → model units
  const double pad = opt_.tabs == TabMode::None ? 0.5 : opt_.tab_width + 0.5;
  const double aw = area_first_.width() - 2 * pad, ah = area_first_.height() - 2 * pad;
  if (aw <= 1 || ah <= 1) throw UsageError("--tab-width " + format_number(opt_.tab_width, 1) + " mm leaves no room on the page");
  double scale = INFINITY;
  for (const NetPiece& piece : net_->pieces) {
    std::vector<Vec2> pts;
    for (int f : piece.faces)
      for (const Vec2& c : net_->corners[f]) pts.push_back(c * inv);
    const OrientedBox box = min_area_box(pts);
    if (box.width <= 0 && box.height <= 0) continue;
    auto fit = [](double avail, double len) { return len > 0 ? avail / len : INFINITY; };
    const double a = std::min(fit(aw, box.width), fit(ah, box.height));
    const double b = std::min(fit(aw, box.height), fit(ah, box.width));
    scale = std::min(scale, std::max(a, b));
  }
  if (!std::isfinite(scale) || scale <= 0) throw TopologyError(mesh_.source_path, "the net has no extent");
  return scale;
}

std::vector<Draft> Layouter::build_drafts(double scale_mm) {
  const double s = scale_mm / net_->scale;  // mm per net unit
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

Local Layouter::orient(const Draft& d) const {
  std::vector<Vec2> pts;
  for (const auto& t : d.faces) pts.insert(pts.end(), t.begin(), t.end());
  for (const auto& t : d.tabs) pts.insert(pts.end(), t.polygon.begin(), t.polygon.end());
  const OrientedBox box = min_area_box(pts);
  const Vec2 u = box.axis, n(-u.y(), u.x());
  // Rotate the box onto the axes and flip y: the page is y down, the net y up, so this keeps the net's
  // handedness as seen by the reader (outside printed up).
  auto map = [&](const Vec2& p) {
    const Vec2 q = p - box.center;
    return Vec2(u.dot(q) + box.width / 2, box.height / 2 - n.dot(q));
  };
  auto map_dir = [&](const Vec2& v) { return Vec2(u.dot(v), -n.dot(v)); };
  Local out;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const Vec2& p : pts) lo = lo.cwiseMin(map(p)), hi = hi.cwiseMax(map(p));
  if (pts.empty()) lo = hi = Vec2(0, 0);
  auto place = [&](const Vec2& p) { return Vec2(map(p) - lo); };
  for (const auto& s : d.cuts) out.cuts.push_back({place(s.a), place(s.b)});
  for (const auto& f : d.folds) out.folds.push_back({{place(f.line.a), place(f.line.b)}, f.kind, f.angle_deg});
  for (const auto& t : d.tabs) {
    Tab tab = t;
    tab.polygon.clear();
    for (const Vec2& p : t.polygon) tab.polygon.push_back(place(p));
    out.tabs.push_back(std::move(tab));
  }
  for (const auto& t : d.faces) out.faces.push_back({place(t[0]), place(t[1]), place(t[2])});
  out.face_mesh = d.face_mesh;
  for (const auto& l : d.labels) {
    const Vec2 dir = map_dir(l.dir);
    out.labels.push_back({l.text, place(l.center), std::atan2(dir.y(), dir.x()), l.height, l.max_width, l.kind});
  }
  out.w = hi.x() - lo.x();
  out.h = hi.y() - lo.y();
  return out;
}

Page Layouter::new_page() const {
  Page page;
  page.width = page_w_;
  page.height = page_h_;
  page.printable = printable_;
  page.content = printable_;
  return page;
}

void Layouter::add_piece_to_page(Page& page, const Local& local, int piece, const Vec2& origin, bool rotated) const {
  // A quarter turn keeps handedness: (x, y) → (h − y, x).
  auto tr = [&](const Vec2& p) { return rotated ? Vec2(origin + Vec2(local.h - p.y(), p.x())) : Vec2(origin + p); };
  for (const auto& s : local.cuts) page.cuts.push_back({tr(s.a), tr(s.b)});
  for (const auto& f : local.folds) page.folds.push_back({{tr(f.line.a), tr(f.line.b)}, f.kind, f.angle_deg});
  for (const auto& t : local.tabs) {
    Tab tab = t;
    tab.polygon.clear();
    for (const Vec2& p : t.polygon) tab.polygon.push_back(tr(p));
    page.tabs.push_back(std::move(tab));
  }
  for (size_t k = 0; k < local.faces.size(); ++k) {
    const auto& t = local.faces[k];
    page.faces.push_back({tr(t[0]), tr(t[1]), tr(t[2])});
    page.face_piece.push_back(piece);
    page.face_mesh.push_back(local.face_mesh[k]);
  }
  for (Label l : local.labels) {
    l.center = tr(l.center);
    if (rotated) l.angle_rad += kPi / 2;
    // Readable on the page: piece names upright (they sit in a circle, any angle fits), edge ids never
    // upside down (turning a box about its centre by 180° covers the same box).
    if (l.kind == LabelKind::Piece) l.angle_rad = 0;
    l.angle_rad = std::remainder(l.angle_rad, 2 * kPi);
    if (l.angle_rad > kPi / 2 + 1e-9) l.angle_rad -= kPi;
    if (l.angle_rad < -kPi / 2 - 1e-9) l.angle_rad += kPi;
    page.labels.push_back(std::move(l));
  }
}

void Layouter::place_pieces(const std::vector<Local>& locals) {
  if (opt_.packing != Packing::Fewest) return pack(locals, opt_.packing);
  // Both packings (milliseconds each), keeping the one with fewer pages; skyline on a tie.
  const Sheets before = sheets_;
  const auto tiles_before = page_tile_;
  pack(locals, Packing::Skyline);
  Sheets sky = std::move(sheets_);
  auto sky_tiles = std::move(page_tile_);
  sheets_ = before;
  page_tile_ = tiles_before;
  pack(locals, Packing::Shelf);
  if (sky.pages.size() <= sheets_.pages.size()) {
    sheets_ = std::move(sky);
    page_tile_ = std::move(sky_tiles);
  }
}

void Layouter::pack(const std::vector<Local>& locals, Packing packing) {
  struct Shelf { double y, height, x_next; };
  // Skyline: from left to right, where the filled part of the page ends (y down: the lowest filled y).
  struct Span { double x0, x1, y; };
  struct Bin {
    Rect area;
    double y_next;
    std::vector<Shelf> shelves;
    std::vector<Span> skyline;
  };
  std::vector<Bin> bins;
  const double gap = opt_.piece_gap;
  const bool page_tall = area_other_.height() >= area_other_.width();
  const bool skyline = packing == Packing::Skyline;
  auto fits_empty = [&](const Rect& area, double w, double h) {
    return w <= area.width() + 1e-9 && h <= area.height() + 1e-9;
  };
  auto make_bin = [&](const Rect& area) { return Bin{area, area.y0, {}, {{area.x0, area.x1 + gap, area.y0}}}; };
  // Skyline: the top-most position (then left-most) for a w × h box, at the left end of some span; the
  // box takes w + gap of the skyline so the next piece keeps its distance.
  auto skyline_spot = [&](const Bin& bin, double w, double h) -> std::optional<Vec2> {
    std::optional<Vec2> best;
    for (size_t i = 0; i < bin.skyline.size(); ++i) {
      const double x = bin.skyline[i].x0;
      if (x + w > bin.area.x1 + 1e-9) break;
      double y = bin.area.y0;
      for (const Span& sp : bin.skyline)
        if (sp.x1 > x + 1e-9 && sp.x0 < x + w - 1e-9) y = std::max(y, sp.y);
      if (y + h > bin.area.y1 + 1e-9) continue;
      if (!best || y < best->y() - 1e-9) best = Vec2(x, y);  // lowest bottom edge = lowest top (same h)
    }
    return best;
  };
  auto skyline_take = [&](Bin& bin, const Vec2& at, double w, double h) {
    const double x0 = at.x(), x1 = at.x() + w + gap;
    std::vector<Span> out;
    for (const Span& sp : bin.skyline) {
      if (sp.x1 <= x0 + 1e-12 || sp.x0 >= x1 - 1e-12) {
        out.push_back(sp);
        continue;
      }
      if (sp.x0 < x0 - 1e-9) out.push_back({sp.x0, x0, sp.y});  // no zero-width spans
      if (sp.x1 > x1 + 1e-9) out.push_back({x1, sp.x1, sp.y});
    }
    out.push_back({x0, x1, at.y() + h + gap});
    std::sort(out.begin(), out.end(), [](const Span& a, const Span& b) { return a.x0 < b.x0; });
    bin.skyline.clear();
    for (const Span& sp : out)  // merge neighbours at one height
      if (!bin.skyline.empty() && std::abs(bin.skyline.back().y - sp.y) < 1e-12) bin.skyline.back().x1 = sp.x1;
      else bin.skyline.push_back(sp);
  };
  // Try to place a w × h box in bin b; on success returns its top-left corner.
  auto try_bin = [&](Bin& bin, double w, double h) -> std::optional<Vec2> {
    if (skyline) {
      const std::optional<Vec2> at = skyline_spot(bin, w, h);
      if (at) skyline_take(bin, *at, w, h);
      return at;
    }
    for (Shelf& s : bin.shelves)
      if (s.x_next + w <= bin.area.x1 + 1e-9 && h <= s.height + 1e-9) {
        const Vec2 at(s.x_next, s.y);
        s.x_next += w + gap;
        return at;
      }
    if (bin.y_next + h <= bin.area.y1 + 1e-9 && bin.area.x0 + w <= bin.area.x1 + 1e-9) {
      bin.shelves.push_back({bin.y_next, h, bin.area.x0 + w + gap});
      bin.y_next += h + gap;
      return Vec2(bin.area.x0, bin.shelves.back().y);
    }
    return std::nullopt;
  };

  // Preferred orientation: long side along the page's long side. Tallest first (shelf packing).
  std::vector<int> order(locals.size());
  std::vector<bool> turn(locals.size());
  for (size_t i = 0; i < locals.size(); ++i) {
    order[i] = static_cast<int>(i);
    const bool piece_tall = locals[i].h >= locals[i].w;
    turn[i] = piece_tall != page_tall;
  }
  auto height_of = [&](int i, bool t) { return t ? locals[i].w : locals[i].h; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return height_of(a, turn[a]) > height_of(b, turn[b]); });
  if (skyline)  // largest first: the big boxes shape the skyline, the small ones fill its steps
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return locals[a].w * locals[a].h > locals[b].w * locals[b].h;
    });

  std::vector<int> oversized;
  for (int i : order) {
    const Local& l = locals[i];
    std::optional<Vec2> at;
    int bin_index = -1;
    bool rotated = false;
    if (skyline) {
      // First page where it fits, turned whichever way ends higher up on that page.
      for (size_t b = 0; b < bins.size() && !at; ++b) {
        std::optional<Vec2> best;
        bool best_t = false;
        for (const bool t : {static_cast<bool>(turn[i]), !turn[i]}) {
          const double w = t ? l.h : l.w, h = t ? l.w : l.h;
          const std::optional<Vec2> spot = skyline_spot(bins[b], w, h);
          if (spot && (!best || spot->y() + h < best->y() + (best_t ? l.w : l.h) - 1e-9)) best = spot, best_t = t;
        }
        if (best) {
          skyline_take(bins[b], *best, best_t ? l.h : l.w, best_t ? l.w : l.h);
          at = best, bin_index = static_cast<int>(b), rotated = best_t;
        }
      }
    } else {
      for (int attempt = 0; attempt < 2 && !at; ++attempt) {
        const bool t = attempt == 0 ? turn[i] : !turn[i];
        const double w = t ? l.h : l.w, h = t ? l.w : l.h;
        for (size_t b = 0; b < bins.size() && !at; ++b)
          if ((at = try_bin(bins[b], w, h))) bin_index = static_cast<int>(b), rotated = t;
      }
    }
    for (int attempt = 0; attempt < 2 && !at; ++attempt) {
      const bool t = attempt == 0 ? turn[i] : !turn[i];
      const double w = t ? l.h : l.w, h = t ? l.w : l.h;
      const Rect area = bins.empty() ? area_first_ : area_other_;
      if (!fits_empty(area, w, h)) continue;
      bins.push_back(make_bin(area));
      at = try_bin(bins.back(), w, h);
      bin_index = static_cast<int>(bins.size()) - 1;
      rotated = t;
    }
    if (!at && bins.empty()) {
      // Not even on page 1: open page 1 (for the title block) and keep the piece for the later pages.
      bins.push_back(make_bin(area_first_));
    }
    if (!at) {
      // Try the pages after the first at full height before giving up to tiling.
      for (int attempt = 0; attempt < 2 && !at; ++attempt) {
        const bool t = attempt == 0 ? turn[i] : !turn[i];
        const double w = t ? l.h : l.w, h = t ? l.w : l.h;
        if (!fits_empty(area_other_, w, h)) continue;
        bins.push_back(make_bin(area_other_));
        at = try_bin(bins.back(), w, h);
        bin_index = static_cast<int>(bins.size()) - 1;
        rotated = t;
      }
    }
    if (!at) {
      oversized.push_back(i);
      continue;
    }
    while (static_cast<int>(sheets_.pages.size()) <= bin_index) {
      sheets_.pages.push_back(new_page());
      page_tile_.emplace_back();
    }
    add_piece_to_page(sheets_.pages[bin_index], l, i, *at, rotated);
    sheets_.pieces[i].pages.push_back(bin_index);
    sheets_.pieces[i].width = rotated ? l.h : l.w;
    sheets_.pieces[i].height = rotated ? l.w : l.h;
  }
  if (sheets_.pages.empty()) {
    sheets_.pages.push_back(new_page());
    page_tile_.emplace_back();
  }
  std::sort(oversized.begin(), oversized.end());
  for (int i : oversized) tile_piece(locals[i], i);
}

void Layouter::tile_piece(const Local& l, int piece) {
  const Rect area = area_other_;
  const double ov = opt_.tile_overlap;
  auto count = [&](double len, double avail) {
    return len <= avail + 1e-9 ? 1 : static_cast<int>(std::ceil((len - ov) / (avail - ov) - 1e-9));
  };
  const int n_straight = count(l.w, area.width()) * count(l.h, area.height());
  const int n_turned = count(l.h, area.width()) * count(l.w, area.height());
  const bool rotated = n_turned < n_straight;
  const double w = rotated ? l.h : l.w, h = rotated ? l.w : l.h;
  const int nx = count(w, area.width()), ny = count(h, area.height());
  sheets_.pieces[piece].width = w;
  sheets_.pieces[piece].height = h;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Page page = new_page();
      page.tiled = true;
      page.content = area;
      const Vec2 origin(area.x0 - i * (area.width() - ov), area.y0 - j * (area.height() - ov));
      Page full = new_page();
      add_piece_to_page(full, l, piece, origin, rotated);
      // Keep only what shows through this page's window.
      auto in_window = [&](const Vec2& lo, const Vec2& hi) {
        return hi.x() >= area.x0 && lo.x() <= area.x1 && hi.y() >= area.y0 && lo.y() <= area.y1;
      };
      auto seg_in = [&](const Segment& s) { return in_window(s.a.cwiseMin(s.b), s.a.cwiseMax(s.b)); };
      for (const auto& s : full.cuts)
        if (seg_in(s)) page.cuts.push_back(s);
      for (const auto& f : full.folds)
        if (seg_in(f.line)) page.folds.push_back(f);
      for (const auto& t : full.tabs) {
        Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
        for (const Vec2& p : t.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        if (in_window(lo, hi)) page.tabs.push_back(t);
      }
      for (size_t k = 0; k < full.faces.size(); ++k) {
        const auto& t = full.faces[k];
        if (in_window(t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2]))) {
          page.faces.push_back(t);
          page.face_piece.push_back(piece);
          page.face_mesh.push_back(full.face_mesh[k]);
        }
      }
      for (const auto& lab : full.labels)
        if (area.contains(lab.center)) page.labels.push_back(lab);
      // Crop marks: where this tile is trimmed (its window's left/top edge) and where the next one is laid.
      const double tick = 5;
      auto vmark = [&](double x) {
        page.marks.push_back({{Vec2(x, area.y0), Vec2(x, area.y0 + tick)}, MarkKind::CropMark});
        page.marks.push_back({{Vec2(x, area.y1 - tick), Vec2(x, area.y1)}, MarkKind::CropMark});
      };
      auto hmark = [&](double y) {
        page.marks.push_back({{Vec2(area.x0, y), Vec2(area.x0 + tick, y)}, MarkKind::CropMark});
        page.marks.push_back({{Vec2(area.x1 - tick, y), Vec2(area.x1, y)}, MarkKind::CropMark});
      };
      if (i > 0) vmark(area.x0);
      if (i + 1 < nx) vmark(area.x1 - ov);
      if (j > 0) hmark(area.y0);
      if (j + 1 < ny) hmark(area.y1 - ov);
      sheets_.pieces[piece].pages.push_back(static_cast<int>(sheets_.pages.size()));
      sheets_.pages.push_back(std::move(page));
      page_tile_.push_back(Tile{piece, i, j, nx, ny});
    }
  sheets_.warnings.push_back("piece " + sheets_.pieces[piece].name + " (" + format_size(w) + " × " + format_size(h) +
                             " mm) is larger than a page: tiled over " + std::to_string(nx * ny) +
                             " pages with " + format_size(ov) + " mm overlap");
}

void Layouter::title_block(Page& page, double scale_mm, int num_pieces) const {
  const Rect r = printable_;
  const double x0 = r.x0, y0 = r.y0, x1 = r.x1, y1 = r.y0 + title_h_;
  page.marks.push_back({{Vec2(x0, y0), Vec2(x1, y0)}, MarkKind::Frame});
  page.marks.push_back({{Vec2(x1, y0), Vec2(x1, y1)}, MarkKind::Frame});
  page.marks.push_back({{Vec2(x1, y1), Vec2(x0, y1)}, MarkKind::Frame});
  page.marks.push_back({{Vec2(x0, y1), Vec2(x0, y0)}, MarkKind::Frame});
  auto left_label = [&](const std::string& text, double x, double baseline_y, double cap, LabelKind kind,
                        double max_w) {
    const double w = std::min(estimate_text_width(text, cap), max_w);
    page.labels.push_back({text, Vec2(x + w / 2, baseline_y - cap / 2), 0, cap, max_w, kind});
    return w;
  };
  const std::string title = opt_.title.empty() ? "flowfold" : opt_.title;
  left_label(title, x0 + 2, y0 + 6, 4, LabelKind::Title, r.width() - 4);
  BoundingBox bb = bounding_box(positions_);
  const Vec3 ext = bb.empty() ? Vec3(0, 0, 0) : Vec3(bb.max - bb.min);
  const std::string info = "scale " + format_size(scale_mm) + " mm per model unit, model " +
                           format_size(ext.x() * scale_mm) + " \u00d7 " + format_size(ext.y() * scale_mm) + " \u00d7 " +
                           format_size(ext.z() * scale_mm) + " mm, " + std::to_string(num_pieces) +
                           (num_pieces == 1 ? " piece, " : " pieces, ") + std::to_string(sheets_.cut_pairs) +
                           " glued edges";
  left_label(info, x0 + 2, y0 + 11, 2.2, LabelKind::Note, r.width() - 4);
  // Scale bar: 50 mm with end ticks, then the legend items, wrapped to the width.
  double y = y0 + 16.5;
  double x = x0 + 3;
  page.marks.push_back({{Vec2(x, y), Vec2(x + 50, y)}, MarkKind::ScaleBar});
  page.marks.push_back({{Vec2(x, y - 1.5), Vec2(x, y + 1.5)}, MarkKind::ScaleBar});
  page.marks.push_back({{Vec2(x + 25, y - 1), Vec2(x + 25, y + 1)}, MarkKind::ScaleBar});
  page.marks.push_back({{Vec2(x + 50, y - 1.5), Vec2(x + 50, y + 1.5)}, MarkKind::ScaleBar});
  left_label("50 mm", x + 52, y + 1.1, 2.2, LabelKind::Note, 14);
  x += 67;
  const std::pair<MarkKind, const char*> legend[] = {{MarkKind::LegendCut, "cut"},
                                                     {MarkKind::LegendMountain, "mountain"},
                                                     {MarkKind::LegendValley, "valley"},
                                                     {MarkKind::LegendTab, "tab fold"}};
  for (const auto& [kind, text] : legend) {
    const double item = 10 + estimate_text_width(text, 2.2) + 6;
    if (x + item > x1) x = x0 + 3, y += 6;
    page.marks.push_back({{Vec2(x, y), Vec2(x + 8, y)}, kind});
    left_label(text, x + 10, y + 1.1, 2.2, LabelKind::Note, x1 - x - 11);
    x += item;
  }
}

void Layouter::prepare_net() {
  edges_ = classify_net_edges(mesh_, positions_, topo_, *net_);
  piece_of_.assign(net_->num_faces(), -1);
  for (size_t p = 0; p < net_->pieces.size(); ++p)
    for (int f : net_->pieces[p].faces) {
      if (f < 0 || f >= net_->num_faces() || piece_of_[f] != -1)
        throw TopologyError(mesh_.source_path, "the net's pieces do not cover every face exactly once");
      piece_of_[f] = static_cast<int>(p);
    }
  for (int p : piece_of_)
    if (p < 0) throw TopologyError(mesh_.source_path, "the net's pieces do not cover every face exactly once");
  number_cut_pairs();
}

double Layouter::requested_scale() const {
  // Model units → mm.
  const BoundingBox bb = bounding_box(positions_);
  const Vec3 ext = bb.empty() ? Vec3(0, 0, 0) : Vec3(bb.max - bb.min);
  auto per_extent = [&](double e, const char* what) {
    if (!(e > 0)) throw UsageError(std::string("the model has no ") + what + " to scale to");
    return opt_.size / e;
  };
  switch (opt_.size_mode) {
    case SizeMode::Fit: return fit_scale();
    case SizeMode::Height: return per_extent(ext.y(), "height (Y extent)");
    case SizeMode::Width: return per_extent(ext.x(), "width (X extent)");
    case SizeMode::Longest: return per_extent(ext.maxCoeff(), "extent");
    case SizeMode::Scale: return opt_.size;
  }
  return opt_.size;
}

std::vector<Local> Layouter::build_locals(double& scale) {
  // Tabs and labels do not scale with the model, so the fitting scale is found by shrinking until every
  // piece, tabs included, fits (a few rounds).
  std::vector<Local> locals;
  const bool must_fit = opt_.size_mode == SizeMode::Fit || opt_.oversize == Oversize::Shrink;
  for (int round = 0;; ++round) {
    sheets_.warnings.clear();
    std::vector<Draft> drafts = build_drafts(scale);
    locals.clear();
    for (const Draft& d : drafts) locals.push_back(orient(d));
    if (!must_fit) break;
    const Rect area = opt_.size_mode == SizeMode::Fit ? area_first_ : area_other_;
    double need = 1;  // the factor the worst piece must shrink by
    for (const Local& l : locals) need = std::min(need, fit_ratio(area, l));
    if (need >= 1) break;
    if (round >= 40) throw UsageError("the pieces cannot be made to fit the page (tabs too wide for the paper?)");
    scale *= std::min(need, 0.999) * 0.995;
  }
  return locals;
}

Sheets Layouter::run() {
  validate();
  setup_pages();
  positions_ = net_->positions.empty() ? mesh_.positions : net_->positions;
  topo_ = build_topology(mesh_.num_vertices(), mesh_.faces);
  sheets_.margin = opt_.margin;
  sheets_.title = opt_.title;
  const double requested = requested_scale();
  double scale = requested;
  std::vector<Local> locals;
  if (opt_.oversize == Oversize::Split && opt_.size_mode != SizeMode::Fit) {
    // Split at the parts' minimal-area boxes with room for tabs around them; tabs and labels can still turn
    // a part's box (the layout orients pieces with their tabs), so the parts that came out too large are
    // split again with a tighter target.
    SplitOptions so;
    so.scale = scale / input_.scale;
    so.pad = (opt_.tabs == TabMode::None ? 0 : opt_.tab_width) + 0.5;
    so.width = area_other_.width();
    so.height = area_other_.height();
    split_ = split_net(input_, so);
    net_ = &split_.net;
    for (int round = 0;; ++round) {
      prepare_net();
      locals = build_locals(scale);
      // Only the parts that came out too large are split again, each with the target it missed by.
      std::vector<double> need(locals.size(), 1);
      bool again = false;
      for (size_t i = 0; i < locals.size(); ++i)
        if (net_->pieces[i].faces.size() > 1 && (need[i] = fit_ratio(area_other_, locals[i])) < 1) again = true;
      if (!again || round >= 8) break;
      Net next = split_.net;
      next.pieces.clear();
      std::vector<int> source;
      Net one = split_.net;  // split_.net with one piece at a time: copied once per round, not per piece
      for (size_t i = 0; i < locals.size(); ++i) {
        const NetPiece& piece = split_.net.pieces[i];
        if (need[i] >= 1) {
          next.pieces.push_back(piece);
          source.push_back(split_.source[i]);
          continue;
        }
        one.pieces = {piece};
        // By what it missed, and tighter each round: its faces may already fit the first tighter target.
        const double factor = std::min(need[i], 0.995) * std::pow(0.97, round);
        SplitOptions tighter = so;
        tighter.width = so.width * factor;
        tighter.height = so.height * factor;
        const SplitResult r = split_net(one, tighter);
        split_.too_large += r.too_large;
        for (const NetPiece& part : r.net.pieces) {
          next.parent[part.root] = -1;
          next.pieces.push_back(part);
          source.push_back(split_.source[i]);
        }
      }
      split_.net = std::move(next);
      split_.source = std::move(source);
      split_.cuts = static_cast<int>(split_.net.pieces.size() - input_.pieces.size());
    }
    if (split_.cuts > 0) {
      std::vector<int> parts(input_.pieces.size(), 0);
      for (int src : split_.source) ++parts[src];
      int split_pieces = 0;
      for (int n : parts) split_pieces += n > 1;
      sheets_.warnings.push_back(std::to_string(split_pieces) + " piece(s) larger than a page split into " +
                                 std::to_string(split_.cuts + split_pieces) + " parts (" +
                                 std::to_string(split_.cuts) + " more glued edges)");
    }
    if (split_.too_large > 0)
      sheets_.warnings.push_back(std::to_string(split_.too_large) + " face(s) are larger than a page on their own at "
                                 "this size and are tiled");
  } else {
    prepare_net();
    locals = build_locals(scale);
  }
  if (opt_.oversize == Oversize::Shrink && opt_.size_mode != SizeMode::Fit && scale < requested * 0.9999)
    sheets_.warnings.push_back("the model was shrunk to " + format_number(100 * scale / requested, 1) +
                               "% of the requested size to fit the page");
  sheets_.scale = scale;
  sheets_.split_cuts = split_.cuts;

  sheets_.pieces.resize(locals.size());
  std::vector<int> part_count(input_.pieces.size(), 0);
  for (size_t i = 0; i < locals.size(); ++i) {
    sheets_.pieces[i].name = piece_name(static_cast<int>(i));
    sheets_.pieces[i].net_piece = split_.source.empty() ? static_cast<int>(i) : split_.source[i];
    sheets_.pieces[i].part = part_count[sheets_.pieces[i].net_piece]++;
  }
  place_pieces(locals);
  title_block(sheets_.pages[0], scale, static_cast<int>(locals.size()));

  // Page numbers, with joining instructions for tiles.
  const int total = static_cast<int>(sheets_.pages.size());
  for (int p = 0; p < total; ++p) {
    Page& page = sheets_.pages[p];
    std::string text = "page " + std::to_string(p + 1) + " of " + std::to_string(total);
    if (const auto& t = page_tile_[p]) {
      text += ", piece " + sheets_.pieces[t->piece].name + " tile " + std::to_string(t->j * t->nx + t->i + 1) + " of " +
              std::to_string(t->nx * t->ny);
      if (t->i > 0) text += ", join to the right of page " + std::to_string(p);  // the tile before is on page p
      else if (t->j > 0) text += ", join below page " + std::to_string(p + 1 - t->nx);
    }
    const double cap = 2.2;
    const double w = estimate_text_width(text, cap);
    page.labels.push_back({text, Vec2(0.5 * (printable_.x0 + printable_.x1), printable_.y1 - kFooter / 2), 0, cap,
                           std::min(w * 1.05, printable_.width()), LabelKind::PageNumber});
  }
  return std::move(sheets_);
}

}  // namespace

Sheets layout_sheets(const Mesh& mesh, const Net& net, const LayoutOptions& options) {
  return Layouter(mesh, net, options).run();
}

}  // namespace flowfold
