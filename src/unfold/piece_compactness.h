#pragma once
// How compact the pieces of a net are (issue 20 item 2): a piece's outline length over the square root of its
// area, 2·sqrt(pi) ≈ 3.54 for a disc, large for thin branches and ragged borders.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"

namespace flowfold {

struct Compactness {
  std::vector<double> ratio;   ///< per piece of the net: outline length / sqrt(area)
  double weighted = 0.0;       ///< mean of the ratios weighted by piece area
  double cut_length = 0.0;     ///< sum of the outline lengths (an edge cut inside a piece counts on both sides)
  double area = 0.0;           ///< 3D area of all pieces
};

/// Outline of a piece: every edge side of its faces that is not a hinge of the piece's tree (3D lengths of
/// net.positions, or of the mesh when the net has none; areas likewise). topo = build_topology(mesh).
Compactness piece_compactness(const Mesh& mesh, const Topology& topo, const Net& net);

}  // namespace flowfold
