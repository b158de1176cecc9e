#pragma once
// Generated genus-0 shapes that a rounding flow has to work on: a geodesic sphere of any size, an elongated
// bumpy blob and a cactus of capsules. Closed, outward-oriented, deterministic.
#include "mesh/mesh.h"

namespace flowfold {

/// A geodesic sphere of 20·n² faces (each icosahedron face split n×n, projected to the unit sphere): face
/// counts between the icosphere's powers of four.
Mesh make_geodesic_sphere(int n);

/// An elongated blob of about `target_faces` faces: a geodesic sphere with smooth bumps (radius
/// 1 + 0.2 sin 3x sin 3y sin 3z), stretched 1.6× along x. The flow benchmark's shape.
Mesh make_bumpy_blob(int target_faces);

/// A cactus: the union of a trunk capsule (along z) and three arm capsules leaving it at different heights and
/// angles, every capsule containing the origin, so the union is star-shaped about it. The mesh is the
/// geodesic sphere of 20·n² faces with each vertex moved out along its ray to the union's surface: long arms
/// with concave creases where they meet the trunk, and stretched triangles along the arms.
Mesh make_capsule_cactus(int n);

}  // namespace flowfold
