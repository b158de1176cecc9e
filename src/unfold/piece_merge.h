#pragma once
// Merging the pieces of an overlap-free net (segmentation's second half, issue 20 item 2): two pieces that share
// a long border become one where Tabu unfolds their union without overlaps, starting from both pieces' own trees
// hinged at the middle of their shared border (often already overlap-free, then no Tabu iteration is needed).
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"
#include "unfold/tabu.h"

namespace flowfold {

struct PieceMergeOptions {
  TabuOptions tabu = fast_tabu_options();  ///< seed and moves; max_iterations and time_limit are set per attempt
  double iterations_per_face = 10.0;       ///< Tabu iterations per face of the union an attempt may take
  int max_faces = 0;                       ///< unions above this many faces are not tried (0: no limit)
  double time_limit = 0.0;                 ///< seconds for all attempts together (<= 0: none)
  int small_faces = 20;                    ///< borders of pieces this small are tried first, without Tabu iterations
  int small_hinges = 4;                    ///< hinges along the border a small piece is tried on
  /// Where a small piece overlaps at every hinge tried, its union gets this many Tabu iterations from the middle
  /// one (<= 1: none).
  long small_iterations = 1;
};

struct PieceMergeResult {
  int merges = 0;         ///< pieces merged away
  int attempts = 0;       ///< unions tried
  bool out_of_time = false;
};

/// Merges pieces of `net` (overlap-free, a net of `mesh`; topo = build_topology(mesh)) in rounds: each round tries
/// the pairs of adjacent pieces found at its start, those with a small piece first, then longest shared border first
/// (3D length), never a pair that failed before (a merged piece is a new one); it stops when a round merges nothing or the time is spent. A merged piece
/// takes the place of the earlier of the two. Every piece stays overlap-free. Deterministic when it stops before
/// the time limit.
PieceMergeResult merge_pieces(const Mesh& mesh, const Topology& topo, Net& net, const PieceMergeOptions& options);

}  // namespace flowfold
