#pragma once
// The two local shape changes of the simplification route (approx/simplify_for_unfolding.h), applied only
// where a net overlaps: vertices moved towards their neighbours' mean (which flattens the curvature that makes
// a net overlap), and short edges collapsed (fewer, larger faces whose nets have fewer ways to overlap).
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"

namespace flowfold {

/// Faces of the vertices of `faces` (the faces and their one-ring), sorted, each once.
std::vector<int> vertex_ring_faces(const Mesh& mesh, const std::vector<int>& faces);

/// Moves every vertex of `faces` `step` (0..1) of the way to the mean of its neighbours: an interior vertex to
/// the mean of its edge neighbours, a boundary vertex to the mean of its two boundary neighbours (the border
/// straightens along itself instead of shrinking into the surface). Vertices with another boundary count stay.
/// No vertex moves farther than `max_move` (model units). Returns the largest move.
double smooth_vertices(Mesh& mesh, const Topology& topo, const std::vector<int>& faces, double step, double max_move);

/// Turns every interior vertex of `faces` whose corner angles add up to more than 2π (a saddle: its fan cannot lie
/// flat, the net overlaps around it) into a shallow cone: moved along its normal, to whichever side lowers the
/// sum, by the least of ¼, ½, 1 × `step` × its mean edge length that brings the sum below 2π (else by the whole,
/// when that lowers it). Vertices are taken in order, each with its neighbours as they are by then. Flattening
/// alone ends at a sum of about 2π, where the two sides of every cut through the vertex still touch. Returns the
/// number moved.
/// No vertex moves farther than `max_move` (model units).
int cone_saddles(Mesh& mesh, const Topology& topo, const std::vector<int>& faces, double step, double max_move);

struct CollapseResult {
  Mesh mesh;                  ///< the surviving faces (input order) and vertices
  std::vector<int> old_face;  ///< per face of `mesh`, its index in the input mesh
  int collapsed = 0;
};

/// Collapses up to `max_collapses` of the edges of `faces`, shortest first, while more than `min_faces` faces are
/// left: half-edge collapses (the removed vertex goes to the kept one's place) that keep the surface manifold
/// (OpenMesh's link test), turn no face's normal by more than 60° and leave no sliver; a boundary vertex is only
/// removed along its boundary where the border turns by less than 30° there (an interior vertex may go onto the
/// border: the border keeps its shape).
/// Keeps face_id, face_polygon, face_material and the corner UVs: no collapse across a UV seam (a vertex whose
/// faces give it different UVs is not removed, a seam edge not collapsed), and the faces that take the kept vertex
/// take its UV.
/// Edges longer than `max_length` (model units) stay: a collapse moves the surface by at most the edge's length.
CollapseResult collapse_short_edges(const Mesh& mesh, const std::vector<int>& faces, int max_collapses, int min_faces,
                                   double max_length);

}  // namespace flowfold
