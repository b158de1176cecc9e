#include "approx/flat_fallback.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <set>

#include "approx/sub_mesh.h"
#include "mesh/topology.h"
#include "unfold/overlap_index.h"

namespace flowfold {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The regions that the overlapping faces of `net` (a one-piece net of `mesh`) belong to.
std::vector<int> regions_in_overlaps(const Mesh& mesh, const Net& net, const FlatRegions& flat) {
  std::vector<int> all(mesh.num_faces());
  std::iota(all.begin(), all.end(), 0);
  double cell = mean_edge_length(mesh);
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  const OverlapIndex index(all, net.corners, std::vector<int>(all.size(), 0), cell);
  std::set<int> regions;
  for (int f : index.overlapping_faces())
    if (flat.region[f] >= 0) regions.insert(flat.region[f]);
  return {regions.begin(), regions.end()};
}

}  // namespace

int free_flat_faces_where_needed(const Mesh& mesh, const TabuOptions& tabu, const FlatRegionOptions& flat_options,
                                 Net& net, std::vector<int>& piece_overlaps, std::vector<std::string>& notes) {
  std::vector<int> failing;
  for (int k = 0; k < static_cast<int>(piece_overlaps.size()); ++k)
    if (piece_overlaps[k] > 0) failing.push_back(k);
  const auto t0 = Clock::now();
  int solved = 0;
  for (std::size_t i = 0; i < failing.size(); ++i) {
    const int piece = failing[i];
    const SubMesh sub = extract_faces(mesh, net.pieces[piece].faces);
    const Topology sub_topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
    const FlatRegions flat = find_flat_regions(sub.mesh, sub_topo, flat_options);
    const Net start = restrict_net(net, sub);
    const std::vector<int> in_overlaps = regions_in_overlaps(sub.mesh, start, flat);
    const std::string label = "piece " + std::to_string(piece + 1) + " (" + std::to_string(sub.mesh.num_faces()) + " faces): ";
    // Stage 1 frees the flat faces in the overlaps, stage 2 every flat face.
    std::vector<int> tree = start.parent;
    for (int stage = 1; stage <= 2; ++stage) {
      TabuOptions o = tabu;
      o.multilevel_min_faces = 0;
      o.start_parent = tree;
      o.flat = stage == 1 ? std::make_shared<const FlatRegions>(without_regions(flat, in_overlaps)) : nullptr;
      // With flat faces still locked, give up as soon as the locked run would (policy.cpp): stage 2 is quick.
      if (stage == 1 && o.stall_factor > 0) o.stall_factor = std::max<long>(1, o.stall_factor / 5);
      if (tabu.time_limit > 0) {
        const double left = tabu.time_limit - seconds_since(t0);
        const double stages_left = 2.0 * double(failing.size() - i) - (stage - 1);
        o.time_limit = left / stages_left;
        if (o.time_limit <= 0) break;
      }
      TabuResult r = tabu_unfold(sub.mesh, sub_topo, o);
      if (!r.overlap_free) {
        tree = r.net.parent;
        continue;
      }
      r.net.positions = sub.mesh.positions;
      merge_piece_net(net, piece, sub, r.net);
      net.overlaps -= piece_overlaps[piece];
      piece_overlaps[piece] = 0;
      ++solved;
      notes.push_back(label + "no net keeps " + (stage == 1 ? "the " + std::to_string(in_overlaps.size()) + " flat faces in its overlaps"
                                                             : std::string("its flat faces")) +
                      " whole within the budget, so they may be cut");
      break;
    }
  }
  return solved;
}

}  // namespace flowfold
