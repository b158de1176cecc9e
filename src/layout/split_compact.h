#pragma once
// Internal to the oversize split: the compact rule (SplitStrategy::Compact).
#include <functional>
#include <vector>

#include "layout/split_tree.h"

namespace flowfold {

/// Partitions a piece's tree into connected parts whose points (mm) satisfy `fits`, few and compact: the
/// two bottom-up cuts (smallest and largest child first), each improved (neighbouring parts merged, small
/// parts dissolved into their neighbours, faces moved across a boundary where that shortens the cut). Keeps
/// the candidate with the fewest parts, then the lowest sum of outline / sqrt(area), so it never makes more
/// parts than `bottom_up_cut`. `too_large` counts faces that do not fit on their own.
struct CompactCut {
  std::vector<char> cut;       ///< per local face: cut from its parent
  int parts = 0;
  double compactness_sum = 0;  ///< Σ over parts of outline / sqrt(area)
};

CompactCut compact_split(const Net& net, const PieceTree& tree, double scale,
                                const std::function<bool(const std::vector<Vec2>&)>& fits,
                                const std::vector<char>& bottom_up_cut, const std::vector<char>& largest_first_cut,
                                int& too_large);

}  // namespace flowfold
