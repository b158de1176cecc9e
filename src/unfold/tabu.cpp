#include "unfold/tabu.h"

#include <chrono>
#include <climits>
#include <cmath>
#include <algorithm>
#include <deque>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/clock.h"
#include "core/work_clock.h"
#include "core/random.h"
#include "unfold/initial_tree.h"
#include "unfold/multilevel_start.h"
#include "unfold/overlap_index.h"
#include "unfold/placement.h"
#include "unfold/unfold_tree.h"

namespace flowfold {

namespace {

// The tabu list: the last m (face, old parent) pairs; a move of `face` back onto `old parent` is tabu.
class TabuList {
 public:
  explicit TabuList(size_t m) : m_(m) {}
  bool contains(int face, int parent) const {
    for (const auto& e : list_)
      if (e[0] == face && e[1] == parent) return true;
    return false;
  }
  void push(int face, int parent) {
    if (m_ == 0) return;
    list_.push_back({face, parent});
    if (list_.size() > m_) list_.pop_front();
  }
  void clear() { list_.clear(); }

 private:
  size_t m_;
  std::deque<std::array<int, 2>> list_;
};

// m = val · log_val(|F|) with val the mean valence of the dual graph (3 for closed triangle meshes).
size_t tabu_length(const Topology& topo) {
  long degree = 0;
  const int n = static_cast<int>(topo.neighbor.size());
  for (const auto& nb : topo.neighbor)
    for (int g : nb) degree += g >= 0;
  const double val = n > 0 ? static_cast<double>(degree) / n : 0.0;
  if (val <= 1.0 || n < 2) return 1;
  return static_cast<size_t>(std::max(1.0, std::round(val * std::log(static_cast<double>(n)) / std::log(val))));
}

class Solver {
 public:
  Solver(const Mesh& mesh, const Topology& topo, const TabuOptions& options)
      : mesh_(mesh), topo_(topo), opt_(options), rng_(options.seed), tabu_(tabu_length(topo)),
        cell_(mean_edge_length(mesh)) {
    face_components(topo, component_);
    int nc = 0;
    for (int c : component_) nc = std::max(nc, c + 1);
    comp_faces_.resize(nc);
    for (int f = 0; f < mesh.num_faces(); ++f) comp_faces_[component_[f]].push_back(f);
    all_faces_.resize(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) all_faces_[f] = f;
    if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = 1.0;
    if (opt_.fan_moves || opt_.swap_moves) {
      vertex_faces_.resize(mesh.num_vertices());
      for (int f = 0; f < mesh.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) vertex_faces_[mesh.faces[f][k]].push_back(f);
    }
    if (opt_.start == StartTree::kGreedy) {
      piece_counts_ = component_counts(mesh.faces, topo, component_, nc);
      piece_order_ = component_orders(piece_counts_, opt_.greedy_order);
    }
    on_path_.assign(mesh.num_faces(), 0);
    is_moved_.assign(mesh.num_faces(), 0);
    anc_.assign(mesh.num_faces(), 0);
    first_stamp_.assign(mesh.num_faces(), 0);
    first_pos_.assign(mesh.num_faces(), 0);
    clear_after_ = opt_.clear_after > 0 ? opt_.clear_after : 10 * static_cast<long>(tabu_length(topo));
    if (opt_.flat && !opt_.flat->empty()) {
      if (opt_.flat->num_faces() != mesh.num_faces()) throw std::invalid_argument("tabu_unfold: flat regions of another mesh");
      flat_ = opt_.flat;
    }
  }

  // What the stall rule's floor counts: faces placed, plus kWorkPerIteration for each iteration's own cost
  // (finding the partner, the climb, updating the overlap index). Measured with both cores busy: openscad's
  // wing at 150 faces, 6.5 faces placed an iteration, ran 55 000 iterations a second; a 40-face saddle fan,
  // 255 an iteration, 5 500: about 14 µs an iteration and 0.65 µs a face placed.
  static constexpr long kWorkPerIteration = 20;
  long stall_work(long iterations) const { return faces_placed_ + kWorkPerIteration * iterations; }
  // Seconds of WorkClock per unit of stall_work: the 0.65 µs a face placed took on the reference machine.
  static constexpr double kSecondsPerWork = 0.65e-6;
  // Charges the work done since the last charge to the WorkClock; returns the search's seconds so far.
  double charge_work(long iterations) {
    const long work = stall_work(iterations);
    WorkClock::charge(kSecondsPerWork * static_cast<double>(work - charged_work_));
    charged_work_ = work;
    return work_seconds_since(work_start_);
  }

