#pragma once
// Lower resolutions of a mesh with OpenMesh's decimater: quadric error collapses that keep the surface
// manifold and its genus. For the evaluation (paper §5: each model at 100 ... 2000 faces) and for the main
// job, which decimates a dense model to a face count a person can cut (`--faces auto`, docs/cli.md).
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

struct DecimateOptions {
  int target_faces = 1000;
  /// Refuse (throw) when the result misses the target by more than this fraction, e.g. because further
  /// collapses would change the topology. Closed meshes lose faces in pairs, so odd targets round.
  double tolerance = 0.01;
  /// Keep what a paper model shows: sharp edges (bending more than `feature_angle`), UV seams and material
  /// borders stay where they are (their vertices only slide along them, and where three or more meet, or
  /// one ends, the vertex stays); boundaries only shorten along themselves, their sharp corners stay.
  /// Corner UVs and materials are carried over from the original surface. Off: positions and faces only.
  bool keep_features = false;
  /// Degrees of bend from flat that make an edge sharp. 60: a scan's noise bends its tiny faces by up to
  /// 40-50° (the bunny's 3 674 faces), and kept as features those leave dense short edges among large faces.
  double feature_angle = 60;
  /// When > 0, no collapse may leave a triangle longer than this × its height unless it improves one
  /// (OpenMesh's aspect-ratio module, binary): no slivers a tab or an id cannot sit on. 0: no such rule.
  double max_aspect = 0;
  /// When > 0, after the quadric collapses every edge shorter than this × the median edge is collapsed,
  /// shortest first, where no sliver comes of it (max_aspect) and features stay: no normal guard, so a scan's
  /// crumpled knots thin out; also on a mesh already at or below the target. The face count may end below the
  /// target. 0: quadric collapses only.
  double short_edge_fraction = 0;
  /// When > 0, that pass collapses no edge of this length or longer either (model units).
  double short_edge_max_length = 0;
  /// Return what was reached when the target cannot be met, instead of throwing.
  bool best_effort = false;
};

/// A decimated copy of `mesh`, face ids 0.. in the new order. Without `keep_features` only positions and
/// faces (no UVs or materials). Every vertex of the result is a vertex of `mesh` at its own position
/// (half-edge collapses), so a corner's UV is the original's on the side of the seams the face lies on.
/// A mesh already at or below the target is returned unchanged (ids renumbered).
/// \pre mesh is manifold and consistently oriented (validate first).
/// \throw UsageError when target_faces < 4 or (unless best_effort) the target cannot be met within the
///        tolerance while keeping the topology.
Mesh decimate_mesh(const Mesh& mesh, const DecimateOptions& options);

/// The middle value (the upper one of an even count) of `values`, reordered; 0 when empty.
double middle_value(std::vector<double>& values);

/// Median 3D edge length over the faces' edges (each edge once per face using it); 0 without faces.
double median_edge_length(const Mesh& mesh);

}  // namespace flowfold
