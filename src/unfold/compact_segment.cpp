#include "unfold/compact_segment.h"

#include <algorithm>
#include <deque>

#include "core/work_clock.h"
#include "unfold/face_set_unfold.h"
#include "unfold/piece_merge.h"
#include "unfold/segment.h"

namespace flowfold {

namespace {

// A small region Tabu left overlapping, split greedily along Tabu's best tree (segment_net on that region alone).
std::vector<NetPiece> greedy_pieces(const Mesh& mesh, const Topology& topo, const FaceSetNet& set, Net& out) {
  Net region;  // the region's net at scale 1, as a net of the whole mesh whose pieces hold only the region
  region.parent.assign(out.num_faces(), -1);
  region.corners.assign(out.num_faces(), {});
  for (std::size_t i = 0; i < set.faces.size(); ++i) {
    region.parent[set.faces[i]] = set.parent[i];
    region.corners[set.faces[i]] = set.corners[i];
  }
  region.pieces = set.pieces;
  const Net split = segment_net(mesh, topo, region);
  for (int f : set.faces) {
    out.parent[f] = split.parent[f];
    for (int k = 0; k < 3; ++k) out.corners[f][k] = out.scale * split.corners[f][k];
  }
  return split.pieces;
}

}  // namespace

CompactSegmentResult segment_compact(const Mesh& mesh, const Topology& topo, const Net& net,
                                     const CompactSegmentOptions& options) {
  const double w0 = WorkClock::now();  // the budget is counted work (core/work_clock.h)
  auto seconds_left = [&] { return options.time_limit - work_seconds_since(w0); };
  const bool timed = options.time_limit > 0.0;
  CompactSegmentResult result;
  Net& out = result.net;
  out.positions = net.positions.empty() ? mesh.positions : net.positions;
  out.parent.assign(mesh.num_faces(), -1);
  out.corners = net.corners;
  out.method = "segmentation";
  out.approximated = net.approximated;
  out.scale = net.scale;
  out.face_region = net.face_region;
  out.flat_length_error = net.flat_length_error;

  std::vector<int> all;
  for (const NetPiece& p : net.pieces) all.insert(all.end(), p.faces.begin(), p.faces.end());
  const int count = std::max<int>(1, static_cast<int>((all.size() + options.region_faces / 2) / options.region_faces));
  std::deque<std::vector<int>> todo;
  for (auto& r : partition_regions(mesh, topo, all, count, options.partition)) todo.push_back(std::move(r));
  result.regions = static_cast<int>(todo.size());

  const bool tight = timed && options.time_limit < options.tight_seconds_per_face * static_cast<double>(all.size());
  const double region_iterations = tight ? options.tight_iterations_per_face : options.region_iterations_per_face;
  TabuOptions tabu = options.tabu;
  tabu.progress = nullptr;
  tabu.start_parent.clear();
  tabu.flat = nullptr;
  while (!todo.empty()) {
    std::vector<int> region = std::move(todo.front());
    todo.pop_front();
    const int n = static_cast<int>(region.size());
    // Out of its time (the merges keep a share), the last resort: the region's start tree split greedily (no Tabu iteration, no halving).
    const bool late = timed && seconds_left() <= options.time_limit * options.merge_share;
    result.fallback |= late;
    tabu.max_iterations = late ? 1 : std::max<long>(1, static_cast<long>(region_iterations * n));
    tabu.time_limit = timed ? std::max(1e-3, seconds_left()) : 0.0;
    const FaceSetNet r = unfold_face_set(mesh, topo, region, tabu);
    if (r.overlap_free) {
      write_face_set(r, out);
      out.pieces.insert(out.pieces.end(), r.pieces.begin(), r.pieces.end());
    } else if (!late && n > options.min_split_faces && r.overlaps > options.max_greedy_overlaps) {
      ++result.splits;
      for (auto& half : partition_regions(mesh, topo, region, 2, options.partition)) todo.push_front(std::move(half));
    } else {
      ++result.greedy_regions;
      const std::vector<NetPiece> pieces = greedy_pieces(mesh, topo, r, out);
      out.pieces.insert(out.pieces.end(), pieces.begin(), pieces.end());
    }
  }

  result.region_seconds = options.time_limit - seconds_left();
  PieceMergeOptions merge;
  merge.tabu = tabu;
  merge.iterations_per_face = options.merge_iterations_per_face;
  merge.max_faces = options.merge_max_faces;
  // Under a tight budget (hundreds of small pieces, res3) the small pieces' Tabu iterations cost more merges than
  // they win: 866 -> 979 pieces on res3's 46 107-face piece in 30 s (docs/benchmarks.md, session 14).
  merge.small_iterations = tight ? 1 : options.merge_small_iterations;
  merge.time_limit = timed ? std::max(1e-3, seconds_left()) : 0.0;
  const PieceMergeResult merged = merge_pieces(mesh, topo, out, merge);
  result.merges = merged.merges;
  result.merge_attempts = merged.attempts;
  // Pieces left with time to spare: their pairs again, each pass with the next seed (CompactSegmentOptions::reseeds).
  bool out_of_time = merged.out_of_time;
  merge.iterations_per_face = options.reseed_iterations_per_face;
  for (int r = 1; r <= options.reseeds && out.pieces.size() > 1 && !out_of_time && (!timed || seconds_left() > 0.0);
       ++r) {
    merge.tabu.seed = options.tabu.seed + static_cast<std::uint64_t>(r);
    merge.time_limit = timed ? std::max(1e-3, seconds_left()) : 0.0;
    const PieceMergeResult again = merge_pieces(mesh, topo, out, merge);
    result.merges += again.merges;
    result.reseeded_merges += again.merges;
    result.merge_attempts += again.attempts;
    out_of_time = again.out_of_time;
  }
  result.merge_seconds = options.time_limit - seconds_left() - result.region_seconds;
  out.overlaps = 0;
  // Never more pieces than the greedy split of the given net (dense scans whose regions Tabu mostly cannot unfold
  // in the time end up in many small pieces either way).
  Net greedy = segment_net(mesh, topo, net);
  if (greedy.pieces.size() < out.pieces.size()) {
    greedy.face_region = net.face_region;
    greedy.flat_length_error = net.flat_length_error;
    out = std::move(greedy);
    result.fallback = true;
  }
  return result;
}

}  // namespace flowfold
