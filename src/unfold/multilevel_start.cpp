#include "unfold/multilevel_start.h"

#include "core/error.h"
#include "mesh/decimate.h"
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
  Mesh piece;
  std::vector<int> vertex(mesh.num_vertices(), -1);
  for (int f : faces) {
    int c[3];
    for (int k = 0; k < 3; ++k) {
      int& v = vertex[mesh.faces[f][k]];
      if (v < 0) {
        v = piece.num_vertices();
        piece.positions.push_back(mesh.corner(f, k));
      }
      c[k] = v;
    }
    piece.add_face(c[0], c[1], c[2]);
  }
  piece.source_path = mesh.source_path;
  const std::vector<int> parent = multilevel_start_tree(piece, build_topology(piece.num_vertices(), piece.faces), coarse_options);
  if (parent.empty()) return {};
  std::vector<int> out(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) out[i] = parent[i] < 0 ? -1 : faces[parent[i]];
  return out;
}

}  // namespace flowfold
