#pragma once
// Tabu Unfolding (Zawallich 2023, paper §3.2): resolve the overlaps of an unfold tree by moves that
// re-attach a face (with what hangs off it) to another dual neighbour, with a tabu list against undoing
// recent moves and a reroot at a random face every iteration. Every connected component is its own piece.
//
// Reproducibility: same mesh + options → same result, however the run stops: time_limit is spent on the
// WorkClock (core/work_clock.h: seconds of counted work, not of the wall), so a run cut off by it stops at the
// same iteration on any machine under any load. The multilevel start's coarse run follows the same rule.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/progress.h"
#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/flat_regions.h"
#include "unfold/initial_tree.h"
#include "unfold/net.h"

namespace flowfold {

/// Start trees (unfold/initial_tree.h): the paper's Steepest Edge, breadth-first, or our greedy growth
/// (kGreedy also tries Steepest Edge along the same direction and starts from whichever overlaps less).
enum class StartTree { kSteepestEdge, kBreadthFirst, kGreedy };

struct TabuOptions {
  std::uint64_t seed = 1;
  double time_limit = 60.0;      ///< seconds of WorkClock (counted work, about a second on the wall); <= 0: none
  long max_iterations = 0;       ///< 0: no limit
  StartTree start = StartTree::kSteepestEdge;
  GreedyOrder greedy_order = GreedyOrder::kAcross;  ///< with kGreedy
  /// With kGreedy: each restart of a piece grows its fresh tree in the other order (kAcross <-> kSweep), so a
  /// piece that one order makes hard gets the other (neither order is best on every piece).
  bool alternate_order = false;
  /// With kGreedy, in the first start tree: each piece that is a closed sphere (Euler characteristic 2) of at least
  /// this many faces, and that Steepest Edge does not unfold, takes the multilevel start's tree
  /// (unfold/multilevel_start.h; the coarse levels share a quarter of time_limit). 0 = off.
  long multilevel_min_faces = 0;
  /// With multilevel_min_faces: pieces of any topology (open, many boundaries, genus > 0) take the multilevel
  /// start too, not only closed spheres.
  bool multilevel_any_topology = false;
  /// Start from this tree instead (parent per face, a dual forest), e.g. the previous step's net.
  std::vector<int> start_parent;
  /// Our additions to the paper's Tabu (all off = plain Tabu as the paper describes it):
  int start_trials = 1;          ///< Steepest Edge directions tried at the start; the one with fewest overlaps wins
  int climb_limit = 0;           ///< nodes tried per climb towards the root; 0 = up to the root (paper)
  long restart_after = 0;        ///< iterations without a new best of the run before a fresh start; 0 = never
  /// Also restart after restart_factor · n iterations without a new best, n the faces of the pieces that still
  /// overlap. A restart gives those pieces a fresh start tree (new direction); solved pieces keep their nets, and
  /// the best net seen is kept. 0 = never.
  double restart_factor = 0.0;
  long clear_after = 0;          ///< iterations without a new best before the tabu list is cleared; 0 = 10·m
  /// Try the nodes of the climb in order of the size of the side a move there re-places (cheapest first)
  /// instead of from the face upwards; the same moves are tried, the first improving one is usually
  /// found after placing far fewer faces. false = the paper's order.
  bool cheap_first = false;
  /// Skip a node of the climb whose side cannot beat the best move found so far: a move there changes the
  /// count by at least −(overlaps between the two sides), so with that ≤ −best nothing there can win.
  /// Exact: the same moves are chosen as without it (same iterations, same net), only fewer faces placed.
  bool skip_hopeless = false;
  /// Reroot at a random overlap partner g of the picked face f (not at a random face of the piece): then
  /// every node of the climb from f separates f from g, so every move tried can undo that overlap, and the
  /// climb is as long as the tree path between the two faces (usually far shorter than to a random root).
  bool root_at_partner = false;
  /// With root_at_partner: also try the faces around the 3D vertices f shares with its partner (off the
  /// climb's path), for improving moves only; the least bad move, when none improves, stays one of the path's
  /// (milder escapes made the search stagnate at 20 000 faces, docs/benchmarks.md).
  bool fan_moves = false;
  /// With root_at_partner: edge swaps at the vertices f shares with its partner, for improving moves only.
  /// Each cut edge x–y there becomes a hinge, and a tree edge on the cycle that closes is cut instead: one of
  /// the swap_depth nearest to x and to y on the tree path between them (cutting x's or y's own parent link
  /// is a fan move). Tried among the climb's and fan's moves, in the same cheapest-side-first order.
  /// It cuts the iterations 1.2-3x at every size, but each costs more: faster up to ~5 000 faces per piece,
  /// slower at 10 000 (docs/benchmarks.md, "Session 4"), so fast_tabu_options() uses it on pieces of at most
  /// swap_max_faces faces (0: on every piece).
  bool swap_moves = false;
  int swap_depth = 64;
  long swap_max_faces = 0;
  /// Only swaps whose cut lies on the climb from f, so it separates f from its partner as every climb move
  /// does (false: any cut within swap_depth; measured worse).
  bool swap_on_path = true;
  /// With root_at_partner: the share of iterations (percent) that reroot at a partner; the others reroot
  /// at a random face of the piece, as the paper does.
  int partner_percent = 100;
  /// Rebuild the piece's preorder after every reroot (O(n) per iteration), as before subtree sizes were
  /// kept up to date; the same moves either way, so this is only there to measure the difference.
  bool rebuild_order = false;
  /// Stall rule: stop when no piece's best overlap count has improved for stall_factor · n iterations, n the
  /// faces of the pieces that still overlap, and for at least stall_min_work of work (faces placed, plus 20
  /// an iteration: so fast small pieces get a fair chance). 0 = off. Counted, never read on the clock, so a
  /// run that stalls is the same on every machine and load (a floor of 2 s of wall clock made openscad's wing
  /// stall after 48 002 or 77 809 iterations in two runs, and print different sheets).
  long stall_factor = 0;
  long stall_min_work = 0;
  /// A worsening move (no improving one was found) that adds more than this many overlaps is not made; the
  /// iteration then changes nothing. 0 = every such move is made (the paper).
  int worsen_limit = 0;
  /// Once a neutral move (count unchanged) is in hand, the climb's search for an improving one skips sides of
  /// more than this many faces: they cost the most to split and place, and a neutral move is made anyway when
  /// none improves (without neutral moves Tabu stalls: docs/benchmarks.md, "Session 5"). 0 = no limit (the paper).
  long neutral_side_limit = 0;
  /// The limit above also applies once the move in hand adds at most this many overlaps (0: neutral moves
  /// only). At 2 (fast_tabu_options()): bumpy 20 480 1.45x faster, torus 19 722 1.4x from the sweep start,
  /// only the hand slower (docs/benchmarks.md, "Session 6"; from the old start the torus was slower, "Session 5").
  int side_limit_delta = 0;
  /// Search the candidates first for a move that adds at most this many overlaps, cutting off each side's
  /// placement once it is beyond that; only when there is none and some move was cut off, search again in full. From
  /// side_limit_delta up it picks the same moves as one search (same iterations and nets). The second passes
  /// cost more than the cut-offs save below ~5 000 faces (a few %), less above: bumpy 20 480 14 % fewer faces
  /// placed, 6 % faster (docs/benchmarks.md, "Session 7"). < 0: one search (the paper).
  int first_pass_delta = -1;
  /// Keep these flat regions whole (unfold/flat_regions.h, found on this mesh): every start tree is given their
  /// locked edges, no move cuts one, and each region is placed as one rigid polygon. Null: every triangle is free.
  std::shared_ptr<const FlatRegions> flat;
  ProgressCallback progress;     ///< called about 4 times a second with stage "tabu"
};

/// Options with our improvements switched on (the CLI default).
TabuOptions fast_tabu_options();

struct TabuResult {
  bool overlap_free = false;
  int overlaps = 0;              ///< overlapping pairs left in `net` (exact)
  long iterations = 0;
  double seconds = 0.0;
  int restarts = 0;
  int initial_overlaps = 0;      ///< of the start tree that was used
  bool multilevel = false;       ///< some piece's first start tree was the multilevel one (multilevel_min_faces)
  long faces_placed = 0;         ///< faces placed while evaluating candidate moves (the main cost; exact)
  long worsening_moves = 0;      ///< moves made that added overlaps (no improving move was found)
  long swaps = 0;                ///< edge swaps made (swap_moves)
  long worsening_added = 0;      ///< overlaps those moves added, in total
  int worst_move = 0;            ///< most overlaps one move added
  bool stalled = false;          ///< stopped by the stall rule (not by success or the budget)
  long longest_stall = 0;        ///< most iterations in a row without any piece's best improving (the last stretch included)
  Net net;                       ///< the best net seen (fewest overlaps); net.overlaps == overlaps
  std::vector<int> piece_overlaps;  ///< overlapping pairs left in each of net.pieces (same order; exact)
};

/// Runs Tabu Unfolding on every component of `mesh` until no overlap is left or the budget is spent.
/// \pre topo = build_topology(mesh); faces consistently oriented. \throw std::invalid_argument for a bad start_parent.
TabuResult tabu_unfold(const Mesh& mesh, const Topology& topo, const TabuOptions& options);

}  // namespace flowfold