  TabuResult run() {
    start_ = Clock::now();
    work_start_ = WorkClock::now();
    charged_work_ = stall_work(0);  // work before run() (none): counted from here
    TabuResult result;
    if (!opt_.start_parent.empty()) {
      if (static_cast<int>(opt_.start_parent.size()) != mesh_.num_faces())
        throw std::invalid_argument("tabu_unfold: start_parent has the wrong size");
      reset(opt_.start_parent);
    } else {
      start_fresh(std::max(1, opt_.start_trials));
    }
    result.initial_overlaps = index_->total();
    result.multilevel = multilevel_;
    best_total_ = INT_MAX;
    long iterations = 0, since_best = 0;
    int run_best = index_->total();
    auto next_report = start_;
    piece_best_ = piece_count_;
    long last_gain = 0;                 // iteration at which some piece's best count last fell
    long work_at_gain = 0;              // stall_work() then
    while (index_->total() > 0) {
      if (opt_.max_iterations > 0 && iterations >= opt_.max_iterations) break;
      const double spent = charge_work(iterations);
      if (opt_.time_limit > 0 && spent >= opt_.time_limit) break;
      if (opt_.stall_factor > 0 && iterations - last_gain >= opt_.stall_factor * overlapping_piece_faces_ &&
          stall_work(iterations) - work_at_gain >= opt_.stall_min_work) {
        result.stalled = true;
        break;
      }
      if (opt_.progress && Clock::now() >= next_report) {  // the wall clock only paces the progress line
        next_report = Clock::now() + std::chrono::milliseconds(250);
        const double frac = opt_.time_limit > 0 ? spent / opt_.time_limit
                            : opt_.max_iterations > 0 ? static_cast<double>(iterations) / opt_.max_iterations
                                                      : -1.0;
        opt_.progress("tabu", frac, "overlaps " + std::to_string(index_->total()));
      }
      ++iterations;
      const int c = iterate();
      if (piece_count_[c] < piece_best_[c]) {
        piece_best_[c] = piece_count_[c];
        result.longest_stall = std::max(result.longest_stall, iterations - 1 - last_gain);
        last_gain = iterations;
        work_at_gain = stall_work(iterations);
      }
      if (index_->total() < run_best) {
        run_best = index_->total();
        since_best = 0;
      } else {
        ++since_best;
      }
      if (since_best > 0 && since_best % clear_after_ == 0) tabu_.clear();
      // Never at 0 overlaps: the loop ends there (the factor rule alone would hold, with no faces overlapping).
      const bool restart = index_->total() > 0 &&
                           ((opt_.restart_after > 0 && since_best >= opt_.restart_after) ||
                            (opt_.restart_factor > 0 && since_best >= opt_.restart_factor * overlapping_piece_faces_));
      if (restart) {
        save_if_best();
        restart_overlapping_pieces();
        ++result.restarts;
        run_best = index_->total();
        since_best = 0;
      }
    }
    charge_work(iterations);
    result.longest_stall = std::max(result.longest_stall, iterations - last_gain);  // the last stretch too
    save_if_best();
    // Placed afresh for the pieces and parents, then given the saved corners back (bit for bit what was counted).
    result.net = make_net(mesh_, topo_, best_parent_, flat_);
    result.net.corners = best_corners_;
    result.overlaps = best_total_;
    result.net.overlaps = best_total_;
    result.net.method = "tabu";
    for (const NetPiece& piece : result.net.pieces) result.piece_overlaps.push_back(best_piece_count_[component_[piece.root]]);
    result.overlap_free = best_total_ == 0;
    result.iterations = iterations;
    result.faces_placed = faces_placed_;
    result.worsening_moves = worsening_moves_;
    result.swaps = swaps_made_;
    result.worsening_added = worsening_added_;
    result.worst_move = worst_move_;
    result.seconds = seconds_since_start(Clock::now());
    return result;
  }

 private:
  double seconds_since_start(Clock::time_point t) const {
    return std::chrono::duration<double>(t - start_).count();
  }

