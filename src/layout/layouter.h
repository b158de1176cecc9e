#pragma once
// The layout's working state, shared by its source files. The run (layout.cpp) is a chain of stages:
// split-to-fit (layout/split.h), each piece drawn (drafts.cpp: lines; tab_placement.cpp: glue tabs;
// edge_labels.cpp: ids and names) and turned onto its box, pages (packing.cpp over the pure packers
// layout/box_packing.h and layout/nesting.h, and layout/tiling.h for pieces larger than a page), then the title
// block and page numbers (layout.cpp). Not part of the module's interface: include layout/layout.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "layout/box_packing.h"
#include "layout/folds.h"
#include "layout/glued_edges.h"
#include "layout/layout.h"
#include "layout/split.h"
#include "layout/tab_placement.h"
#include "layout/tabs.h"
#include "mesh/topology.h"

namespace flowfold::layout_detail {

constexpr double kMinMargin = 6.35;   // the printable limit of common printers (1/4 inch)
constexpr double kFooter = 6;         // band at the bottom of the printable area for page numbers
constexpr double kBandGap = 3;        // between the title block and the pieces on page 1
constexpr double kNoteRow = 3.5;      // one more line of text in the title block (notes)

/// A label of a piece's drawing: `dir` is its baseline direction in the drawing's frame.
struct LabelDraft {
  std::string text;
  Vec2 center, dir;
  double height, max_width;
  LabelKind kind;
};

/// One piece's drawing, in mm: first in the net's frame (y up, as build_drafts makes it), then, oriented,
/// in its own sheet frame (y down, its box [0, w] × [0, h], the handedness seen by the reader kept).
struct Draft {
  std::vector<Segment> cuts;
  std::vector<FoldLine> folds;
  std::vector<Tab> tabs;
  std::vector<std::array<Vec2, 3>> faces;
  std::vector<int> face_mesh;  // mesh face of each entry of faces
  std::vector<LabelDraft> labels;
  std::vector<Segment> leaders;  // from an edge to its id placed outside the piece
  std::vector<Vec2> extra_ink;   // corners of the labels outside the piece, four per label: part of its box
  double w = 0, h = 0;           // once oriented: its box (faces, tabs, extra ink)
};

/// Where a piece goes on its page: page point = offset + (R(angle) · local point + shift) (y down: a positive
/// angle turns it clockwise as seen on the page). `shift` keeps a quarter-turned box at its origin.
struct Pose {
  double angle = 0;
  Vec2 offset = Vec2(0, 0);
  Vec2 shift = Vec2(0, 0);
};

/// The pose of a piece whose box is put at `origin`, as it is or turned by a quarter: (x, y) → (h − y, x).
inline Pose box_pose(const Draft& l, const Vec2& origin, bool quarter_turn) {
  return quarter_turn ? Pose{kPi / 2, origin, Vec2(l.h, 0)} : Pose{0, origin, Vec2(0, 0)};
}

/// The factor by which `l` must shrink to fit `area` turned the better way (>= 1: it fits).
inline double fit_ratio(const Rect& area, const Draft& l) {
  auto ratio = [&](double w, double h) {
    return std::min(w > 0 ? area.width() / w : INFINITY, h > 0 ? area.height() / h : INFINITY);
  };
  return std::max(ratio(l.w, l.h), ratio(l.h, l.w));
}


/// The smallest cap height (mm) of an edge id: `min_font` points is the font size, digits are
/// kCapHeightEm of it (DejaVu Sans).
constexpr double kCapHeightEm = 0.729;
inline double cap_height_mm(double points) { return points * 25.4 / 72 * kCapHeightEm; }

std::string format_number(double v, int decimals);
/// Significant figures that a person can read off: 12.3, 0.482, 153.
std::string format_size(double v);

class Layouter {
 public:
  /// `split_target`: the share of the page's width and height a part split off by Oversize::Split may take;
  /// `face_share` (per face, empty: all 1): a part holding a face with a share below 1 is cut to that share
  /// of the split target (split_to_fit); `page_budget`: a layout of more pages is of no use to the caller, so
  /// the default packing does not nest beyond it (the boxes' pages are kept then).
  Layouter(const Mesh& mesh, const Net& net, const LayoutOptions& opt, double split_target = 1,
           std::vector<double> face_share = {}, int page_budget = INT32_MAX)
      : mesh_(mesh), input_(net), net_(&net), split_target_(split_target), face_share_(std::move(face_share)),
        page_budget_(page_budget), opt_(opt) {}
  Sheets run();

 private:
  void validate() const;
  void setup_pages();
  void prepare_net();
  void number_cut_pairs();
  double requested_scale() const;
  /// Stage 1 (Oversize::Split at an explicit size): the input split into parts that fit a page as drawn.
  std::vector<Draft> split_to_fit_page(double scale);
  /// Stage 2: every piece of net_ drawn and oriented; at a fitted size (or Oversize::Shrink) `scale`
  /// shrinks until each fits a page.
  std::vector<Draft> draw_pieces(double& scale);
  double fit_scale() const;
  std::vector<Draft> build_drafts(double scale_mm);
  void place_edge_labels(double s, const TabPlan& tabs, const std::vector<PolygonGrid>& face_grids,
                         std::vector<PolygonGrid>& tab_grids, std::vector<Draft>& drafts);
  Draft orient(const Draft& d) const;
  void title_block(Page& page, double scale_mm, int num_pieces, double top) const;
  /// For page `page`'s footer: the edge ids left off its pieces (printed on their partners only), or "".
  std::string one_sided_note(int page) const;
  int move_title_off_empty_first_page(double& top);
  int note_lines() const {
    return static_cast<int>(opt_.notes.size() + opt_.notes_at_scale.size()) + (opt_.approximation_deviation > 0);
  }
  void place_pieces(const std::vector<Draft>& pieces);
  void pack(const std::vector<Draft>& pieces, BoxRule rule);
  void add_piece_to_page(Page& page, const Draft& piece_drawing, int piece, const Pose& pose) const;
  /// False (nothing placed) when the nesting needs more than `max_bins` pages.
  bool nest(const std::vector<Draft>& pieces, int max_bins = INT32_MAX);
  void tile_piece(const Draft& piece_drawing, int piece);
  Page new_page() const;

  const Mesh& mesh_;
  const Net& input_;
  const Net* net_;       // the input, or its split into parts that fit a page (Oversize::Split)
  double split_target_;
  std::vector<double> face_share_;
  int page_budget_;
  SplitResult split_;
  const LayoutOptions& opt_;
  Sheets sheets_;
  std::vector<Vec3> positions_;
  Topology topo_;
  NetEdges edges_;
  std::vector<int> piece_of_;
  GluedEdges glued_;
  double page_w_ = 0, page_h_ = 0;
  Rect printable_, area_first_, area_other_;
  double title_h_ = 0;
  struct Tile { int piece, i, j, nx, ny; };
  std::vector<std::optional<Tile>> page_tile_;
};

}  // namespace flowfold::layout_detail
