#include "unfold/piece_compactness.h"

#include <cmath>

namespace flowfold {

Compactness piece_compactness(const Mesh& mesh, const Topology& topo, const Net& net) {
  const std::vector<Vec3>& x = net.positions.empty() ? mesh.positions : net.positions;
  Compactness c;
  double weighted_sum = 0.0;
  for (const NetPiece& piece : net.pieces) {
    double outline = 0.0, area = 0.0;
    for (int f : piece.faces) {
      area += face_area(x, mesh.faces[f]);
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        const bool hinge = g >= 0 && (net.parent[f] == g || net.parent[g] == f);
        if (!hinge) outline += (x[mesh.faces[f][(k + 1) % 3]] - x[mesh.faces[f][k]]).norm();
      }
    }
    const double r = area > 0.0 ? outline / std::sqrt(area) : 0.0;
    c.ratio.push_back(r);
    c.cut_length += outline;
    c.area += area;
    weighted_sum += r * area;
  }
  c.weighted = c.area > 0.0 ? weighted_sum / c.area : 0.0;
  return c;
}

}  // namespace flowfold
