#include "unfold/cut_ends.h"

#include <algorithm>

#include "mesh/operators.h"

namespace flowfold {

double CutEnds::total() const {
  double sum = 0.0;
  for (size_t v = 0; v < degree.size(); ++v) sum += cost(static_cast<int>(v), degree[v]);
  return sum;
}

int CutEnds::tight_ends() const {
  int n = 0;
  for (size_t v = 0; v < degree.size(); ++v) n += degree[v] == 1 && weight[v] > 0.0;
  return n;
}

CutEnds cut_end_weights(const Mesh& mesh, const Topology& topo, double per_end) {
  const Eigen::VectorXd deficit = angle_deficits(mesh.positions, mesh.faces);
  std::vector<char> open(mesh.positions.size(), 0);
  for (const Edge& e : topo.edges)
    if (e.sides.size() != 2) open[e.v0] = open[e.v1] = 1;
  CutEnds ends;
  ends.weight.assign(mesh.positions.size(), 0.0);
  for (size_t v = 0; v < ends.weight.size(); ++v)
    if (!open[v]) ends.weight[v] = per_end * std::clamp(1.0 - deficit[static_cast<Eigen::Index>(v)] / kRoomyEndDeficit, 0.0, 1.0);
  return ends;
}

CutEnds cut_ends_of(const Mesh& mesh, const Topology& topo, const CutFigures& figures) {
  CutEnds ends = cut_end_weights(mesh, topo, 1.0);
  ends.degree.assign(mesh.positions.size(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (figures.seam[e] == SeamKind::kGlued) ++ends.degree[topo.edges[e].v0], ++ends.degree[topo.edges[e].v1];
  return ends;
}

}  // namespace flowfold