  // A new tree and overlap index for `parent`; the faces `kept` keep their corners from `kept_corners`.
  void reset(const std::vector<int>& parent, const std::vector<int>& kept = {},
             const std::vector<Corners2>& kept_corners = {}) {
    tree_ = std::make_unique<UnfoldTree>(mesh_, topo_, flat_ ? with_locked_edges(topo_, *flat_, parent) : parent, flat_);
    tree_->restore_corners(kept, kept_corners);
    index_ = std::make_unique<OverlapIndex>(all_faces_, tree_->all_corners(), component_, cell_);
    all_moved_ = true;
    tabu_.clear();
    // Overlaps per piece (pairs never cross pieces), then kept up to date move by move in iterate().
    piece_count_.assign(comp_faces_.size(), 0);
    for (int f : index_->overlapping_faces()) piece_count_[component_[f]] += index_->count(f);
    overlapping_piece_faces_ = 0;
    for (size_t c = 0; c < comp_faces_.size(); ++c) {
      piece_count_[c] /= 2;
      if (piece_count_[c] > 0) overlapping_piece_faces_ += static_cast<long>(comp_faces_[c].size());
    }
  }

  std::vector<int> start_tree() {
    if (opt_.start == StartTree::kBreadthFirst) return breadth_first_tree(mesh_, topo_);
    const Vec3 direction = random_direction(rng_);
    if (opt_.start != StartTree::kGreedy) return steepest_edge_tree(mesh_, topo_, direction);
    // Greedy growth (or the multilevel start on the first try), unless Steepest Edge along the same direction
    // does better (it often does on convex shapes, where it is overlap-free).
    std::vector<int> steepest = steepest_edge_tree(mesh_, topo_, direction);
    reset(steepest);
    const int steepest_count = index_->total();
    if (steepest_count == 0) return steepest;
    std::vector<int> greedy = greedy_tree(mesh_, topo_, direction, piece_order_);
    if (!started_) {
      started_ = true;
      // The pieces the multilevel start suits take its trees (whatever their counts), the others greedy growth.
      if (multilevel_pieces(greedy)) {
        multilevel_ = true;
        return greedy;
      }
    }
    reset(greedy);
    return index_->total() <= steepest_count ? greedy : steepest;
  }

  // Gives the multilevel start's tree (unfold/multilevel_start.h) to every piece of `parent` it suits: closed
  // spheres of at least multilevel_min_faces faces that still overlap in the tree the index holds (Steepest
  // Edge's). Returns whether any piece took one. Each coarse level gets a quarter of time_limit, shared out.
  bool multilevel_pieces(std::vector<int>& parent) {
    if (opt_.multilevel_min_faces <= 0) return false;
    std::vector<int> suited;
    for (size_t c = 0; c < comp_faces_.size(); ++c)
      if (static_cast<long>(comp_faces_[c].size()) >= opt_.multilevel_min_faces &&
          (opt_.multilevel_any_topology || piece_counts_[c].euler() == 2) && piece_count_[c] > 0)
        suited.push_back(static_cast<int>(c));
    TabuOptions coarse = opt_;
    coarse.start_parent.clear();
    coarse.flat = nullptr;  // the regions are the fine mesh's; the fine tree takes their locked edges in reset()
    if (opt_.time_limit > 0) coarse.time_limit = opt_.time_limit / 4 / std::max<size_t>(1, suited.size());
    coarse.progress = nullptr;
    if (opt_.progress)
      coarse.progress = [this](const std::string&, double fraction, const std::string& message) {
        opt_.progress("tabu", fraction < 0 ? fraction : fraction / 4, "coarse level, " + message);
      };
    bool any = false;
    for (int c : suited) {
      const std::vector<int>& faces = comp_faces_[c];
      const std::vector<int> tree = multilevel_piece_tree(mesh_, faces, coarse);
      if (tree.empty()) continue;
      for (size_t i = 0; i < faces.size(); ++i) parent[faces[i]] = tree[i];
      any = true;
    }
    return any;
  }

  // The start tree with the fewest overlaps out of `trials` (a breadth-first start is the same every time).
  void start_fresh(int trials) {
    if (opt_.start == StartTree::kBreadthFirst) trials = 1;
    std::vector<int> best;
    int best_count = INT_MAX;
    for (int t = 0; t < trials; ++t) {
      std::vector<int> parent = start_tree();
      if (trials == 1) {
        reset(parent);
        return;
      }
      reset(parent);
      if (index_->total() < best_count) {
        best_count = index_->total();
        best = std::move(parent);
      }
      if (best_count == 0) break;
    }
    reset(best);
  }

