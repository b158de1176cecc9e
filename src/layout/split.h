#pragma once
// `--oversize split`: cuts the pieces of a net that do not fit a page into parts that do, by cutting edges
// of the unfold tree. Every part is a subtree of an overlap-free piece, so it stays overlap-free and
// undistorted; the cut edges become ordinary cut edge pairs (tabs, ids) when the result is laid out.
#include <vector>

#include "unfold/net.h"

namespace flowfold {

/// How the parts are grown.
enum class SplitStrategy {
  /// Bottom-up over the tree (leaves first): a face keeps its children's parts, smallest first, while the
  /// merged part's minimal-area box still fits; a child that does not fit is cut off as a part of its own.
  /// With additive weights instead of boxes this is Kundu & Misra's optimal tree partition; with boxes it
  /// is a heuristic.
  BottomUp,
  /// As BottomUp, but the largest child is tried first.
  BottomUpLargestFirst,
  /// The baseline: grow a part from the root breadth-first while it fits; every face that does not fit
  /// starts a new part, grown the same way.
  BfsChunks,
};

struct SplitOptions {
  double width = 190, height = 271;  ///< the area a part must fit, either way round, mm
  double scale = 1;                  ///< mm per net unit (Net::corners × scale = mm)
  double pad = 0;                    ///< mm kept free on every side of a part's box (room for its tabs)
  SplitStrategy strategy = SplitStrategy::BottomUp;
};

struct SplitResult {
  Net net;                  ///< the input net with oversized pieces cut into parts (a part's root has parent -1)
  std::vector<int> source;  ///< per piece of `net`: the piece of the input net it is part of
  int cuts = 0;             ///< tree edges cut (parts − input pieces)
  int too_large = 0;        ///< single faces that do not fit on their own (kept as one-face parts)
};

/// True when points (mm) fit a `width` × `height` area with `pad` mm on every side, turned onto their
/// minimal-area oriented box (long side along the area's long side).
bool fits_area(const std::vector<Vec2>& points_mm, double width, double height, double pad);

/// Splits every piece of `net` that does not fit. Pieces that fit are kept whole and in order; the parts of a
/// split piece follow each other, in the order of their roots in the piece. Deterministic.
SplitResult split_net(const Net& net, const SplitOptions& options);

}  // namespace flowfold
