#pragma once
// When no net keeps the flat faces whole: Tabu ran with every flat region locked (unfold/flat_regions.h) and left
// some pieces overlapping. Each such piece is unfolded again on its own, in stages that cut ever more: first the
// flat faces that take part in its overlaps are each cut once across (unfold/flat_region_split.h: two rigid
// halves, only the seam's edges free; a tenth of a stage's time), those still caught once more, then they are
// set free, then all of them. The first stage that solves the piece gives its new net, its seams polished with
// its remaining flat faces whole.
// Flat faces are cut only where the locked run found no way round them.
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "unfold/flat_regions.h"
#include "unfold/net.h"
#include "unfold/tabu.h"

namespace flowfold {

/// `net`: Tabu's net of `mesh` with flat regions kept whole, `piece_overlaps` its exact count per piece (both
/// updated for the pieces solved). `tabu`: the options for the new runs (its time_limit shared out over the
/// pieces and the stages; max_iterations per run). `polish`: polish the seams of the new nets. Notes say what
/// was cut. Returns the pieces solved.
int free_flat_faces_where_needed(const Mesh& mesh, const TabuOptions& tabu, const FlatRegionOptions& flat_options,
                                 bool polish, Net& net, std::vector<int>& piece_overlaps,
                                 std::vector<std::string>& notes);

}  // namespace flowfold
