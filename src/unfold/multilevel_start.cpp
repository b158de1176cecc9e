#include "unfold/multilevel_start.h"

#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/sub_mesh.h"
#include "unfold/guided_tree.h"

namespace flowfold {

std::vector<int> multilevel_start_tree(const Mesh& mesh, const Topology& topo, const TabuOptions& coarse_options) {
  DecimateOptions decimate;
  decimate.target_faces = mesh.num_faces() / 4;
  decimate.tolerance = 0.05;
  Mesh coarse;
  try {
    coarse = decimate_mesh(mesh, decimate);
  } catch (const Error&) {
    return {};  // the topology would change before a quarter is reached
  }
  if (coarse.num_faces() >= mesh.num_faces()) return {};
  const Topology coarse_topo = build_topology(coarse.num_vertices(), coarse.faces);
  const TabuResult coarse_net = tabu_unfold(coarse, coarse_topo, coarse_options);
  if (!coarse_net.overlap_free) return {};
  return guided_tree(mesh, topo, coarse, coarse_net.net.corners, nearest_coarse_faces(mesh, coarse));
}

std::vector<int> multilevel_piece_tree(const Mesh& mesh, const std::vector<int>& faces, const TabuOptions& coarse_options) {
  const SubMesh piece = extract_faces(mesh, faces);
  const Mesh& m = piece.mesh;
  const std::vector<int> parent = multilevel_start_tree(m, build_topology(m.num_vertices(), m.faces), coarse_options);
  if (parent.empty()) return {};
  std::vector<int> out(m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f) out[f] = parent[f] < 0 ? -1 : piece.face[parent[f]];
  return out;
}

}  // namespace flowfold
