#include "approx/flat_fallback.h"

#include <algorithm>
#include <map>
#include <memory>

#include "approx/sub_mesh.h"
#include "core/work_clock.h"
#include "mesh/topology.h"
#include "unfold/flat_region_split.h"
#include "unfold/net_overlap_index.h"
#include "unfold/seam_polish.h"

namespace flowfold {

namespace {

// The regions of `flat` that the overlapping faces of `net` (a one-piece net of `mesh`) belong to, each with its
// overlapping faces, by region id.
std::vector<RegionCut> regions_in_overlaps(const Mesh& mesh, const Net& net, const FlatRegions& flat) {
  const OverlapIndex index = net_overlap_index(mesh, net);
  std::map<int, std::vector<int>> faces;
  for (int f : index.overlapping_faces())
    if (flat.region[f] >= 0) faces[flat.region[f]].push_back(f);
  std::vector<RegionCut> cuts;
  for (auto& [r, fs] : faces) {
    std::sort(fs.begin(), fs.end());
    cuts.push_back({r, std::move(fs)});
  }
  return cuts;
}

std::vector<int> region_ids(const std::vector<RegionCut>& cuts) {
  std::vector<int> ids;
  for (const RegionCut& c : cuts) ids.push_back(c.region);
  return ids;
}

// The stages, mildest first: cut the flat faces in the overlaps once across, cut those still caught once more
// (a face with two holes), free the flat faces in the overlaps, free every flat face. Freeing runs as it did
// before cutting across was tried (from the locked run's tree, each stage half of the piece's time): a cut
// across that fails costs it only a tenth of that time and a short stall rule, so the pieces it does not solve
// come out as before (with a fifth of the time each and freeing started from the failed cut's tree, the tardis
// took 24 -> 36 s and the wing's free stages did worse: 192 -> 275 flat cuts).
enum class Stage { kSplit, kSplitAgain, kFreeOverlapping, kFreeAll };
constexpr Stage kStages[] = {Stage::kSplit, Stage::kSplitAgain, Stage::kFreeOverlapping, Stage::kFreeAll};
constexpr double kSplitShare = 0.1;
bool cuts_across(Stage s) { return s == Stage::kSplit || s == Stage::kSplitAgain; }

}  // namespace

int free_flat_faces_where_needed(const Mesh& mesh, const TabuOptions& tabu, const FlatRegionOptions& flat_options,
                                 bool polish, Net& net, std::vector<int>& piece_overlaps,
                                 std::vector<std::string>& notes) {
  std::vector<int> failing;
  for (int k = 0; k < static_cast<int>(piece_overlaps.size()); ++k)
    if (piece_overlaps[k] > 0) failing.push_back(k);
  const double w0 = WorkClock::now();  // the budget is counted work (core/work_clock.h)
  int solved = 0;
  for (std::size_t i = 0; i < failing.size(); ++i) {
    const int piece = failing[i];
    const SubMesh sub = extract_faces(mesh, net.pieces[piece].faces);
    const Topology sub_topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
    const FlatRegions flat = find_flat_regions(sub.mesh, sub_topo, flat_options);
    const Net start = restrict_net(net, sub);
    const std::vector<RegionCut> in_overlaps = regions_in_overlaps(sub.mesh, start, flat);
    const std::string label = "piece " + std::to_string(piece + 1) + " (" + std::to_string(sub.mesh.num_faces()) + " faces): ";
    std::vector<int> tree = start.parent;
    std::shared_ptr<const FlatRegions> split;  // the latest cut across, and its run's net
    Net split_net;
    for (const Stage stage : kStages) {
      TabuOptions o = tabu;
      o.multilevel_min_faces = 0;
      o.start_parent = tree;
      if (stage == Stage::kSplit) {
        if (in_overlaps.empty()) continue;  // nothing to cut across: straight to freeing
        split = std::make_shared<const FlatRegions>(split_regions_once(sub_topo, flat, in_overlaps));
        o.flat = split;
      } else if (stage == Stage::kSplitAgain) {
        if (!split || split_net.parent.empty()) continue;
        const std::vector<RegionCut> still = regions_in_overlaps(sub.mesh, split_net, *split);
        if (still.empty()) continue;
        split = std::make_shared<const FlatRegions>(split_regions_once(sub_topo, *split, still));
        o.flat = split;
        o.start_parent = split_net.parent;
      } else if (stage == Stage::kFreeOverlapping) {
        o.flat = std::make_shared<const FlatRegions>(without_regions(flat, region_ids(in_overlaps)));
      }
      // With flat faces still locked, give up as soon as the locked run would (policy.cpp): the last stage is quick.
      // A cut across that does not solve the piece is left sooner still, after a tenth of the stall rule's floor.
      if (stage != Stage::kFreeAll && o.stall_factor > 0) o.stall_factor = std::max<long>(1, o.stall_factor / 5);
      if (cuts_across(stage)) o.stall_min_work = tabu.stall_min_work / 10;
      if (tabu.time_limit > 0) {
        const double left = tabu.time_limit - work_seconds_since(w0);
        const double stages_left = 2.0 * double(failing.size() - i) - (stage == Stage::kFreeAll ? 1 : 0);
        o.time_limit = left / stages_left * (cuts_across(stage) ? kSplitShare : 1.0);
        if (o.time_limit <= 0) break;
      }
      TabuResult r = tabu_unfold(sub.mesh, sub_topo, o);
      r.net.positions = sub.mesh.positions;
      if (!r.overlap_free) {
        if (cuts_across(stage))
          split_net = std::move(r.net);
        else
          tree = r.net.parent;  // freeing starts from the locked run's tree
        continue;
      }
      // Seams of the new net polished with its own flat faces whole: cuts move off what is left flat.
      if (polish) {
        SeamPolishOptions polishing;
        polishing.flat = o.flat;
        polish_seams(sub.mesh, sub_topo, r.net, polishing);
      }
      merge_piece_net(net, piece, sub, r.net);
      net.overlaps -= piece_overlaps[piece];
      piece_overlaps[piece] = 0;
      ++solved;
      const std::string n = std::to_string(in_overlaps.size());
      if (cuts_across(stage))
        notes.push_back(label + "no net keeps the " + n + " flat faces in its overlaps whole within the budget, so " +
                        (stage == Stage::kSplit ? "each is cut once across"
                                                : "they are cut across, twice where once was not enough") +
                        " (" + std::to_string(seam_edges_opened(sub_topo, flat, *split)) + " edges may be cut)");
      else
        notes.push_back(label + "no net keeps " + (stage == Stage::kFreeOverlapping ? "the " + n + " flat faces in its overlaps"
                                                                                     : std::string("its flat faces")) +
                        " whole within the budget, so they may be cut");
      break;
    }
  }
  return solved;
}

}  // namespace flowfold
