#pragma once
// One piece of a mesh as a mesh of its own, and its net written back into the whole mesh's net: lets the
// approximation routes work on the pieces Tabu could not unfold while the others keep their exact nets.
#include <vector>

#include "mesh/mesh.h"
#include "unfold/net.h"

namespace flowfold {

/// Some faces of a mesh as a mesh: faces in increasing index of the whole mesh, vertices likewise (so the
/// sub-mesh of all faces of a mesh without unused vertices is the mesh itself). Face data (face_id,
/// face_polygon, face_material, corner_uv) and the materials come along.
struct SubMesh {
  Mesh mesh;
  std::vector<int> vertex;  ///< sub-mesh vertex -> whole-mesh vertex
  std::vector<int> face;    ///< sub-mesh face -> whole-mesh face
};

SubMesh extract_faces(const Mesh& mesh, std::vector<int> faces);

/// The part of `net` (a net of the whole mesh) on the sub-mesh's faces, as a one-piece net of the sub-mesh
/// rooted where `net` roots the piece. \pre the sub-mesh's faces are one piece of `net`.
Net restrict_net(const Net& net, const SubMesh& sub);

/// Writes `piece_net` (a net of sub.mesh, any number of pieces) into `net` in place of piece `piece` of `net`:
/// parents and corners of its faces, positions of its vertices; its pieces replace that piece (the first in its
/// place, the others after the last piece). \pre both nets have the same scale.
void merge_piece_net(Net& net, int piece, const SubMesh& sub, const Net& piece_net);

}  // namespace flowfold
