#include "approx/simplify_for_unfolding.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "approx/carried_tree.h"
#include "approx/hausdorff.h"
#include "approx/local_edits.h"
#include "core/clock.h"
#include "core/work_clock.h"
#include "unfold/net_check.h"
#include "unfold/net_overlap_index.h"
#include "unfold/tabu.h"

namespace flowfold {

namespace {

// The faces of `net` (a net of `mesh`) that overlap another face of their piece.
std::vector<int> overlapping_faces(const Mesh& mesh, const Net& net) {
  std::vector<int> faces = net_overlap_index(mesh, net).overlapping_faces();
  std::sort(faces.begin(), faces.end());
  return faces;
}

// One state of the route: the changed mesh, its Tabu net and its distance to the input.
struct State {
  Mesh mesh;
  Net net;
  int overlaps = 0;
  double hausdorff = 0.0;
  int round = 0;  ///< the round that made it (0: the input)
};

class Simplifier {
 public:
  Simplifier(const Mesh& input, const SimplifyForUnfoldingOptions& options)
      : input_(input), options_(options), t0_(Clock::now()), w0_(WorkClock::now()), diagonal_(bounding_box(input.positions).diagonal()) {}

  SimplifyForUnfoldingResult run() {
    result_.faces_before = input_.num_faces();
    State current{input_, {}, 0, 0.0, 0};
    unfold(current, build_topology(current.mesh.num_vertices(), current.mesh.faces), {}, 0,
           iterations(options_.first_max_iterations, options_.first_iterations_per_face, current.mesh));
    if (current.overlaps == 0) return finish(State{input_, std::move(current.net), 0, 0.0, 0});
    report(0, current);
    State best = current;
    for (int round = 1; round <= options_.max_rounds && !result_.clock_stopped; ++round) {
      if (out_of_time()) {
        stopped_by_clock("after " + std::to_string(round - 1) + " rounds");
        break;
      }
      // A change beyond the distance limit is tried again at half the strength, three times at most.
      State next = changed(current, 1.0);
      for (double strength = 0.5; next.hausdorff > options_.max_hausdorff && strength > 0.1; strength /= 2.0)
        next = changed(current, strength);
      if (next.hausdorff > options_.max_hausdorff) {
        result_.note = "distance limit reached (" + std::to_string(next.hausdorff) + " of the diagonal)";
        break;
      }
      result_.rounds = round;
      current = std::move(next);
      current.round = round;
      if (current.overlaps < best.overlaps) best = current;
      report(round, current);
      if (current.overlaps == 0) break;
      if (current.mesh.num_faces() <= options_.min_faces + 1) {  // a collapse removes 1 or 2 faces
        result_.note = "face floor reached (" + std::to_string(current.mesh.num_faces()) + " faces)";
        break;
      }
    }
    if (best.overlaps > 0 && result_.note.empty())
      result_.note = "round limit reached (" + std::to_string(options_.max_rounds) + " rounds)";
    return finish(std::move(best));
  }

 private:
  // The next state: around the overlapping faces, saddles made cones, vertices moved towards their neighbours and
  // short edges collapsed (local_edits.h), then unfolded from the previous tree carried over.
  State changed(const State& from, double strength) {
    const std::vector<int> region = vertex_ring_faces(from.mesh, overlapping_faces(from.mesh, from.net));
    Mesh smoothed = from.mesh;
    const Topology topo_before = build_topology(smoothed.num_vertices(), smoothed.faces);
    // No single change may move the surface by more than half the distance limit.
    const double max_move = 0.5 * strength * options_.max_hausdorff * diagonal_;
    if (options_.smooth_step > 0.0) smooth_vertices(smoothed, topo_before, region, strength * options_.smooth_step, max_move);
    if (options_.cone_step > 0.0) cone_saddles(smoothed, topo_before, region, strength * options_.cone_step, max_move);
    const int wanted = std::max(1, static_cast<int>(std::ceil(strength * options_.collapse_fraction * region.size())));
    CollapseResult edit = collapse_short_edges(smoothed, region, wanted, options_.min_faces, max_move);
    State next{std::move(edit.mesh), {}, 0, 0.0, 0};
    HausdorffOptions samples;
    samples.samples = options_.hausdorff_samples;
    next.hausdorff = distance_to_input(next.mesh, samples);
    if (next.hausdorff > options_.max_hausdorff) return next;
    const Topology topo = build_topology(next.mesh.num_vertices(), next.mesh.faces);
    unfold(next, topo, carried_tree(topo, edit.old_face, from.net.parent), result_.rounds + 1,
           iterations(options_.round_max_iterations, options_.round_iterations_per_face, next.mesh));
    return next;
  }

