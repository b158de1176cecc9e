#include "mesh/sub_mesh.h"

#include <algorithm>

namespace flowfold {

SubMesh extract_faces(const Mesh& mesh, std::vector<int> faces) {
  std::sort(faces.begin(), faces.end());
  SubMesh sub;
  sub.face = faces;
  std::vector<int> local(mesh.num_vertices(), -1);
  for (int f : faces)
    for (int v : mesh.faces[f]) local[v] = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (local[v] == 0) {
      local[v] = static_cast<int>(sub.vertex.size());
      sub.vertex.push_back(v);
    }
  Mesh& m = sub.mesh;
  m.materials = mesh.materials;
  m.source_path = mesh.source_path;
  m.positions.reserve(sub.vertex.size());
  for (int v : sub.vertex) m.positions.push_back(mesh.positions[v]);
  for (int f : faces) {
    const Triangle& t = mesh.faces[f];
    m.faces.push_back({local[t[0]], local[t[1]], local[t[2]]});
    m.face_id.push_back(mesh.face_id[f]);
    m.face_polygon.push_back(f < static_cast<int>(mesh.face_polygon.size()) ? mesh.face_polygon[f] : f);
    m.face_material.push_back(f < static_cast<int>(mesh.face_material.size()) ? mesh.face_material[f] : -1);
    if (mesh.has_uv()) m.corner_uv.push_back(mesh.corner_uv[f]);
  }
  return sub;
}

void append_faces(Mesh& mesh, const Mesh& part) {
  const int base = mesh.num_vertices();
  mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
  for (int f = 0; f < part.num_faces(); ++f) {
    const Triangle& t = part.faces[f];
    mesh.faces.push_back({t[0] + base, t[1] + base, t[2] + base});
    mesh.face_id.push_back(part.face_id[f]);
    mesh.face_polygon.push_back(f < static_cast<int>(part.face_polygon.size()) ? part.face_polygon[f] : f);
    mesh.face_material.push_back(f < static_cast<int>(part.face_material.size()) ? part.face_material[f] : -1);
    if (part.has_uv()) mesh.corner_uv.push_back(part.corner_uv[f]);
  }
}

}  // namespace flowfold