  // A fresh start tree for the pieces that still overlap; the others keep their nets, corners included.
  void restart_overlapping_pieces() {
    const std::vector<int> current = tree_->parents();
    const std::vector<Corners2> current_corners = tree_->all_corners();
    const std::vector<int> counts = piece_count_;
    if (opt_.alternate_order)
      for (size_t c = 0; c < piece_order_.size(); ++c)
        if (counts[c] > 0)
          piece_order_[c] = piece_order_[c] == GreedyOrder::kSweep ? GreedyOrder::kAcross : GreedyOrder::kSweep;
    start_fresh(std::max(1, opt_.start_trials));
    std::vector<int> parent = tree_->parents();
    std::vector<int> kept;
    for (int f = 0; f < static_cast<int>(parent.size()); ++f)
      if (counts[component_[f]] == 0) {
        parent[f] = current[f];
        kept.push_back(f);
      }
    if (!kept.empty()) reset(parent, kept, current_corners);
  }

  // Saves the current tree as the best one when it overlaps less: its parents, and the corners of the faces that
  // moved since the last save (copying the whole net each time was 4 % of a 20 000-face run).
  void save_if_best() {
    if (index_->total() >= best_total_) return;
    best_total_ = index_->total();
    best_parent_ = tree_->parents();
    if (all_moved_) {
      best_corners_ = tree_->all_corners();
      all_moved_ = false;
    } else {
      for (int f : moved_) best_corners_[f] = tree_->corners(f);
    }
    for (int f : moved_) is_moved_[f] = 0;
    moved_.clear();
    best_piece_count_ = piece_count_;
  }
  void note_moved(const std::vector<int>& faces) {
    if (all_moved_) return;
    for (int f : faces)
      if (!is_moved_[f]) {
        is_moved_[f] = 1;
        moved_.push_back(f);
      }
  }

  // One Tabu step on the piece of a random overlapping face; returns that piece.
  int iterate() {
    const auto& overlapping = index_->overlapping_faces();
    const int f = overlapping[rng_.below(overlapping.size())];
    const int piece = component_[f];
    const auto& comp = comp_faces_[component_[f]];
    // Reroot at a random face other than f, so f can move.
    int r = -1;
    const bool at_partner = opt_.root_at_partner &&
        (opt_.partner_percent >= 100 || rng_.below(100) < static_cast<std::uint64_t>(opt_.partner_percent));
    if (at_partner) {
      const auto& partners = index_->partners(f);  // never f itself, always in f's piece
      r = partners[rng_.below(partners.size())];
    } else {
      r = comp[rng_.below(comp.size())];
    }
    if (r == f && comp.size() > 1) r = comp[(static_cast<size_t>(std::find(comp.begin(), comp.end(), f) - comp.begin()) + 1) % comp.size()];
    tree_->reroot(r);
    if (opt_.rebuild_order) tree_->build_order(r);

    const bool swaps = opt_.swap_moves && (opt_.swap_max_faces <= 0 || static_cast<long>(comp.size()) <= opt_.swap_max_faces);
    collect_candidates(f, r, at_partner, swaps);
    split_v_ = -1;  // the tree was rerooted
    Move best;
    int blocked = 0;
    // First only the moves that add at most first_pass_delta; in full again only if one was cut off.
    pass_cap_ = opt_.first_pass_delta >= 0 ? opt_.first_pass_delta : INT_MAX;
    cut_off_ = false;
    search_candidates(best, blocked);
    pass_cap_ = INT_MAX;
    if (best.v < 0 && cut_off_) {  // cut_off_ stays false without a cap
      blocked = 0;
      search_candidates(best, blocked);
    }
    if (best.v < 0) {
      if (blocked > 0) tabu_.clear();  // every move was tabu
      return piece;
    }
    if (opt_.worsen_limit > 0 && best.delta > opt_.worsen_limit) return piece;
    if (best.delta > 0) {
      save_if_best();  // about to leave a local minimum
      ++worsening_moves_;
      worsening_added_ += best.delta;
      worst_move_ = std::max(worst_move_, best.delta);
    }
    make_move(best, piece);
    return piece;
  }

  struct Move {
    int delta = INT_MAX;  // change of the overlap count
    int v = -1;           // the face cut from its parent
    int k = -1;           // the new hinge: edge k of v, or of x for a swap
    int x = -1;           // -1: v moves onto its neighbour across k; else the swap x–neighbor[x][k]
  };

  struct Candidate {
    int v;          // the face a move cuts from its parent
    int x = -1;     // >= 0: an edge swap hinging x across its edge k
    int k = -1;
    bool off_path = false;  // a fan face or a swap: improving moves only
  };

