#pragma once
// Checking (and safely repairing) a loaded mesh before it is unfolded: the report behind `flowfold info`.
#include <string>
#include <vector>

#include "mesh/load.h"
#include "mesh/mesh.h"

namespace flowfold {

struct ValidateOptions {
  /// Apply the safe repairs: remove degenerate and duplicate faces and unused vertices, split vertices where
  /// separate fans touch (bow ties and non-manifold edges; see MeshReport::split_vertices), cut the edges
  /// where a non-orientable component's orientation conflicts (MeshReport::orientation_cuts), make the
  /// orientation of each component consistent (closed components outward). False: report only.
  bool repair = true;
  /// A face is degenerate when two corners are the same vertex or its area is below this × bbox diagonal².
  double degenerate_area = 1e-14;
};

/// One connected component (faces joined through manifold edges; ids in order of their smallest face).
struct ComponentReport {
  int faces = 0, vertices = 0, edges = 0;
  int boundary_loops = 0;  ///< connected pieces of the boundary-edge graph
  int euler = 0;           ///< V − E + F of the component
  bool orientable = true;
  int genus = -1;          ///< (2 − χ − b) / 2 when orientable, −1 otherwise
  double area = 0;         ///< surface area, model units²
};

/// What validate_mesh found (counts before repair) and what it did. Face ids are input ids (Mesh::face_id).
/// The sizes flowfold computes with: a model whose largest bounding-box side lies outside [kMinModelExtent,
/// kMaxModelExtent] is refused by name (exit 4) rather than computed wrongly: the overlap index keeps 2D boxes
/// as floats (up to 3.4e38), and lengths to the fourth power (squared areas in the flows and predicates) must
/// stay inside the range of doubles. Scale such a model in the modeller.
constexpr double kMinModelExtent = 1e-30;
constexpr double kMaxModelExtent = 1e30;

struct MeshReport {
  int vertices = 0, faces = 0, edges = 0;  ///< after repair
  int boundary_edges = 0, boundary_loops = 0;
  std::vector<ComponentReport> components;
  int non_manifold_edges = 0;       ///< edges with more than two face sides, as found
  int non_manifold_vertices = 0;    ///< vertices whose faces form more than one fan (bow ties), as found
  /// Vertices added by the repair that gives every fan of a non-manifold vertex its own copy: fans that touch
  /// at a point come apart, and at a non-manifold edge the faces that bound one wedge of space stay hinged in
  /// pairs (a fin's edge becomes a cut). Every face keeps its corner positions.
  int split_vertices = 0;
  int non_manifold_edges_left = 0;     ///< after that repair (a surface pinched along an edge)
  int non_manifold_vertices_left = 0;  ///< after that repair
  std::array<int, 2> first_non_manifold_edge{-1, -1};  ///< its vertices (one left after repair, if any)
  int first_non_manifold_edge_face = -1;               ///< input id of one face on it
  int first_non_manifold_vertex = -1;
  /// Components that were non-orientable (a Möbius strip, or such a piece left by the split), as found. Each
  /// is cut into orientable pieces: where the breadth-first orientation walk meets its own other side, the
  /// edge becomes a cut (its two faces no longer hinge there), so the walk's spanning tree keeps one
  /// consistent orientation per piece. Every face keeps its corner positions.
  int non_orientable_components = 0;
  int orientation_cuts = 0;            ///< edges cut for that
  int orientation_cut_vertices = 0;    ///< vertices added by those cuts (copies at the ends of cut edges)
  bool orientable = true;              ///< after those cuts (false only when they could not be made)
  int first_non_orientable_face = -1;  ///< input id of a face at the first orientation conflict found
  int flipped_faces = 0;            ///< faces whose orientation was reversed to make it consistent / outward
  int degenerate_faces = 0;         ///< removed (zero area or repeated vertex)
  int first_degenerate_face = -1;
  int duplicate_faces = 0;          ///< removed (same three vertices as an earlier face, either orientation)
  int first_duplicate_face = -1;
  int unused_vertices = 0;          ///< removed (no face uses them)
  int non_finite_vertices = 0;      ///< NaN or infinite coordinates (never repaired)
  int first_non_finite_vertex = -1;
  BoundingBox bbox;                 ///< of the finite positions
  double area = 0;

  /// True when the surface can be unfolded: faces left, manifold, orientable (after the cuts), finite.
  bool unfoldable() const;
  /// Largest side of the box the input's finite vertices span (before repair); 0 without vertices.
  double input_extent = 0;
  /// Whether input_extent is outside [kMinModelExtent, kMaxModelExtent] (a model with some extent).
  bool extent_out_of_range() const;
  /// Why it cannot be unfolded (count and first offending element), empty when it can.
  std::string problem() const;
};

/// Analyses `mesh` and, with options.repair, applies the safe repairs in place (face_id, face_polygon,
/// face_material and corner_uv follow the kept faces). The report describes the surface after the repairs
/// either way (options.repair = false only leaves `mesh` untouched). Never throws on a bad surface.
MeshReport validate_mesh(Mesh& mesh, const ValidateOptions& options = {});

/// \throw TopologyError naming `path` and report.problem() when !report.unfoldable().
void require_unfoldable(const MeshReport& report, const std::string& path);
/// Why a file that parsed without a single triangle cannot be unfolded, naming what it held instead:
/// "the file holds 8 vertices, 6 points, 0 triangles" (zero counts other than the triangles left out).
std::string no_triangles_problem(const LoadInfo& info);
/// As above, but a file whose reader found no triangles (info.input_triangles == 0) is refused with
/// no_triangles_problem(info): readable, nothing to unfold, exit 4 like every other surface that cannot be made.
void require_unfoldable(const MeshReport& report, const LoadInfo& info, const std::string& path);

/// load_mesh + validate_mesh (with repair) + require_unfoldable: the mesh every unfolding command starts from.
/// \throw InputError, UsageError (see load_mesh), TopologyError (see require_unfoldable).
Mesh load_valid_mesh(const std::string& path, const LoadOptions& options = {});
/// The same, also giving what loading found (its warnings: a texture or material library not found, ...).
Mesh load_valid_mesh(const std::string& path, const LoadOptions& options, LoadInfo& info);

}  // namespace flowfold
