#include "unfold/net_overlap_index.h"

#include <cmath>
#include <numeric>
#include <vector>

namespace flowfold {

OverlapIndex net_overlap_index(const Mesh& mesh, const Net& net) {
  std::vector<int> all(mesh.num_faces()), piece(mesh.num_faces(), 0);
  std::iota(all.begin(), all.end(), 0);
  for (int p = 0; p < static_cast<int>(net.pieces.size()); ++p)
    for (int f : net.pieces[p].faces) piece[f] = p;
  double cell = mean_edge_length(mesh) * net.scale;
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  return OverlapIndex(all, net.corners, piece, cell);
}

}  // namespace flowfold
