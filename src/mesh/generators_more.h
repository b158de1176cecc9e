#pragma once
// More generated meshes for tests and benchmarks: higher genus and several components. Outward-oriented.
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// The closed surface of a union of unit voxels: occupied[(z * ny + y) * nx + x] for an nx×ny×nz grid, voxel
/// (x, y, z) spanning [x, x+1]×[y, y+1]×[z, z+1]. Each exposed voxel face becomes two triangles; lattice points
/// are shared vertices. Voxels that touch only along an edge or at a corner give a non-manifold surface.
Mesh make_voxel_surface(int nx, int ny, int nz, const std::vector<char>& occupied);

/// A genus-2 surface: the boundary of a 5×3×1 slab of voxels with two holes (voxels (1,1) and (3,1) removed).
Mesh make_double_torus();

/// `a` with a copy of `b` moved by `offset` after it (b's vertices and faces after a's, each face added as
/// Mesh::add_face does): several components in one mesh.
Mesh side_by_side(const Mesh& a, const Mesh& b, const Vec3& offset);

/// Two disjoint icospheres of unit radius, centres 3 apart along x: two closed genus-0 components.
Mesh make_two_spheres(int subdivisions);

/// A Möbius strip with `n` quads along its length (non-orientable, one boundary loop).
Mesh make_mobius_strip(int n);

}  // namespace flowfold
