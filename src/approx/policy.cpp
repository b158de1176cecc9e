#include "approx/policy.h"

#include <algorithm>
#include <cmath>

#include "approx/approximate.h"
#include "approx/flat_fallback.h"
#include "approx/hausdorff.h"
#include "approx/sub_mesh.h"
#include "core/clock.h"
#include "core/work_clock.h"
#include "core/error.h"
#include "unfold/compact_segment.h"
#include "unfold/tabu.h"

namespace flowfold {

namespace {

// CCF2 first (the paper's recommendation), then the others, best approximation quality (AEF) early.
const std::vector<FlowKind>& auto_flow_order() {
  static const std::vector<FlowKind> order = {FlowKind::kCcf2, FlowKind::kAef,  FlowKind::kCcf1, FlowKind::kCmcf,
                                              FlowKind::kIif,  FlowKind::kEnaf, FlowKind::kCcf0};
  return order;
}

UnfoldOutcome from_tabu(TabuResult&& r) {
  UnfoldOutcome out;
  out.overlap_free = r.overlap_free;
  out.iterations = r.iterations;
  out.net = std::move(r.net);
  out.net.method = "tabu";
  return out;
}

// Runs the approximation pipeline with `kind`; returns false (with a note) when it gave no net.
bool try_flow(const Mesh& mesh, const Topology& topo, FlowKind kind, const UnfoldPolicyOptions& options,
              double budget, bool skip_unsupported, UnfoldOutcome& out) {
  ApproximateOptions a;
  a.flow = kind;
  a.seed = options.tabu.seed;
  a.time_limit = budget;
  a.step_max_iterations = options.step_max_iterations;
  if (options.step_iterations_per_face > 0) {
    const long cap = options.step_iterations_per_face * mesh.num_faces();
    a.step_max_iterations = a.step_max_iterations > 0 ? std::min(a.step_max_iterations, cap) : cap;
  }
  a.progress = options.progress;
  const std::string name = flow_name(kind);
  ApproximateResult r;
  try {
    r = unfold_by_approximation(mesh, topo, a);
  } catch (const TopologyError& e) {
    if (!skip_unsupported) throw;
    out.notes.push_back(name + " skipped: " + e.what());
    return false;
  } catch (const SolverError& e) {
    out.notes.push_back(name + " failed: " + e.what());
    return false;
  }
  out.iterations += r.iterations;
  if (!r.found) {
    out.notes.push_back(name + ": " + r.note);
    return false;
  }
  out.net = std::move(r.net);
  out.overlap_free = true;
  out.approximated = r.approximated;
  out.flow = name;
  out.step = r.step;
  out.steps = r.steps;
  out.hausdorff = r.hausdorff;
  out.net.approximation = {name, r.step, r.steps, r.hausdorff};
  out.accumulated_overlaps = r.accumulated_overlaps;
  if (r.approximated) out.notes.push_back(name + ": " + r.note);
  return true;
}

// The flows of `auto` on one piece, closest first: the first exact net, else the smallest Hausdorff distance.
bool best_approximation(const Mesh& mesh, const Topology& topo, const UnfoldPolicyOptions& options, double budget,
                        UnfoldOutcome& best, std::vector<std::string>& notes, long& iterations) {
  const double w0 = WorkClock::now();  // budgets are counted work (core/work_clock.h)
  const bool timed = options.approx_time_limit > 0.0;
  bool have_best = false;
  for (FlowKind kind : auto_flow_order()) {
    const double left = timed ? budget - work_seconds_since(w0) : 0.0;
    if (timed && left <= 0.0) break;
    UnfoldOutcome attempt;
    const bool found = try_flow(mesh, topo, kind, options, left, true, attempt);
    notes.insert(notes.end(), attempt.notes.begin(), attempt.notes.end());
    iterations += attempt.iterations;
    if (!found) continue;
    if (!have_best || attempt.hausdorff < best.hausdorff) {
      best = std::move(attempt);
      have_best = true;
    }
    if (!best.approximated) break;
  }
  return have_best;
}

// A piece Tabu left overlapping, cut into few compact overlap-free pieces (unfold/compact_segment.h) within
// `budget` seconds, but at least this piece's share (by faces, of `failing_faces`) of 3 x Tabu's own budget up to
// 60 s: the flows tried before may have spent the approximation budget, and at 10 s the regions of a 10 000-face
// scan are not all through Tabu. Returns a net of the piece's sub-mesh.
Net segment_piece(const SubMesh& sub, const Topology& sub_topo, const Net& tabu_net, const UnfoldPolicyOptions& options,
                  double budget, long failing_faces, const std::string& label, std::vector<std::string>& notes) {
  CompactSegmentOptions segment;
  segment.tabu = options.tabu;
  const double floor = std::min(3.0 * options.tabu.time_limit, 60.0) * sub.mesh.num_faces() /
                       static_cast<double>(std::max<long>(1, failing_faces));
  segment.time_limit = options.tabu.time_limit > 0.0 ? std::max(budget, floor) : 0.0;
  if (options.progress) options.progress("segmentation", -1.0, std::to_string(sub.mesh.num_faces()) + " faces");
  CompactSegmentResult r = segment_compact(sub.mesh, sub_topo, restrict_net(tabu_net, sub), segment);
  notes.push_back(label + "segmented into " + std::to_string(r.net.pieces.size()) + " pieces (" +
                  std::to_string(r.regions) + " regions, " + std::to_string(r.splits) + " halved, " +
                  std::to_string(r.merges) + " merged" + (r.fallback ? "; out of time, partly greedy)" : ")"));
  return std::move(r.net);
}

// Each piece Tabu left with overlaps goes through the approximation routes on its own (a flow that needs a
// closed surface can run on a closed piece even when the model has open parts, and the solved pieces keep
// their exact nets); a piece no route unfolds is segmented. The approximation budget is shared out evenly
// over the pieces still to do.
UnfoldOutcome approximate_failed_pieces(const Mesh& mesh, const Net& tabu_net, const std::vector<int>& piece_overlaps,
                                        const UnfoldPolicyOptions& options, std::vector<std::string>& notes,
                                        std::vector<PieceOutcome>& tally) {
  UnfoldOutcome out;
  out.net = tabu_net;
  if (out.net.positions.empty()) out.net.positions = mesh.positions;
  std::vector<int> failing;  // the pieces Tabu left overlapping, in order (its exact per-piece counts)
  long failing_faces = 0;
  for (int k = 0; k < static_cast<int>(piece_overlaps.size()); ++k)
    if (piece_overlaps[k] > 0) {
      failing.push_back(k);
      failing_faces += static_cast<long>(tabu_net.pieces[k].faces.size());
    }
  const bool timed = options.approx_time_limit > 0.0;
  const double w0 = WorkClock::now();
  bool segmented = false;
  int approximated_pieces = 0;
  double worst = -1.0;
  for (std::size_t k = 0; k < failing.size(); ++k) {
    const int piece = failing[k];
    const std::string label = tabu_net.pieces.size() > 1  // failing is a subset of the pieces
                                  ? "piece " + std::to_string(piece + 1) + " (" +
                                        std::to_string(tabu_net.pieces[piece].faces.size()) + " faces): "
                                  : "";
    const SubMesh sub = extract_faces(mesh, tabu_net.pieces[piece].faces);
    const Topology sub_topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
    const double budget = timed ? (options.approx_time_limit - work_seconds_since(w0)) / double(failing.size() - k) : 0.0;
    // Progress names the piece among those to do, so a many-part model shows how far it is.
    UnfoldPolicyOptions piece_options = options;
    if (options.progress && failing.size() > 1)
      piece_options.progress = [&options, k, n = failing.size()](const std::string& stage, double fraction,
                                                                const std::string& detail) {
        options.progress("piece " + std::to_string(k + 1) + " of " + std::to_string(n) + " left by Tabu, " + stage,
                         fraction, detail);
      };
    UnfoldOutcome best;
    std::vector<std::string> piece_notes;
    const bool found = (!timed || budget > 0.0) &&
                       best_approximation(sub.mesh, sub_topo, piece_options, budget, best, piece_notes, out.iterations);
    for (const std::string& note : piece_notes) notes.push_back(label + note);
    if (!found) {
      const double left = timed ? (options.approx_time_limit - work_seconds_since(w0)) / double(failing.size() - k) : 0.0;
      const Net pieces = segment_piece(sub, sub_topo, tabu_net, options, left, failing_faces, label, notes);
      merge_piece_net(out.net, piece, sub, pieces);
      segmented = true;
      tally[piece].route = "segmentation";
      tally[piece].segments = static_cast<int>(pieces.pieces.size());
      tally[piece].overlap_free = true;
      continue;
    }
    tally[piece] = {tally[piece].faces, best.flow, true, best.approximated, best.hausdorff, 0};
    merge_piece_net(out.net, piece, sub, best.net);
    out.accumulated_overlaps += best.accumulated_overlaps;
    approximated_pieces += best.approximated;
    if (best.hausdorff > worst) {  // the summary names the route of the piece that moved most
      worst = best.hausdorff;
      out.flow = best.flow;
      out.step = best.step;
      out.steps = best.steps;
      out.hausdorff = best.hausdorff;
      out.net.method = best.net.method;
      out.net.approximation = best.net.approximation;
    }
  }
  out.overlap_free = true;
  out.net.overlaps = 0;
  out.approximated = approximated_pieces > 0;
  out.net.approximated = out.approximated;
  if (out.approximated && tabu_net.pieces.size() > 1) {
    // The distance of the whole approximated model to the input, not of one piece to its own.
    out.hausdorff = relative_hausdorff(mesh.positions, mesh.faces, out.net.positions, mesh.faces);
    out.net.approximation.hausdorff = out.hausdorff;
  }
  if (segmented) out.net.method = "segmentation";
  return out;
}

// Largest relative difference between a 2D edge of `net` and its 3D length (the net of `mesh` itself).
double max_length_error(const Mesh& mesh, const Net& net) {
  double worst = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const double l3 = (net.positions[mesh.faces[f][(k + 1) % 3]] - net.positions[mesh.faces[f][k]]).norm();
      const double l2 = (net.corners[f][(k + 1) % 3] - net.corners[f][k]).norm();
      if (l3 > 0.0) worst = std::max(worst, std::abs(l2 - l3) / l3);
    }
  return worst;
}

}  // namespace

