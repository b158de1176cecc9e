#pragma once
// Slits cut open: a cut path that ends at a nearly flat vertex leaves its two sides meeting there, a wedge as
// wide as the vertex's angle deficit, where no glue tab fits on either side. Cutting one more hinge at that
// corner parts the two sides into two pieces, each of which then has room for its tab (issue 18: a tab on
// every glued edge, "cutting the piece at the slit into two that each get their tabs").
#include <vector>

#include "mesh/mesh.h"
#include "unfold/net.h"

namespace flowfold {

/// A slit on a net: the faces on its two sides (one piece) and the mesh vertex where they meet.
struct SlitApex {
  int face_a = -1, face_b = -1;
  int vertex = -1;
};

/// Detaches, for each slit whose sides are still on one piece, the subtree below one hinge at its apex on the
/// unfold tree's path between its sides: of those hinges, the one leaving the two parts most even in faces
/// (the lowest on a tie). The new pieces are appended in the order of `slits`; every face keeps its 2D corners,
/// so the net stays overlap-free. Returns the number of pieces added. Deterministic.
int split_at_slits(Net& net, const Mesh& mesh, const std::vector<SlitApex>& slits);

}  // namespace flowfold
