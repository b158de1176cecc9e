#pragma once
// Triangulating the polygons of OBJ, OFF and PLY files.
#include <vector>

#include "mesh/mesh.h"

namespace flowfold::io {

/// Triangulates the polygon `corners` (indices into `positions`, in order) into corners.size() - 2 triangles
/// given as positions into `corners` (0..n-1), keeping the polygon's orientation. Convex polygons are fanned;
/// non-convex ones are ear-clipped in the plane of their Newell normal (fanned if that fails, e.g. for
/// self-intersecting or non-finite polygons). Deterministic.
std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& positions, const std::vector<int>& corners);

/// Triangulates the polygon `corners` and appends its triangles to `mesh` (faces, face_id, face_polygon =
/// `polygon`, face_material = `material`). Returns the triangles as positions into `corners`, so that the
/// caller can add its per-corner data (UVs) in the same order.
std::vector<std::array<int, 3>> add_polygon_faces(Mesh& mesh, const std::vector<int>& corners, int polygon,
                                                  int material);

}  // namespace flowfold::io