const std::vector<std::string>& unfold_methods() {
  static const std::vector<std::string> methods = {"auto", "tabu", "ccf0", "ccf1", "ccf2", "cmcf", "iif", "enaf", "aef"};
  return methods;
}

UnfoldOutcome unfold_mesh(const Mesh& mesh, const Topology& topo, const UnfoldPolicyOptions& options) {
  const auto t0 = Clock::now();
  const double w0 = WorkClock::now();
  const std::string& method = options.method;
  if (std::find(unfold_methods().begin(), unfold_methods().end(), method) == unfold_methods().end())
    throw UsageError("unknown --method '" + method + "' (auto, tabu, ccf0, ccf1, ccf2, cmcf, iif, enaf, aef)");

  UnfoldOutcome out;
  if (method != "auto" && method != "tabu") {  // one flow, as asked
    if (!try_flow(mesh, topo, *flow_from_name(method), options, options.approx_time_limit, false, out))
      out.notes.push_back("no net found by " + method);
    out.seconds = seconds_since(t0);
    return out;
  }

  TabuOptions tabu = options.tabu;
  if (options.progress) tabu.progress = options.progress;
  // The flat faces are found either way (the seam figures count cuts across them); Tabu keeps them whole on request.
  std::shared_ptr<const FlatRegions> found = std::make_shared<FlatRegions>(find_flat_regions(mesh, topo, options.flat));
  std::shared_ptr<const FlatRegions> flat = options.keep_flat_faces && !found->empty() ? found : nullptr;
  tabu.flat = flat;
  // With flat faces kept whole, a quarter of the budget: the rest goes to freeing them where that is the only way;
  // and it gives up sooner when stuck (a fifth of the stall rule's iterations): where flat faces must be cut
  // (window reveals that cannot fold out of their wall) the locked run stalls, and the fallback solves it in seconds.
  if (flat && tabu.time_limit > 0) tabu.time_limit = options.tabu.time_limit / 4;
  if (flat && tabu.stall_factor > 0) tabu.stall_factor = std::max<long>(1, tabu.stall_factor / 5);
  TabuResult tabu_result = tabu_unfold(mesh, topo, tabu);
  std::vector<int> piece_overlaps = std::move(tabu_result.piece_overlaps);
  out = from_tabu(std::move(tabu_result));
  out.net.face_region = found->region;
  if (flat) {
    out.net.flat_length_error = flat->max_length_error;
    if (!out.overlap_free) {
      TabuOptions fallback = options.tabu;
      if (options.progress) fallback.progress = options.progress;
      if (fallback.time_limit > 0) fallback.time_limit = options.tabu.time_limit - work_seconds_since(w0);
      out.flat_faces_cut = free_flat_faces_where_needed(mesh, fallback, options.flat, options.polish_seams, out.net,
                                                         piece_overlaps, out.notes);
      out.overlap_free = out.net.overlaps == 0;
    }
  }
  if (options.polish_seams) {
    SeamPolishOptions polish;
    polish.flat = flat;
    polish.end_cost = options.cut_end_cost;
    polish.short_cut_cost = options.short_cut_cost;
    out.polish = polish_seams(mesh, topo, out.net, polish);
  }
  // The net states how far its lengths are from the model's: flattening a flat face changes its own edges by at
  // most max_length_error, but a sliver entered across a flattened edge can take more on its short side.
  if (flat) out.net.flat_length_error = std::max(flat->max_length_error, max_length_error(mesh, out.net));
  for (std::size_t k = 0; k < out.net.pieces.size(); ++k) {
    PieceOutcome p;
    p.faces = static_cast<int>(out.net.pieces[k].faces.size());
    p.overlap_free = k < piece_overlaps.size() ? piece_overlaps[k] == 0 : out.overlap_free;
    out.pieces.push_back(p);
  }
  if (out.overlap_free || (method == "tabu" && !options.exact)) {
    out.seconds = seconds_since(t0);
    return out;
  }
  out.notes.push_back("tabu: " + std::to_string(out.net.overlaps) + " overlaps left after " +
                      std::to_string(out.iterations) + " iterations");
  const Net tabu_net = out.net;
  if (options.exact) {  // segmentation: always buildable; the approximation budget is the segmentation's
    const double w_segment = WorkClock::now();
    if (out.net.positions.empty()) out.net.positions = mesh.positions;
    int failing = 0;
    long failing_faces = 0;
    for (const PieceOutcome& p : out.pieces)
      if (!p.overlap_free) {
        ++failing;
        failing_faces += p.faces;
      }
    int done = 0;
    for (std::size_t k = 0; k < tabu_net.pieces.size(); ++k) {
      if (out.pieces[k].overlap_free) continue;
      const double left = options.approx_time_limit > 0.0
                              ? (options.approx_time_limit - work_seconds_since(w_segment)) / double(failing - done++)
                              : 0.0;
      const std::string label = tabu_net.pieces.size() > 1 ? "piece " + std::to_string(k + 1) + " (" +
                                                                 std::to_string(tabu_net.pieces[k].faces.size()) +
                                                                 " faces): "
                                                           : "";
      const SubMesh sub = extract_faces(mesh, tabu_net.pieces[k].faces);
      const Topology sub_topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
      const Net pieces = segment_piece(sub, sub_topo, tabu_net, options, left, failing_faces, label, out.notes);
      merge_piece_net(out.net, static_cast<int>(k), sub, pieces);
      out.pieces[k] = {out.pieces[k].faces, "segmentation", true, false, 0.0, static_cast<int>(pieces.pieces.size())};
    }
    out.net.overlaps = 0;
    out.net.method = "segmentation";
    out.overlap_free = true;
    out.seconds = seconds_since(t0);
    return out;
  }
  UnfoldOutcome best = approximate_failed_pieces(mesh, tabu_net, piece_overlaps, options, out.notes, out.pieces);
  best.notes = std::move(out.notes);
  best.pieces = std::move(out.pieces);
  best.iterations += out.iterations;
  best.seconds = seconds_since(t0);
  return best;
}

}  // namespace flowfold
