#pragma once
// Segmentation into few compact pieces (issue 20 item 2), for a piece Tabu could not unfold in its budget: the
// faces are cut into compact regions of about region_faces faces (unfold/region_partition.h), each region is
// unfolded by Tabu on its own (a region Tabu cannot unfold is split along its best tree, or halved and retried when that overlaps much), then adjacent pieces are
// merged where Tabu unfolds their union (unfold/piece_merge.h), pieces still left again with other seeds. Out of time, the regions left are split greedily
// (unfold/segment.h) along their start trees, without Tabu.
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/net.h"
#include "unfold/region_partition.h"
#include "unfold/tabu.h"

namespace flowfold {

struct CompactSegmentOptions {
  TabuOptions tabu = fast_tabu_options();  ///< seed and moves; budgets are set per run below
  int region_faces = 400;                 ///< target faces per region of the first partition
  /// A region Tabu leaves with at most max_greedy_overlaps overlaps, or of at most min_split_faces faces, is split
  /// greedily along Tabu's best tree of it (a few pieces, merged later where they can be); a worse one is halved.
  int min_split_faces = 200;
  int max_greedy_overlaps = 8;
  double region_iterations_per_face = 4.0;
  /// With less than tight_seconds_per_face of time_limit per face, regions get tight_iterations_per_face instead, so
  /// that more of them are through Tabu before the time is out (45 366-face res3 piece in 30 s: 547 -> 377 pieces;
  /// at 4 the 10 160-face res4 piece makes 20 pieces, at 2 34: docs/benchmarks.md, session 13).
  double tight_seconds_per_face = 1e-3;
  double tight_iterations_per_face = 2.0;
  double merge_iterations_per_face = 2.0;  ///< PieceMergeOptions::iterations_per_face
  long merge_small_iterations = 300;       ///< PieceMergeOptions::small_iterations (1 under a tight budget)
  int merge_max_faces = 0;                 ///< unions above this are not tried (0: no limit)
  /// Pieces left after merging, with time to spare: the pairs are tried again in up to this many passes, each
  /// with the next seed (seed + 1, + 2, ...) and reseed_iterations_per_face. Whether Tabu unfolds a union is the
  /// seed's luck more than the budget's: the 2CylinderEngine's 605-face piece stays 3 pieces at 200 iterations per
  /// face with seed 1 and becomes 1 at 5 with seed 2; from five Tabu nets of the engine, 8 passes leave 1 extra
  /// piece on three of them, 16 none (docs/benchmarks.md, session 16).
  int reseeds = 16;
  double reseed_iterations_per_face = 5.0;
  double merge_share = 0.3;                ///< of time_limit kept for merging: regions stop using Tabu before
  double time_limit = 30.0;                ///< seconds for everything (<= 0: none); merging stops when spent
  RegionPartitionOptions partition;
};

struct CompactSegmentResult {
  Net net;                 ///< overlap-free, method "segmentation"
  int regions = 0;         ///< of the first partition
  int splits = 0;          ///< regions halved because Tabu could not unfold them
  int greedy_regions = 0;  ///< regions split greedily along Tabu's best tree
  int merges = 0;          ///< pieces merged away (the reseeded passes included)
  int reseeded_merges = 0; ///< of those, by the passes with other seeds
  int merge_attempts = 0;  ///< unions tried
  double region_seconds = 0.0, merge_seconds = 0.0;  ///< time spent unfolding the regions, merging
  /// Out of time, some regions were split greedily along their start tree (no Tabu); when that left more pieces
  /// than the greedy split of `net` (segment_net), the result is that split.
  bool fallback = false;
};

/// Cuts `net` (a net of `mesh` with overlaps; topo = build_topology(mesh)) into overlap-free pieces as described
/// above. The result has the shape segment_net gives: every face in one piece, parents first, overlaps 0,
/// method "segmentation", same scale and positions. Deterministic for a seed (time_limit is counted work:
/// core/work_clock.h).
CompactSegmentResult segment_compact(const Mesh& mesh, const Topology& topo, const Net& net,
                                     const CompactSegmentOptions& options = {});

}  // namespace flowfold