  // Tabu within `max_iterations`; the stall rule without its floor (the rounds' budgets are a few iterations
  // per face), and the clock is there only as the safety net: a run it ends is reported.
  void unfold(State& state, const Topology& topo, std::vector<int> start, int round, long max_iterations) {
    TabuOptions tabu = fast_tabu_options();
    tabu.seed = options_.seed + static_cast<std::uint64_t>(round);
    tabu.start_parent = std::move(start);
    tabu.max_iterations = max_iterations;
    tabu.stall_min_work = 0;
    tabu.time_limit = options_.time_limit > 0.0 ? std::max(1e-3, options_.time_limit - work_seconds_since(w0_)) : 0.0;
    TabuResult r = tabu_unfold(state.mesh, topo, tabu);
    result_.iterations += r.iterations;
    state.overlaps = r.overlaps;
    state.net = std::move(r.net);
    if (!r.overlap_free && !r.stalled && r.iterations < max_iterations)
      stopped_by_clock("in the Tabu run of round " + std::to_string(round) + ", after " + std::to_string(r.iterations) +
                       " of its " + std::to_string(max_iterations) + " iterations");
  }

  // An explicit budget, else per face (at least 100 iterations).
  static long iterations(long explicit_budget, double per_face, const Mesh& mesh) {
    if (explicit_budget > 0) return explicit_budget;
    return std::max(100L, std::lround(per_face * mesh.num_faces()));
  }

  bool out_of_time() const { return options_.time_limit > 0.0 && work_seconds_since(w0_) >= options_.time_limit; }

  void stopped_by_clock(const std::string& where) {
    result_.clock_stopped = true;
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3g", options_.time_limit);
    result_.note = "wall-clock safety limit of " + std::string(limit) + " s reached " + where +
                   ": the result depends on the machine's speed";
  }

  void report(int round, const State& s) const {
    if (!options_.progress) return;
    options_.progress("simplify", double(round) / options_.max_rounds,
                      "round " + std::to_string(round) + ": " + std::to_string(s.overlaps) + " overlaps, " +
                          std::to_string(s.mesh.num_faces()) + " faces, " + std::to_string(result_.iterations) +
                          " Tabu iterations in all");
  }

  SimplifyForUnfoldingResult finish(State best) {
    result_.found = best.overlaps == 0 && passes_check(best);
    result_.approximated = best.round > 0;
    result_.faces_after = best.mesh.num_faces();
    result_.hausdorff = best.hausdorff;
    result_.overlaps = best.overlaps;
    result_.mesh = std::move(best.mesh);
    result_.net = std::move(best.net);
    result_.net.method = result_.approximated ? "simplify" : result_.net.method;
    result_.net.approximated = result_.approximated;
    if (result_.approximated) result_.net.approximation = {"simplify", best.round, result_.rounds, best.hausdorff};
    result_.seconds = seconds_since(t0_);
    return std::move(result_);
  }

  // The independent checker's word on a net the route returns as found: lengths, orientation, tree, the exact
  // overlap count.
  bool passes_check(const State& s) {
    const NetCheck check = check_net(s.mesh, build_topology(s.mesh.num_vertices(), s.mesh.faces), s.net);
    if (!check.ok) result_.note = "net check failed: " + check.problems.front();
    return check.ok;
  }

  // The Hausdorff distance over the input's diagonal, without the paper's box alignment (approx/hausdorff.h): the
  // shape is not rescaled here, and one moved extreme vertex would rescale all of it.
  double distance_to_input(const Mesh& shape, const HausdorffOptions& samples) const {
    return hausdorff_distance(input_.positions, input_.faces, shape.positions, shape.faces, samples) / diagonal_;
  }

  const Mesh& input_;
  const SimplifyForUnfoldingOptions& options_;
  const Clock::time_point t0_;
  const double w0_;  // the budget is counted work (core/work_clock.h)
  const double diagonal_;
  SimplifyForUnfoldingResult result_;
};

}  // namespace

SimplifyForUnfoldingResult simplify_for_unfolding(const Mesh& mesh, const SimplifyForUnfoldingOptions& options) {
  return Simplifier(mesh, options).run();
}

}  // namespace flowfold
