#pragma once
// Meshes built to be hard to unfold or to overlap in degenerate ways, for unfolding tests and benchmarks.
// All closed ones are outward-oriented (CCW seen from outside).
#include <cstdint>

#include "mesh/mesh.h"

namespace flowfold {

/// Icosphere (20·4^s faces) whose vertices are pushed out to radius 1 + spike_height·u², u uniform in [0, 1),
/// for a fraction `spike_fraction` of them (the others stay at radius 1): a star-shaped, very non-convex ball.
Mesh make_spiky_sphere(int subdivisions, double spike_fraction, double spike_height, std::uint64_t seed);

/// Icosphere with radius 1 + amplitude·sin(fx)·sin(fy)·sin(fz) at each vertex: smooth bumps and dents.
Mesh make_bumpy_sphere(int subdivisions, double amplitude, double frequency);

/// Planar open grid of nx × ny unit squares in z = 0, each split into two right triangles (2·nx·ny faces).
/// Its unfoldings have exact coordinates, so moves make exactly touching and coincident faces.
Mesh make_grid(int nx, int ny);

/// A closed flat pillow: the grid above (top, facing +z) and a copy of it with its own interior vertices
/// (bottom, facing −z) at the same place, joined along the boundary. Zero volume; its nets have exact
/// coordinates and exactly coincident faces.
Mesh make_pillow(int nx, int ny);

/// The cube [0, k]^3 with every side an k × k grid of unit squares split into right triangles (12·k² faces),
/// outward. All folds are 0° or 90°, so its nets have exact integer coordinates and overlap in every
/// degenerate way (coincident faces, shared corners, collinear edges).
Mesh make_grid_cube(int k);

/// A hand-like limb mesh: a palm slab with four fingers that run forward and bend upwards and a thumb that
/// runs sideways and bends up, built from voxels (`scale` voxels per unit; 1 gives about 2 600 faces) and
/// Taubin-smoothed into round tubes. Closed, genus 0, outward. Long thin bent tubes are what makes nets of
/// limbs overlap.
Mesh make_hand(int scale = 1);

/// A genus-4 plate: a 20 × 7 × 3 voxel slab with four 3 × 3 holes in a row, Taubin-smoothed (1 028 faces at
/// scale 1; each voxel cut into scale³, 9 252 faces at scale 3). Closed, outward.
Mesh make_genus4_plate(int scale = 1);

}  // namespace flowfold
