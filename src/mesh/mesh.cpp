#include "mesh/mesh.h"

#include <Eigen/Geometry>

namespace flowfold {

void Mesh::add_face(int a, int b, int c) {
  face_id.push_back(num_faces());
  face_polygon.push_back(num_faces());
  face_material.push_back(-1);
  faces.push_back({a, b, c});
}

BoundingBox bounding_box(const std::vector<Vec3>& positions) {
  BoundingBox box;
  for (const Vec3& p : positions) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

double mean_edge_length(const Mesh& mesh) {
  double sum = 0.0;
  long n = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      sum += (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm();
      ++n;
    }
  return n > 0 ? sum / n : 0.0;
}

Vec3 face_area_vector(const std::vector<Vec3>& positions, const Triangle& t) {
  return (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
}

double face_area(const std::vector<Vec3>& positions, const Triangle& t) {
  return 0.5 * face_area_vector(positions, t).norm();
}

}  // namespace flowfold
