#pragma once
// The multilevel start for Tabu (ours): unfold a decimated copy of the mesh first, then grow the full mesh's
// start tree along that coarse net (unfold/guided_tree.h). On large closed spheres the greedy start leaves its
// overlaps piled up where the growth ran out of room; this start's overlaps are small and local, and Tabu
// clears them in fewer and cheaper iterations (docs/benchmarks.md, "Session 7").
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/tabu.h"

namespace flowfold {

/// Decimates `mesh` to a quarter of its faces, unfolds that with `coarse_options` (which may go down a level
/// further itself), and returns guided_tree along the coarse net: a parent per face. Empty when the mesh cannot
/// be decimated that far with its topology kept, or when the coarse net still overlaps.
/// \pre mesh manifold and consistently oriented, topo = build_topology(mesh).
std::vector<int> multilevel_start_tree(const Mesh& mesh, const Topology& topo, const TabuOptions& coarse_options);

/// multilevel_start_tree for one piece: `faces` (one connected component of `mesh`, in increasing order) taken
/// out as a mesh of their own (extract_faces). Returns the parent of each of `faces` (mesh face indices, -1 at
/// the root), or empty as above.
std::vector<int> multilevel_piece_tree(const Mesh& mesh, const std::vector<int>& faces, const TabuOptions& coarse_options);

}  // namespace flowfold
