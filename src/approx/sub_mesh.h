#pragma once
// A piece's net cut out of the whole mesh's net and written back into it (the piece as a mesh of its own:
// mesh/sub_mesh.h): lets the approximation routes work on the pieces Tabu could not unfold while the others
// keep their exact nets.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/sub_mesh.h"
#include "unfold/net.h"

namespace flowfold {

/// The part of `net` (a net of the whole mesh) on the sub-mesh's faces, as a one-piece net of the sub-mesh
/// rooted where `net` roots the piece. \pre the sub-mesh's faces are one piece of `net`.
Net restrict_net(const Net& net, const SubMesh& sub);

/// Writes `piece_net` (a net of sub.mesh, any number of pieces) into `net` in place of piece `piece` of `net`:
/// parents and corners of its faces, positions of its vertices; its pieces replace that piece (the first in its
/// place, the others after the last piece). \pre both nets have the same scale.
void merge_piece_net(Net& net, int piece, const SubMesh& sub, const Net& piece_net);

}  // namespace flowfold
