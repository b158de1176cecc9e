#include "unfold/face_set_unfold.h"

#include <algorithm>
#include <stdexcept>

#include "mesh/sub_mesh.h"
#include "mesh/topology.h"

namespace flowfold {

FaceSetNet unfold_face_set(const Mesh& mesh, const Topology& whole_topo, const std::vector<int>& faces, const TabuOptions& options,
                           const std::vector<int>& start_parent) {
  const SubMesh sub = extract_faces(mesh, faces);
  Topology topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
  // An edge the whole mesh has three or more faces on may have two in the set: it is no hinge there either.
  for (int i = 0; i < static_cast<int>(sub.face.size()); ++i)
    for (int k = 0; k < 3; ++k) {
      const int n = topo.neighbor[i][k];
      if (n >= 0 && whole_topo.neighbor[sub.face[i]][k] != sub.face[n]) {
        topo.neighbor_edge[n][topo.neighbor_edge[i][k]] = -1;
        topo.neighbor[n][topo.neighbor_edge[i][k]] = -1;
        topo.neighbor[i][k] = -1;
        topo.neighbor_edge[i][k] = -1;
      }
    }
  std::vector<int> local(mesh.num_faces(), -1);
  for (int i = 0; i < static_cast<int>(sub.face.size()); ++i) local[sub.face[i]] = i;
  TabuOptions tabu = options;
  tabu.start_parent.clear();
  if (!start_parent.empty()) {
    tabu.start_parent.resize(sub.face.size());
    for (int i = 0; i < static_cast<int>(sub.face.size()); ++i) {
      const int p = start_parent[sub.face[i]];
      if (p >= 0 && local[p] < 0) throw std::invalid_argument("unfold_face_set: a start parent outside the set");
      tabu.start_parent[i] = p < 0 ? -1 : local[p];
    }
  }
  TabuResult r = tabu_unfold(sub.mesh, topo, tabu);
  FaceSetNet out;
  out.overlap_free = r.overlap_free;
  out.overlaps = r.overlaps;
  out.iterations = r.iterations;
  out.faces = sub.face;
  out.parent.resize(sub.face.size());
  for (int i = 0; i < static_cast<int>(sub.face.size()); ++i)
    out.parent[i] = r.net.parent[i] < 0 ? -1 : sub.face[r.net.parent[i]];
  out.corners = std::move(r.net.corners);
  for (const NetPiece& p : r.net.pieces) {
    NetPiece w;
    w.root = sub.face[p.root];
    w.faces.reserve(p.faces.size());
    for (int f : p.faces) w.faces.push_back(sub.face[f]);
    out.pieces.push_back(std::move(w));
  }
  return out;
}

void write_face_set(const FaceSetNet& set, Net& net) {
  for (std::size_t i = 0; i < set.faces.size(); ++i) {
    const int f = set.faces[i];
    net.parent[f] = set.parent[i];
    for (int k = 0; k < 3; ++k) net.corners[f][k] = net.scale * set.corners[i][k];
  }
}

}  // namespace flowfold
