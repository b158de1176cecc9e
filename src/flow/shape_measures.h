#pragma once
// Scale-free measures of how far a flow has taken a shape, shared by the flows' energies, `flowfold transform`,
// the tests and the benchmark. Positions are #V over `faces`; an empty or zero-area input gives 0 or 1 as noted.
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// Sphericity: (max − min) of the vertex distances to the area-weighted centroid, relative to their mean.
/// 0 for vertices on a round sphere; a near-sphere is below 0.05.
double sphericity(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces);

/// Isoperimetric deficit 1 − 36π V² / A³ of a closed surface (V the enclosed volume, A the area): 0 for a round
/// sphere, towards 1 for a flat or thin one. 1 when the area is 0.
double isoperimetric_deficit(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces);

/// Largest vertex displacement |now − before| relative to the bounding-box diagonal of `before`.
double relative_displacement(const std::vector<Vec3>& before, const std::vector<Vec3>& now);

}  // namespace flowfold
