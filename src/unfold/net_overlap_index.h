#pragma once
// The overlap index of a whole net, as readers and repair stages that only ask "which faces overlap?" build it.
#include "mesh/mesh.h"
#include "unfold/net.h"
#include "unfold/overlap_index.h"

namespace flowfold {

/// Indexes every face of `net` (a net of `mesh`) at net.corners; faces are compared within their piece of
/// net.pieces (faces in no piece, or a net without pieces, count as piece 0). Cells are a mean edge of `mesh`
/// at net.scale (1 if that is 0 or not finite); the cell size changes only the order of the faces found.
OverlapIndex net_overlap_index(const Mesh& mesh, const Net& net);

}  // namespace flowfold
