#include "layout/layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/error.h"
#include "layout/folds.h"
#include "layout/geometry2d.h"
#include "layout/labels.h"
#include "layout/layouter.h"
#include "layout/option_error.h"
#include "layout/split.h"
#include "layout/tabs.h"
#include "mesh/topology.h"

namespace flowfold {

namespace layout_detail {

std::string format_number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string format_size(double v) {
  const double a = std::abs(v);
  return format_number(v, a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3);
}

void Layouter::validate() const {
  if (!(opt_.margin >= kMinMargin - 1e-9))
    throw LayoutOptionError("margin", "the margin", " must be at least " + format_number(kMinMargin, 2) +
                                " mm (printers cannot print closer to the edge), got " + format_number(opt_.margin, 2));
  if (!(opt_.tab_width > 0 && opt_.tab_width <= 50)) throw LayoutOptionError("tab_width", "the tab width", " must be in (0, 50] mm");
  if (!(opt_.tab_angle >= 5 && opt_.tab_angle <= 90)) throw LayoutOptionError("tab_angle", "the tab angle", " must be in [5, 90] degrees");
  if (!(opt_.flat_angle >= 0 && opt_.flat_angle < 180)) throw LayoutOptionError("flat_angle", "the flat angle", " must be in [0, 180) degrees");
  if (!(opt_.min_font >= 1 && opt_.min_font <= 36)) throw LayoutOptionError("min_font", "the smallest font", " must be in [1, 36] pt");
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
    throw LayoutOptionError("margin", "the margin", " " + format_number(m, 1) + " mm leaves no room on a " +
                                                    format_number(page_w_, 1) + " × " + format_number(page_h_, 1) + " mm page");
  printable_ = {m, m, page_w_ - m, page_h_ - m};
  // The title block: two text rows, then the scale bar and the legend, wrapped to the printable width.
  const double width = printable_.width();
  double legend = 0;  // the legend items' widths as title_block sets them
  for (const char* text : {"cut", "mountain", "valley", "tab fold"})
    legend += 16 + estimate_text_width(text, 2.2);
  const int legend_rows = width >= 70 + legend ? 1 : width >= 70 + legend / 2 ? 2 : 4;
  title_h_ = 13 + 6 * legend_rows + 1 + kNoteRow * note_lines();
  area_other_ = {m, m, page_w_ - m, page_h_ - m - kFooter};
  area_first_ = {m, m + title_h_ + kBandGap, page_w_ - m, page_h_ - m - kFooter};
}

void Layouter::number_cut_pairs() {
  glued_ = find_glued_edges(*net_, topo_, edges_, piece_of_);
  sheets_.cut_pairs = static_cast<int>(glued_.glued.size());
  sheets_.closed_cuts = glued_.closed_cuts;
  sheets_.merged_cuts = glued_.merged;
}

double Layouter::fit_scale() const {
  const double inv = 1.0 / net_->scale;  // net units → model units
  const double pad = opt_.tabs == TabMode::None ? 0.5 : opt_.tab_width + 0.5;
  const double aw = area_first_.width() - 2 * pad, ah = area_first_.height() - 2 * pad;
  if (aw <= 1 || ah <= 1)
    throw LayoutOptionError("tab_width", "the tab width", " " + format_number(opt_.tab_width, 1) + " mm leaves no room on the page");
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

Draft Layouter::orient(const Draft& d) const {
  std::vector<Vec2> pts;
  for (const auto& t : d.faces) pts.insert(pts.end(), t.begin(), t.end());
  for (const auto& t : d.tabs) pts.insert(pts.end(), t.polygon.begin(), t.polygon.end());
  pts.insert(pts.end(), d.extra_ink.begin(), d.extra_ink.end());
  const OrientedBox box = min_area_box(pts);
  const Vec2 u = box.axis, n(-u.y(), u.x());
  // Rotate the box onto the axes and flip y: the page is y down, the net y up, so this keeps the net's
  // handedness as seen by the reader (outside printed up).
  auto map = [&](const Vec2& p) {
    const Vec2 q = p - box.center;
    return Vec2(u.dot(q) + box.width / 2, box.height / 2 - n.dot(q));
  };
  auto map_dir = [&](const Vec2& v) { return Vec2(u.dot(v), -n.dot(v)); };
  Draft out;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const Vec2& p : pts) lo = lo.cwiseMin(map(p)), hi = hi.cwiseMax(map(p));
  if (pts.empty()) lo = hi = Vec2(0, 0);
  auto place = [&](const Vec2& p) { return Vec2(map(p) - lo); };
  for (const auto& s : d.cuts) out.cuts.push_back({place(s.a), place(s.b)});
  for (const auto& f : d.folds) out.folds.push_back({{place(f.line.a), place(f.line.b)}, f.kind, f.angle_deg});
  for (const auto& s : d.leaders) out.leaders.push_back({place(s.a), place(s.b)});
  for (const auto& t : d.tabs) {
    Tab tab = t;
    tab.polygon.clear();
    for (const Vec2& p : t.polygon) tab.polygon.push_back(place(p));
    tab.edge = {place(t.edge.a), place(t.edge.b)};
    out.tabs.push_back(std::move(tab));
  }
  for (const auto& t : d.faces) out.faces.push_back({place(t[0]), place(t[1]), place(t[2])});
  out.face_mesh = d.face_mesh;
  for (size_t k = 0; k + 3 < d.extra_ink.size(); k += 4)
    for (size_t c = k; c < k + 4; ++c) out.extra_ink.push_back(place(d.extra_ink[c]));
  for (const auto& l : d.labels) out.labels.push_back({l.text, place(l.center), map_dir(l.dir), l.height, l.max_width, l.kind});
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

void Layouter::title_block(Page& page, double scale_mm, int num_pieces, double top) const {
  const Rect r = printable_;
  const double x0 = r.x0, y0 = top, x1 = r.x1, y1 = top + title_h_;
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
  const Vec3 ext = bb.extent();
  const std::string info = "scale " + format_size(scale_mm) + " mm per model unit, model " +
                           format_size(ext.x() * scale_mm) + " \u00d7 " + format_size(ext.y() * scale_mm) + " \u00d7 " +
                           format_size(ext.z() * scale_mm) + " mm, " + std::to_string(num_pieces) +
                           (num_pieces == 1 ? " piece, " : " pieces, ") + std::to_string(sheets_.cut_pairs) +
                           " glued edges";
  left_label(info, x0 + 2, y0 + 11, 2.2, LabelKind::Note, r.width() - 4);
  // What the sheet is not: an approximation (how far off, at this size), a decimated model.
  double y = y0 + 11;
  if (opt_.approximation_deviation > 0)
    left_label("not the exact model: an approximation of its shape, at most " +
                   format_size(opt_.approximation_deviation * scale_mm) + " mm from it at this size",
               x0 + 2, y += kNoteRow, 2.2, LabelKind::Note, r.width() - 4);
  for (const std::string& note : opt_.notes) left_label(note, x0 + 2, y += kNoteRow, 2.2, LabelKind::Note, r.width() - 4);
  for (const auto& note : opt_.notes_at_scale)
    left_label(note(scale_mm), x0 + 2, y += kNoteRow, 2.2, LabelKind::Note, r.width() - 4);
  // Scale bar: 50 mm with end ticks, then the legend items, wrapped to the width.
  y += 5.5;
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

// A first page that would hold only the title block (its pieces did not fit below it) is a wasted sheet: the
// block moves to the bottom of the first later page with a free band tall enough, and page 1 goes. Returns
// the title block's page and sets `top`; without such a band page 1 stays as it is.
int Layouter::move_title_off_empty_first_page(double& top) {
  auto& pages = sheets_.pages;
  if (pages.size() < 2 || !pages[0].faces.empty()) return 0;
  const double floor_y = printable_.y1 - kFooter;
  for (size_t p = 1; p < pages.size(); ++p) {
    if (pages[p].tiled) continue;
    double lowest = printable_.y0;  // the lowest ink of the page
    for (const auto& tri : pages[p].faces)
      for (const Vec2& c : tri) lowest = std::max(lowest, c.y());
    for (const Tab& t : pages[p].tabs)
      for (const Vec2& c : t.polygon) lowest = std::max(lowest, c.y());
    for (const Segment& s : pages[p].cuts) lowest = std::max({lowest, s.a.y(), s.b.y()});
    for (const Label& l : pages[p].labels) lowest = std::max(lowest, l.center.y() + l.height);
    if (floor_y - lowest < title_h_ + kBandGap) continue;
    pages.erase(pages.begin());
    page_tile_.erase(page_tile_.begin());
    for (PlacedPiece& piece : sheets_.pieces)
      for (int& page : piece.pages) --page;
    top = floor_y - title_h_;
    return static_cast<int>(p) - 1;
  }
  return 0;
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
  const Vec3 ext = bb.extent();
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

std::vector<Draft> Layouter::draw_pieces(double& scale) {
  // Tabs and labels do not scale with the model, so the fitting scale is found by shrinking until every
  // piece, tabs included, fits (a few rounds).
  std::vector<Draft> pieces;
  const bool must_fit = opt_.size_mode == SizeMode::Fit || opt_.oversize == Oversize::Shrink;
  for (int round = 0;; ++round) {
    sheets_.warnings.clear();
    std::vector<Draft> drafts = build_drafts(scale);
    pieces.clear();
    for (const Draft& d : drafts) pieces.push_back(orient(d));
    if (!must_fit) break;
    const Rect area = opt_.size_mode == SizeMode::Fit ? area_first_ : area_other_;
    double need = 1;  // the factor the worst piece must shrink by
    for (const Draft& d : pieces) need = std::min(need, fit_ratio(area, d));
    if (need >= 1) break;
    if (round >= 40) throw UsageError("the pieces cannot be made to fit the page (tabs too wide for the paper?)");
    scale *= std::min(need, 0.999) * 0.995;
  }
  return pieces;
}

std::vector<Draft> Layouter::split_to_fit_page(double scale) {
  // Split at the parts' minimal-area boxes with room for tabs around them; tabs and labels can still turn
  // a part's box (pieces are oriented with their tabs), so split_to_fit measures the parts as drawn.
  SplitOptions so;
  so.scale = scale / input_.scale;
  so.pad = (opt_.tabs == TabMode::None ? 0 : opt_.tab_width) + 0.5;
  so.width = area_other_.width() * split_target_;
  so.height = area_other_.height() * split_target_;
  so.strategy = opt_.split;
  so.faces = &mesh_.faces;
  so.positions = input_.positions.empty() ? &mesh_.positions : &input_.positions;
  std::vector<Draft> drawn;
  split_ = split_to_fit(input_, so, [&](const Net& parts) {
    net_ = &parts;
    prepare_net();
    drawn = draw_pieces(scale);
    std::vector<double> need;
    for (const Draft& d : drawn) need.push_back(fit_ratio(area_other_, d));
    return need;
  }, 8, face_share_);
  net_ = &split_.net;  // the same parts the last measure drew
  if (split_.cuts > 0) {
    std::vector<int> parts(input_.pieces.size(), 0);
    for (int src : split_.source) ++parts[src];
    int split_pieces = 0;
    for (int n : parts) split_pieces += n > 1;
    if (split_target_ >= 1)
      sheets_.warnings.push_back(std::to_string(split_pieces) + " piece(s) larger than a page split into " +
                                 std::to_string(split_.cuts + split_pieces) + " parts (" +
                                 std::to_string(split_.cuts) + " more glued edges)");
    else
      sheets_.warnings.push_back(std::to_string(split_pieces) + " piece(s) split into " +
                                 std::to_string(split_.cuts + split_pieces) + " parts (" + std::to_string(split_.cuts) +
                                 " more glued edges) of at most " + format_number(100 * split_target_, 0) +
                                 " % of a page's width and height, which pack onto fewer pages than parts of a whole page");
  }
  if (split_.too_large > 0)
    sheets_.warnings.push_back(std::to_string(split_.too_large) + " face(s) are larger than a page on their own at "
                               "this size and are tiled");
  return drawn;
}

Sheets Layouter::run() {
  validate();
  setup_pages();
  positions_ = net_->positions.empty() ? mesh_.positions : net_->positions;
  topo_ = build_topology(mesh_.num_vertices(), mesh_.faces);
  sheets_.margin = opt_.margin;
  sheets_.min_font = opt_.min_font;
  sheets_.title = opt_.title;
  const double requested = requested_scale();
  double scale = requested;
  // Stage 1, split-to-fit (layout/split.h), with an explicit size: pieces larger than a page become parts
  // that fit. Stage 2, per piece (drafts.cpp): its lines, tabs (tab_placement.cpp) and ids and name
  // (edge_labels.cpp), turned onto its minimal-area box; at a fitted size, shrunk until each fits a page.
  std::vector<Draft> pieces;
  if (opt_.oversize == Oversize::Split && opt_.size_mode != SizeMode::Fit) {
    pieces = split_to_fit_page(scale);
  } else {
    prepare_net();
    pieces = draw_pieces(scale);
  }
  if (opt_.oversize == Oversize::Shrink && opt_.size_mode != SizeMode::Fit && scale < requested * 0.9999)
    sheets_.warnings.push_back("the model was shrunk to " + format_number(100 * scale / requested, 1) +
                               "% of the requested size to fit the page");
  sheets_.scale = scale;
  sheets_.split_cuts = split_.cuts;

  sheets_.pieces.resize(pieces.size());
  std::vector<int> part_count(input_.pieces.size(), 0);
  for (size_t i = 0; i < pieces.size(); ++i) {
    sheets_.pieces[i].name = piece_name(static_cast<int>(i));
    sheets_.pieces[i].net_piece = split_.source.empty() ? static_cast<int>(i) : split_.source[i];
    sheets_.pieces[i].part = part_count[sheets_.pieces[i].net_piece]++;
  }
  // Stage 3, pages (packing.cpp: boxes or outlines, layout/box_packing.h, layout/nesting.h; pieces larger
  // than a page tiled, layout/tiling.h).
  place_pieces(pieces);
  // Packed pages hold a piece each at least, so only tiles (checked before they are made) could run away;
  // many pieces at a poster size still meet the same ceiling.
  if (static_cast<int64_t>(sheets_.pages.size()) > opt_.max_pages)
    throw LayoutLimitError("max_pages", "at this size the " + std::to_string(pieces.size()) + " pieces take " +
                                            std::to_string(sheets_.pages.size()) + " pages, more than the " +
                                            std::to_string(opt_.max_pages) +
                                            " pages flowfold lays out; choose a smaller size");
  // Stage 4, decorations: the title block, page numbers.
  double title_top = printable_.y0;
  const int title_page = move_title_off_empty_first_page(title_top);
  title_block(sheets_.pages[title_page], scale, static_cast<int>(pieces.size()), title_top);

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
    text += one_sided_note(p);
    const double cap = 2.2;
    const double w = estimate_text_width(text, cap);
    page.labels.push_back({text, Vec2(0.5 * (printable_.x0 + printable_.x1), printable_.y1 - kFooter / 2), 0, cap,
                           std::min(w * 1.05, printable_.width()), LabelKind::PageNumber});
  }
  return std::move(sheets_);
}

}  // namespace layout_detail

namespace {

/// Smaller parts than a page's (shares of its width and height) tried when whole-page parts leave pages
/// part empty: a sprawling part that only just fits its page keeps every other part off it.
constexpr double kSplitTargets[] = {0.85, 0.7};
/// A page saved is worth this many more parts (each one more piece to cut and one more edge to glue).
constexpr int kPartsPerPage = 6;

/// Beyond this share of the printable area carrying paper a layout is kept as it is.
constexpr double kFullEnough = 0.45;

/// The last page's parts are cut to this share of the split target, at most kLastPageRounds times while
/// that saves pages (or parts).
constexpr double kLastPageShare = 0.5;
constexpr int kLastPageRounds = 2;

int cost(const Sheets& s) { return static_cast<int>(s.pages.size()) * kPartsPerPage + static_cast<int>(s.pieces.size()); }

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x();
  return std::abs(a) / 2;
}

/// Faces and tabs over the pages' printable area.
double paper_use(const Sheets& s) {
  double ink = 0, printable = 0;
  for (const Page& page : s.pages) {
    for (const auto& f : page.faces) ink += polygon_area({f[0], f[1], f[2]});
    for (const Tab& t : page.tabs) ink += polygon_area(t.polygon);
    printable += page.printable.width() * page.printable.height();
  }
  return printable > 0 ? ink / printable : 1;
}

/// Halves `face_share` of the faces on the last page that is not a tile (its parts came last and found no
/// room on the pages before; smaller, they may). False when there is no such page.
bool shrink_last_page_parts(const Sheets& s, std::vector<double>& face_share) {
  for (size_t p = s.pages.size(); p-- > 1;) {
    if (s.pages[p].tiled) continue;
    for (const int f : s.pages[p].face_mesh) face_share[f] *= kLastPageShare;
    return !s.pages[p].face_mesh.empty();
  }
  return false;
}

}  // namespace

Sheets layout_sheets(const Mesh& mesh, const Net& net, const LayoutOptions& options) {
  Sheets best = layout_detail::Layouter(mesh, net, options).run();
  if (!options.smaller_parts || options.oversize != Oversize::Split || options.size_mode == SizeMode::Fit ||
      best.pages.size() < 2 || paper_use(best) >= kFullEnough)
    return best;
  double best_target = 1;
  auto keep_if_better = [&](double target, std::vector<double> face_share, int page_budget) {
    Sheets s;
    try {
      s = layout_detail::Layouter(mesh, net, options, target, std::move(face_share), page_budget).run();
    } catch (const LayoutLimitError&) {
      return false;  // more pages than allowed: not better
    }
    // On a tie, the fewer pages.
    if (!(cost(s) < cost(best) || (cost(s) == cost(best) && s.pages.size() < best.pages.size()))) return false;
    best = std::move(s), best_target = target;
    return true;
  };
  for (const double target : kSplitTargets) keep_if_better(target, {}, INT32_MAX);
  // The last page's parts cut smaller, into the free space left on the pages before it.
  std::vector<double> face_share(mesh.num_faces(), 1);
  // More parts on as many pages cost more: such a layout must save a page (page 1 can still go when the title
  // block moves, so the nesting may take as many pages as the best).
  for (int round = 0; options.split_last_page && round < kLastPageRounds && best.pages.size() >= 2 &&
                      paper_use(best) < kFullEnough;
       ++round) {
    const int budget = static_cast<int>(best.pages.size());
    if (!shrink_last_page_parts(best, face_share) || !keep_if_better(best_target, face_share, budget)) break;
  }
  return best;
}

}  // namespace flowfold
