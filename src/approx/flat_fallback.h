#pragma once
// When no net keeps the flat faces whole: Tabu ran with every flat region locked (unfold/flat_regions.h) and left
// some pieces overlapping. Each such piece is unfolded again on its own, first with only the flat faces that take
// part in its overlaps set free, then, if that fails too, with all of them free; the pieces it solves take the
// new nets. Flat faces are cut only where the locked run found no way round them.
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "unfold/flat_regions.h"
#include "unfold/net.h"
#include "unfold/tabu.h"

namespace flowfold {

/// `net`: Tabu's net of `mesh` with flat regions kept whole, `piece_overlaps` its exact count per piece (both
/// updated for the pieces solved). `tabu`: the options for the new runs (its time_limit shared out over the
/// pieces and the two stages; max_iterations per run). Notes say what was cut. Returns the pieces solved.
int free_flat_faces_where_needed(const Mesh& mesh, const TabuOptions& tabu, const FlatRegionOptions& flat_options,
                                 Net& net, std::vector<int>& piece_overlaps, std::vector<std::string>& notes);

}  // namespace flowfold