  // Tries the candidates in order until the first move that lowers the count; the best move found goes to `best`.
  void search_candidates(Move& best, int& blocked) {
    for (size_t i = 0; i < candidates_.size(); ++i) {
      const Candidate& cand = candidates_[opt_.cheap_first ? keyed_[i][2] : static_cast<int>(i)];
      // With a neutral (or mild, side_limit_delta) move in hand, only sides up to neutral_side_limit are split.
      if (opt_.neutral_side_limit > 0 && best.delta <= opt_.side_limit_delta &&
          tree_->split_size(cand.v) > opt_.neutral_side_limit)
        continue;
      if (cand.x >= 0 ? try_swap(cand, best) : try_node(cand, best, blocked)) break;  // the first move that lowers the count
    }
  }

  // Splits at v, unless the last split was at v (the candidates of one face come one after the other).
  void split_at(int v) {
    if (v == split_v_) return;
    tree_->split(v);
    split_v_ = v;
    split_cross_ = -1;
  }
  // The overlaps across the last split's cut (counted once per split, and only when asked for).
  int cross_of_split() {
    if (split_cross_ < 0)
      split_cross_ = index_->cross_count(tree_->last_split().faces, [&](int g) { return tree_->in_side(g); });
    return split_cross_;
  }

  // Overlaps the last split's side would have with the rest at the place `place(visit)` puts it, counted face
  // by face as they are placed (outward from the new hinge); stops once the count exceeds stop_above, before
  // placing the rest of the side (the count is then > stop_above).
  template <class Place>
  long count_placed(long stop_above, Place&& place) {
    long count = 0;
    place([&](int g, const Corners2& c) {
      ++faces_placed_;
      count += index_->count_one(g, c, [&](int h) { return tree_->in_side(h); });
      return count <= stop_above;
    });
    return count;
  }

  // Edge swap `cand` (improving only): becomes `best` when it lowers the count by more. Returns whether it did.
  bool try_swap(const Candidate& cand, Move& best) {
    split_at(cand.v);
    const int old_cross = cross_of_split();
    const int bound = std::min(best.delta, 0);
    if (static_cast<long>(old_cross) + bound <= 0) return false;  // it cannot win
    const long stop_above = static_cast<long>(old_cross) + bound - 1;
    const long count = count_placed(stop_above, [&](auto&& visit) { tree_->place_swap_until(cand.x, cand.k, placed_, visit); });
    if (count > stop_above) return false;
    best = {static_cast<int>(count) - old_cross, cand.v, cand.k, cand.x};
    return true;
  }

  // The moves of face cand.v onto its other neighbours: the best of them becomes `best` if it beats it
  // (improving only for a fan face). Counts the tabu ones in `blocked`. Returns whether best now lowers the count.
  bool try_node(const Candidate& cand, Move& best, int& blocked) {
    const int v = cand.v;
    // Cut edges first (O(1) each): a split costs the smaller side, so only split where a move may exist;
    // the split's marks then tell which neighbours lie in v's subtree.
    int open[3], no = 0;
    for (int k = 0; k < 3; ++k)
      if (topo_.neighbor[v][k] >= 0 && !tree_->is_hinge(v, k)) open[no++] = k;
    if (no == 0) return false;
    split_at(v);
    int edges[3], ne = 0;
    for (int i = 0; i < no; ++i) {
      const int k = open[i], q = topo_.neighbor[v][k];
      if (tree_->in_subtree_of_split(q)) continue;
      if (tabu_.contains(v, q)) {
        ++blocked;
        continue;
      }
      edges[ne++] = k;
    }
    if (ne == 0) return false;
    const int old_cross = cross_of_split();
    // Fan faces (off the path) only offer improving moves; the least bad move stays one of the path's.
    auto to_beat = [&] { return cand.off_path ? std::min(best.delta, 0) : best.delta; };  // best changes below
    // delta >= -old_cross: with old_cross + to_beat() <= 0 no move at v is better than the best one.
    if (opt_.skip_hopeless && to_beat() != INT_MAX && static_cast<long>(old_cross) + to_beat() <= 0) return false;
    for (int i = 0; i < ne; ++i) {
      const int k = edges[i];
      const int bound = to_beat();
      // Stop placing as soon as the move cannot beat the best one.
      const long uncapped = bound == INT_MAX ? LONG_MAX : static_cast<long>(old_cross) + bound - 1;
      const long stop_above = pass_cap_ == INT_MAX ? uncapped : std::min(uncapped, static_cast<long>(old_cross) + pass_cap_);
      const long count = count_placed(stop_above, [&](auto&& visit) { tree_->place_split_until(k, placed_, visit); });
      if (count > stop_above && stop_above < uncapped) cut_off_ = true;  // a second pass could find this move
      const int delta = count > stop_above ? INT_MAX : static_cast<int>(count) - old_cross;
      if (delta < best.delta) best = {delta, v, k, -1};
    }
    return best.delta < 0;
  }

