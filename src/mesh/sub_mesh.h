#pragma once
// Some faces of a mesh as a mesh of their own (a piece handed to the approximation routes, or to the
// multilevel start), with the maps back to the whole mesh.
#include <vector>

#include "mesh/mesh.h"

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

/// Appends `part`'s vertices and faces (with their face data) to `mesh`, after what it holds. Both carry UVs
/// or neither; `part`'s materials are `mesh`'s (same indices).
void append_faces(Mesh& mesh, const Mesh& part);

}  // namespace flowfold
