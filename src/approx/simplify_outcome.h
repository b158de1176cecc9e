#pragma once
// The simplification route as the main job's way out of a split net (`--simplify-to-unfold`): an unfold that
// came out in more pieces than the model has parts, or with overlaps, is replaced by one overlap-free piece per
// part of a simplified shape, reported as an approximation like the flows' (approx/policy.h).
#include <string>

#include "approx/policy.h"
#include "approx/simplify_for_unfolding.h"

namespace flowfold {

struct SplitSimplification {
  bool replaced = false;      ///< `outcome` is now the simplified shape's net
  std::string clock_warning;  ///< not empty when the wall-clock safety limit stopped the route (not reproducible)
};

/// When `outcome` (an unfold of `mesh`) has more pieces than `mesh` has connected components, or overlaps left,
/// runs simplify_for_unfolding on `mesh`. When that finds a net, `mesh` becomes the simplified shape and `outcome`
/// its net: approximated, flow "simplify", step = the round unfolded of steps = the rounds made, its Hausdorff
/// distance (over the simplified shape's diagonal, as the main job reads it), no per-piece tally (replaced). When the route's own Tabu run unfolds `mesh` unchanged, `outcome` becomes
/// that exact net (replaced, not approximated). Otherwise both stay and a note says why.
SplitSimplification simplify_split_outcome(Mesh& mesh, UnfoldOutcome& outcome, const SimplifyForUnfoldingOptions& options);

}  // namespace flowfold