  void make_move(const Move& m, int piece) {
    split_v_ = -1;  // the tree changes
    const int old_parent = tree_->parent(m.v);
    const auto& side = tree_->split(m.v);
    if (m.x >= 0)
      tree_->place_swap_until(m.x, m.k, placed_, [](int, const Corners2&) { return true; });
    else
      tree_->place_split(m.k, placed_);
    const int before = index_->total();
    index_->update(side.faces, placed_);
    if (m.x >= 0) {
      tree_->commit_swap(m.x, m.k, placed_);
      ++swaps_made_;
    } else {
      tree_->commit_split(m.k, placed_);
    }
    note_moved(side.faces);
    tabu_.push(m.v, old_parent);
    // Only this piece's faces moved, so the change of the total is this piece's change.
    note_piece_change(piece, index_->total() - before);
  }

  // The nodes to try this iteration: the climb from f (to the root r, or climb_limit nodes), the faces around
  // the corners f shares with r (fan_moves), the edge swaps there (swap_moves); cheapest sides first with
  // cheap_first (ties keep that order).
  void collect_candidates(int f, int r, bool at_partner, bool swaps) {
    candidates_.clear();
    if (path_stamp_ >= UINT_MAX - 2) {  // after 2^31 iterations: start the marks afresh
      std::fill(on_path_.begin(), on_path_.end(), 0u);
      std::fill(first_stamp_.begin(), first_stamp_.end(), 0u);
      path_stamp_ = 0;
    }
    path_stamp_ += 2;
    int climbed = 0;
    for (int v = f; tree_->parent(v) >= 0; v = tree_->parent(v)) {
      if (opt_.climb_limit > 0 && climbed >= opt_.climb_limit) break;
      ++climbed;
      if (!locked(v)) candidates_.push_back({v});
      on_path_[v] = path_stamp_;
    }
    if (at_partner && (opt_.fan_moves || swaps)) {
      // The faces around the corners f shares with its partner r: most overlaps are local to such a vertex
      // (docs/benchmarks.md), and re-hinging there can undo them without being on the path from f to r.
      for (int a = 0; a < 3; ++a) {
        const int w = mesh_.faces[f][a];
        bool shared = false;
        for (int b = 0; b < 3; ++b) shared |= mesh_.faces[r][b] == w;
        if (!shared) continue;
        if (opt_.fan_moves)
          for (int x : vertex_faces_[w])
            if (on_path_[x] < path_stamp_ && tree_->parent(x) >= 0) {  // not on the path nor added yet
              on_path_[x] = path_stamp_ + 1;
              if (!locked(x)) candidates_.push_back({x, -1, -1, true});
            }
        if (swaps) collect_swaps_at(w);
      }
    }
    if (!opt_.cheap_first) return;
    // keyed_: (side size, first position of the same face, position), sorted: deterministic, ties keep the
    // order above, and the candidates of one face stay together so they share its split.
    keyed_.clear();
    const int m = static_cast<int>(candidates_.size());
    for (int i = 0; i < m; ++i) {
      const int v = candidates_[i].v;
      int first = i;  // without swaps every face is listed once
      if (swaps) {
        if (first_stamp_[v] != path_stamp_) {
          first_stamp_[v] = path_stamp_;
          first_pos_[v] = i;
        }
        first = first_pos_[v];
      }
      keyed_.push_back({tree_->split_size(v), first, i});
    }
    std::sort(keyed_.begin(), keyed_.end());
  }

