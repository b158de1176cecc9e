#pragma once
// Where the cuts of a net end, and what an end costs the builder.
// A cut path that ends at an interior vertex (one cut edge there, every other edge a fold) leaves the two sides
// of that edge meeting at the vertex on the sheet, with a wedge between them as wide as the vertex's angle
// deficit: a degree or two on a smooth surface, where no glue tab fits on either side (a "slit", joined with
// tape). At a sharp corner (a cube's 90°) the wedge leaves room. Seam polishing weighs these ends so that cut
// paths run on through smooth vertices and end at corners or on the boundary.
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/cut_figures.h"

namespace flowfold {

/// Angle deficit from which a cut may end at a vertex at no cost: the wedge it leaves is then wide enough for
/// a narrowed glue tab on the far part of an edge of usual length.
inline constexpr double kRoomyEndDeficit = 30.0 * 3.14159265358979323846 / 180.0;

struct CutEnds {
  /// Per vertex, the cost of a cut ending there: `per_end` × (1 − deficit / kRoomyEndDeficit), clamped to [0, per_end];
  /// 0 on a boundary or non-manifold vertex (its fan is open, so no wedge closes there).
  std::vector<double> weight;
  /// Per vertex, the number of cut edges there (as counted by the caller).
  std::vector<int> degree;

  double cost(int v, int deg) const { return deg == 1 ? weight[v] : 0.0; }
  double total() const;
  /// Vertices where a cut ends with less than kRoomyEndDeficit of room: slits, unless the piece is split there.
  int tight_ends() const;
};

/// Weights of `mesh`'s vertices for cut ends, `per_end` for an end at a flat vertex (degree left empty).
CutEnds cut_end_weights(const Mesh& mesh, const Topology& topo, double per_end);

/// The cut ends of a net: weights as above with `per_end` 1, degree the glued edges at each vertex (figures
/// from cut_figures of the same net).
CutEnds cut_ends_of(const Mesh& mesh, const Topology& topo, const CutFigures& figures);

}  // namespace flowfold