  // Edge swaps at vertex w: each cut edge x–y around w (not tabu) made a hinge, with one tree edge cut on the
  // cycle that closes, among the swap_depth nearest to x and to y (x and y themselves are fan moves).
  void collect_swaps_at(int w) {
    for (int x : vertex_faces_[w])
      for (int k = 0; k < 3; ++k) {
        const int y = topo_.neighbor[x][k];
        if (y < 0 || tree_->is_hinge(x, k)) continue;
        if (mesh_.faces[x][k] != w && mesh_.faces[x][(k + 1) % 3] != w) continue;  // edge k does not end at w
        if (y < x) continue;  // y has the edge's corner w too: the edge is taken when x is the smaller face
        if (flat_ && flat_->same_region(x, y)) continue;  // a closed cut: the cycle is all locked
        if (tabu_.contains(x, y) || tabu_.contains(y, x)) continue;
        const int lca = lowest_common_ancestor(x, y);
        if (lca < 0) continue;
        for (int end : {x, y}) {
          if (end == lca) continue;  // the cycle comes down to it from the other end only
          int taken = 0;
          for (int a = tree_->parent(end); a >= 0 && a != lca && taken < opt_.swap_depth; a = tree_->parent(a), ++taken)
            if ((!opt_.swap_on_path || on_path_[a] == path_stamp_) && !locked(a)) candidates_.push_back({a, x, k, true});
        }
      }
  }

  // The lowest common ancestor of x and y, by walking up from both in turn (O(their distance to it));
  // -1 when the walks exceed a bound without meeting (the swap is then not tried).
  int lowest_common_ancestor(int x, int y) {
    if (anc_stamp_ >= UINT_MAX - 2) {
      std::fill(anc_.begin(), anc_.end(), 0u);
      anc_stamp_ = 0;
    }
    anc_stamp_ += 2;
    const unsigned mark_x = anc_stamp_, mark_y = anc_stamp_ + 1;
    anc_[x] = mark_x;
    if (anc_[y] == mark_x) return y;
    anc_[y] = mark_y;
    constexpr int kMaxSteps = 1 << 16;
    for (int step = 0; step < kMaxSteps; ++step) {
      const int px = tree_->parent(x), py = tree_->parent(y);
      if (px < 0 && py < 0) return -1;
      if (px >= 0) {
        x = px;
        if (anc_[x] == mark_y) return x;
        anc_[x] = mark_x;
      }
      if (py >= 0) {
        y = py;
        if (anc_[y] == mark_x) return y;
        anc_[y] = mark_y;
      }
    }
    return -1;
  }

  // Whether v's link to its parent is a locked edge of a flat region (never cut).
  bool locked(int v) const {
    const int k = tree_->parent_edge(v);
    return flat_ && k >= 0 && flat_->locked[v][k];
  }

  // Keeps the per-piece count and the faces of overlapping pieces up to date after a move in `piece`.
  void note_piece_change(int piece, int change) {
    const int was = piece_count_[piece];
    piece_count_[piece] += change;
    const long n = static_cast<long>(comp_faces_[piece].size());
    if (was > 0 && piece_count_[piece] == 0) overlapping_piece_faces_ -= n;
    if (was == 0 && piece_count_[piece] > 0) overlapping_piece_faces_ += n;
  }

  const Mesh& mesh_;
  const Topology& topo_;
  const TabuOptions& opt_;
  Rng rng_;
  TabuList tabu_;
  double cell_;
  std::shared_ptr<const FlatRegions> flat_;  // null without flat regions
  long clear_after_ = 1;
  bool started_ = false;     // a start tree was made (the multilevel start is tried for the first one only)
  bool multilevel_ = false;  // some piece's first start tree is the multilevel one
  std::vector<int> component_;
  std::vector<ComponentCounts> piece_counts_;  // vertices, edges, faces per piece (kGreedy)
  std::vector<GreedyOrder> piece_order_;       // greedy_tree's order per piece (kGreedy)
  std::vector<std::vector<int>> comp_faces_;
  std::vector<int> all_faces_;
  std::unique_ptr<UnfoldTree> tree_;
  std::unique_ptr<OverlapIndex> index_;
  std::vector<Corners2> placed_;
  std::vector<std::vector<int>> vertex_faces_;  // faces per vertex (fan_moves, swap_moves)
  std::vector<unsigned> on_path_;               // path_stamp_: on the climb; path_stamp_ + 1: a fan face added
  unsigned path_stamp_ = 0;
  std::vector<std::array<int, 3>> keyed_;      // cheap_first's sort keys
  std::vector<unsigned> first_stamp_;           // path_stamp_: first_pos_ holds the face's first candidate
  std::vector<int> first_pos_;
  int pass_cap_ = INT_MAX;                      // the first pass's cut-off (first_pass_delta), else INT_MAX
  bool cut_off_ = false;                        // the first pass cut a move off
  int split_v_ = -1, split_cross_ = 0;          // the last split's face (split_at), its overlaps across (-1: not counted)
  std::vector<Candidate> candidates_;           // in the order collected; keyed_[i][2] is the i-th to try
  std::vector<unsigned> anc_;                   // anc_stamp_ / + 1: passed by the walk up from x / y
  unsigned anc_stamp_ = 0;
  long swaps_made_ = 0;
  Clock::time_point start_;
  int best_total_ = INT_MAX;
  long faces_placed_ = 0;
  long charged_work_ = 0;     // stall_work() last charged to the WorkClock
  double work_start_ = 0.0;   // WorkClock::now() when run() began
  long worsening_moves_ = 0, worsening_added_ = 0;
  int worst_move_ = 0;
  std::vector<int> best_parent_;        // the best tree seen (fewest overlaps) ...
  std::vector<Corners2> best_corners_;  // ... and its corners
  std::vector<int> moved_;              // faces whose corners changed since the last save
  std::vector<char> is_moved_;
  bool all_moved_ = true;               // every face's (after a reset)
  std::vector<int> piece_count_;        // overlapping pairs per piece, now
  std::vector<int> piece_best_;         // fewest per piece so far (stall rule)
  std::vector<int> best_piece_count_;   // piece_count_ when the best tree was saved
  long overlapping_piece_faces_ = 0;    // faces of the pieces with piece_count_ > 0
};

}  // namespace

TabuOptions fast_tabu_options() {
  TabuOptions o;
  o.start = StartTree::kGreedy;
  // Sweep order on pieces with handles or boundaries, strips on spheres: torus 19 722 median 35.5 -> 8.8 s,
  // 9 760 5.4 -> 1.9 s; alternating on restarts saves regr01.obj's seed that stalled (docs/benchmarks.md, "Session 6").
  o.greedy_order = GreedyOrder::kByTopology;
  o.alternate_order = true;
  o.start_trials = 1;
  o.climb_limit = 0;
  o.restart_after = 0;
  // Torus 4 988 and 9 760: the seeds that took 10-30x the median iterations were cut 2-8x (docs/benchmarks.md).
  o.restart_factor = 1.0;
  o.cheap_first = true;
  o.skip_hopeless = true;
  o.root_at_partner = true;
  o.fan_moves = true;
  // Edge swaps on pieces up to 5 000 faces: 1.1-2x faster there (torus 4 988, hand, bunny, Wuson, openscad's
  // tardis), slower from 10 000 faces (docs/benchmarks.md, "Session 4").
  o.swap_moves = true;
  o.swap_max_faces = 5000;
  // Solved runs of the bench models went at most 2.2·n iterations without a gain (docs/benchmarks.md).
  o.stall_factor = 50;
  // About 1.3 s with both cores busy here (the wing at 150 faces: 75 000 iterations; the saddle fan: 7 300),
  // where the floor was 2 s of wall clock: counted, so that it is the same on every machine and load.
  o.stall_min_work = 2000000;
  // Torus 19 722: 3/5 -> 5/5 solved in 60 s; bumpy 20 480: 112 -> 90 s over 5 seeds (docs/benchmarks.md, "Session 5").
  o.neutral_side_limit = 500;
  // The limit also once the move in hand adds at most 2: bumpy 20 480 18.5 -> 12.7 s, torus 19 722 10.7 -> 7.4 s
  // (same runs, both cores busy), hand 0.17 -> 0.23 s (docs/benchmarks.md, "Session 6").
  o.side_limit_delta = 2;
  // Closed spheres from 8 000 faces start from the net of a quarter-size copy: bumpy 20 480 median 16.5 -> 9.4 s
  // over 9 seeds (docs/benchmarks.md, "Session 7"); at 5 120 faces it is about even (0.73 / 0.65 s).
  o.multilevel_min_faces = 8000;
  // The same moves with fewer faces placed at 20 000 faces: bumpy 20 480 393 -> 337 per iteration, 6 % faster.
  o.first_pass_delta = 5;
  return o;
}

TabuResult tabu_unfold(const Mesh& mesh, const Topology& topo, const TabuOptions& options) {
  if (mesh.num_faces() == 0) throw std::invalid_argument("tabu_unfold: no faces");
  Solver solver(mesh, topo, options);
  return solver.run();
}

}  // namespace flowfold
