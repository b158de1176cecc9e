#include "render/cutter_order.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <optional>

#include "render/point_index.h"

namespace flowfold {

namespace {

constexpr double kGain = 1e-9;  // mm: a move is taken only when it saves more than this (no cycling on ties)

double dist(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

Vec2 entry(const CutterStroke& s) { return s.points.front(); }
Vec2 exit_point(const CutterStroke& s) { return s.closed ? s.points.front() : s.points.back(); }

CutterTool tool_of(FoldKind kind) {
  return kind == FoldKind::Mountain ? CutterTool::Mountain
         : kind == FoldKind::Valley ? CutterTool::Valley
                                    : CutterTool::Tab;
}

/// What the ordering moves around: a stroke (or a piece's run of strokes) by where it starts and ends.
struct Node {
  Vec2 in, out;
  int id = 0;
  bool reversed = false;
};

/// Cost of the link into position i of `seq` (from `start` at i = 0).
Vec2 before(const std::vector<Node>& seq, size_t i, const Vec2& start) { return i == 0 ? start : seq[i - 1].out; }

/// 2-opt for an open path from a fixed start: reversing seq[i..j] (each node flipped) changes two links only.
bool two_opt(std::vector<Node>& seq, const Vec2& start, long long& budget) {
  bool improved = false;
  const size_t n = seq.size();
  for (size_t i = 0; i < n && budget > 0; ++i)
    for (size_t j = i; j < n && budget > 0; ++j, --budget) {
      const Vec2 a = before(seq, i, start);
      const double old_cost = dist(a, seq[i].in) + (j + 1 < n ? dist(seq[j].out, seq[j + 1].in) : 0.0);
      const double new_cost = dist(a, seq[j].out) + (j + 1 < n ? dist(seq[i].in, seq[j + 1].in) : 0.0);
      if (new_cost < old_cost - kGain) {
        std::reverse(seq.begin() + static_cast<long>(i), seq.begin() + static_cast<long>(j) + 1);
        for (size_t k = i; k <= j; ++k) {
          std::swap(seq[k].in, seq[k].out);
          seq[k].reversed = !seq[k].reversed;
        }
        improved = true;
      }
    }
  return improved;
}

/// Or-opt: moves a block of 1 to 3 consecutive nodes to another gap (reversed too when `reverse` allows).
bool or_opt(std::vector<Node>& seq, const Vec2& start, bool reverse, long long& budget) {
  bool improved = false;
  for (size_t len = 1; len <= 3; ++len)
    for (size_t i = 0; i + len <= seq.size() && budget > 0; ++i) {
      const size_t n = seq.size(), last = i + len - 1;
      const Vec2 p = before(seq, i, start);
      const bool has_next = last + 1 < n;
      const double removed = dist(p, seq[i].in) + (has_next ? dist(seq[last].out, seq[last + 1].in) - dist(p, seq[last + 1].in) : 0.0);
      double best = removed - kGain;
      std::optional<std::pair<size_t, bool>> move;  // gap, reversed
      for (size_t g = 0; g <= n; ++g, --budget) {
        if (g >= i && g <= last + 1) continue;
        const Vec2 x = before(seq, g, start);
        const bool has_y = g < n;
        const Vec2 y = has_y ? seq[g].in : Vec2(0, 0);
        const double base = has_y ? dist(x, y) : 0.0;
        const double fwd = dist(x, seq[i].in) + (has_y ? dist(seq[last].out, y) : 0.0) - base;
        if (fwd < best) best = fwd, move = {g, false};
        if (reverse) {
          const double rev = dist(x, seq[last].out) + (has_y ? dist(seq[i].in, y) : 0.0) - base;
          if (rev < best) best = rev, move = {g, true};
        }
      }
      if (!move) continue;
      std::vector<Node> block(seq.begin() + static_cast<long>(i), seq.begin() + static_cast<long>(last) + 1);
      if (move->second) {
        std::reverse(block.begin(), block.end());
        for (Node& b : block) std::swap(b.in, b.out), b.reversed = !b.reversed;
      }
      const size_t g = move->first;
      seq.erase(seq.begin() + static_cast<long>(i), seq.begin() + static_cast<long>(last) + 1);
      const size_t at = g > last ? g - len : g;
      seq.insert(seq.begin() + static_cast<long>(at), block.begin(), block.end());
      improved = true;
    }
  return improved;
}

/// The corner of a closed stroke nearest to `p` (and `q` after it, when given): where it is best entered.
size_t best_corner(const CutterStroke& s, const Vec2& p, const Vec2* q) {
  size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < s.points.size(); ++k) {
    const double c = dist(p, s.points[k]) + (q ? dist(s.points[k], *q) : 0.0);
    if (c < best_cost - kGain) best_cost = c, best = k;
  }
  return best;
}

void enter_at(CutterStroke& s, size_t k) {
  std::rotate(s.points.begin(), s.points.begin() + static_cast<long>(k), s.points.end());
}

/// Re-enters every closed stroke at the corner that is cheapest between its neighbours. True when one moved.
bool best_entries(std::vector<CutterStroke>& seq, const Vec2& start) {
  bool moved = false;
  for (size_t i = 0; i < seq.size(); ++i) {
    if (!seq[i].closed) continue;
    const Vec2 p = i == 0 ? start : exit_point(seq[i - 1]);
    const Vec2 next = i + 1 < seq.size() ? entry(seq[i + 1]) : Vec2(0, 0);
    const Vec2* q = i + 1 < seq.size() ? &next : nullptr;
    const size_t k = best_corner(seq[i], p, q);
    if (k != 0) {
      const double old_cost = dist(p, seq[i].points[0]) + (q ? dist(seq[i].points[0], *q) : 0.0);
      const double new_cost = dist(p, seq[i].points[k]) + (q ? dist(seq[i].points[k], *q) : 0.0);
      if (new_cost < old_cost - kGain) enter_at(seq[i], k), moved = true;
    }
  }
  return moved;
}

/// Distance from `p` to where `s` is best entered, and turns `s` to start there.
double nearest_entry(const CutterStroke& s, const Vec2& p) {
  if (s.closed) return dist(p, s.points[best_corner(s, p, nullptr)]);
  return std::min(dist(p, s.points.front()), dist(p, s.points.back()));
}
void turn_towards(CutterStroke& s, const Vec2& p) {
  if (s.closed) enter_at(s, best_corner(s, p, nullptr));
  else if (dist(p, s.points.back()) < dist(p, s.points.front()) - kGain) std::reverse(s.points.begin(), s.points.end());
}

constexpr long long kBudget = 200'000'000;  // link evaluations per stage: bounds a stage of thousands of strokes

std::vector<Node> nodes_of(const std::vector<CutterStroke>& seq) {
  std::vector<Node> nodes;
  for (size_t i = 0; i < seq.size(); ++i) nodes.push_back({entry(seq[i]), exit_point(seq[i]), static_cast<int>(i), false});
  return nodes;
}

/// 2-opt, Or-opt and loop entries in turn until none of them gains.
void improve(std::vector<CutterStroke>& seq, const Vec2& start) {
  long long budget = kBudget;
  for (int round = 0; round < 100 && budget > 0; ++round) {
    std::vector<Node> nodes = nodes_of(seq);
    bool changed = two_opt(nodes, start, budget);
    changed = or_opt(nodes, start, true, budget) || changed;
    std::vector<CutterStroke> next;
    next.reserve(seq.size());
    for (const Node& n : nodes) {
      next.push_back(std::move(seq[n.id]));
      if (n.reversed && !next.back().closed) std::reverse(next.back().points.begin(), next.back().points.end());
    }
    seq = std::move(next);
    changed = best_entries(seq, start) || changed;
    if (!changed) break;
  }
}

/// Orders one stage's strokes from `pos` (moved to where the stage ends): greedy nearest neighbour, each
/// stroke entered at its nearer end (a loop at its nearest corner), then improve().
std::vector<CutterStroke> order_stage(std::vector<CutterStroke> items, Vec2& pos) {
  const Vec2 start = pos;
  std::vector<CutterStroke> seq;
  std::vector<bool> taken(items.size(), false);
  for (size_t step = 0; step < items.size(); ++step) {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < items.size(); ++i)
      if (!taken[i]) {
        const double d = nearest_entry(items[i], pos);
        if (d < best_d - kGain) best_d = d, best = i;
      }
    taken[best] = true;
    turn_towards(items[best], pos);
    pos = exit_point(items[best]);
    seq.push_back(std::move(items[best]));
  }
  if (seq.size() > 1) improve(seq, start);
  if (!seq.empty()) pos = exit_point(seq.back());
  return seq;
}

/// One piece's strokes in the order they must run: its folds (by kind when tools are grouped), inner cuts,
/// open chains, the outline.
struct PieceStages {
  std::array<std::vector<CutterStroke>, 6> stage;
  bool empty() const {
    return std::all_of(stage.begin(), stage.end(), [](const auto& s) { return s.empty(); });
  }
  /// How near `p` the piece's first stage can be entered.
  double distance_from(const Vec2& p) const {
    for (const auto& s : stage)
      if (!s.empty()) {
        double d = std::numeric_limits<double>::infinity();
        for (const CutterStroke& x : s) d = std::min(d, nearest_entry(x, p));
        return d;
      }
    return std::numeric_limits<double>::infinity();
  }
};

/// A piece's folds run as one stage (any kind after any: least travel) or one stage per kind (fewest tool
/// changes: at most three per piece).
size_t stage_of(CutterTool tool, bool group_tools) {
  if (!group_tools) return 0;
  return tool == CutterTool::Mountain ? 0 : tool == CutterTool::Valley ? 1 : 2;
}

/// Pieces in greedy nearest order, each run stage by stage; then whole pieces moved by Or-opt (no reversal:
/// a piece's outline stays last), and loops re-entered between their final neighbours.
std::vector<CutterStroke> order_pieces(std::vector<PieceStages> pieces, const Vec2& start) {
  std::vector<std::vector<CutterStroke>> runs;
  std::vector<bool> taken(pieces.size(), false);
  Vec2 pos = start;
  for (size_t step = 0; step < pieces.size(); ++step) {
    size_t best = 0;
    bool found = false;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < pieces.size(); ++i)
      if (!taken[i]) {
        const double d = pieces[i].distance_from(pos);
        if (!found || d < best_d - kGain) best_d = d, best = i, found = true;
      }
    taken[best] = true;
    std::vector<CutterStroke> run;
    for (auto& s : pieces[best].stage)
      for (CutterStroke& x : order_stage(std::move(s), pos)) run.push_back(std::move(x));
    runs.push_back(std::move(run));
  }
  std::vector<Node> nodes;
  for (size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].empty()) nodes.push_back({entry(runs[i].front()), exit_point(runs[i].back()), static_cast<int>(i), false});
  long long budget = kBudget;
  for (int round = 0; round < 100 && budget > 0 && or_opt(nodes, start, false, budget); ++round) {
  }
  std::vector<CutterStroke> seq;
  for (const Node& n : nodes)
    for (CutterStroke& x : runs[n.id]) seq.push_back(std::move(x));
  for (int round = 0; round < 10 && best_entries(seq, start); ++round) {
  }
  return seq;
}

}  // namespace

std::vector<CutterStroke> join_segments(const std::vector<Segment>& segments) {
  PointIndex pts;
  struct Edge {
    int a, b;
    bool real;
  };
  std::vector<Edge> edges;
  for (const Segment& s : segments) {
    const int a = pts.insert(s.a), b = pts.insert(s.b);
    if (a != b) edges.push_back({a, b, true});
  }
  const int n = pts.size();
  std::vector<std::vector<int>> adj(n);
  for (size_t e = 0; e < edges.size(); ++e) {
    adj[edges[e].a].push_back(static_cast<int>(e));
    adj[edges[e].b].push_back(static_cast<int>(e));
  }
  // Connected parts; in each, pair its odd points (in index order) by virtual edges, so every part has an
  // Euler circuit; the circuit cut at its virtual edges gives the fewest polylines.
  std::vector<int> comp(n, -1);
  std::vector<std::vector<int>> members;
  for (int s = 0; s < n; ++s) {
    if (comp[s] >= 0 || adj[s].empty()) continue;
    members.emplace_back();
    std::vector<int> stack = {s};
    comp[s] = static_cast<int>(members.size()) - 1;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      members.back().push_back(v);
      for (int e : adj[v]) {
        const int w = edges[e].a == v ? edges[e].b : edges[e].a;
        if (comp[w] < 0) comp[w] = comp[s], stack.push_back(w);
      }
    }
    std::sort(members.back().begin(), members.back().end());
  }
  for (const auto& m : members) {
    int pending = -1;
    for (int v : m)
      if (adj[v].size() % 2 == 1) {
        if (pending < 0) {
          pending = v;
        } else {
          edges.push_back({pending, v, false});
          adj[pending].push_back(static_cast<int>(edges.size()) - 1);
          adj[v].push_back(static_cast<int>(edges.size()) - 1);
          pending = -1;
        }
      }
  }
  std::vector<bool> used(edges.size(), false);
  std::vector<size_t> next(n, 0);
  std::vector<CutterStroke> out;
  for (const auto& m : members) {
    // Hierholzer from the part's first point: (point, edge arrived by) in circuit order.
    std::vector<std::pair<int, int>> stack = {{m.front(), -1}}, circuit;
    while (!stack.empty()) {
      const int v = stack.back().first;
      while (next[v] < adj[v].size() && used[adj[v][next[v]]]) ++next[v];
      if (next[v] == adj[v].size()) {
        circuit.push_back(stack.back());
        stack.pop_back();
        continue;
      }
      const int e = adj[v][next[v]];
      used[e] = true;
      stack.push_back({edges[e].a == v ? edges[e].b : edges[e].a, e});
    }
    std::reverse(circuit.begin(), circuit.end());  // circuit[0] is the start, circuit[k].second leads into it
    // Start right after a virtual edge, when there is one, so no polyline wraps around the circuit's start.
    size_t first = 0;
    for (size_t k = 1; k < circuit.size(); ++k)
      if (!edges[circuit[k].second].real) {
        first = k;
        break;
      }
    const bool has_virtual = first > 0;
    const size_t len = circuit.size() - 1;  // edges in the circuit
    CutterStroke cur;
    cur.points.push_back(pts[circuit[first].first]);
    for (size_t step = 1; step <= len; ++step) {
      const size_t k = (first + step - 1) % len + 1;  // the circuit's k-th edge leads into circuit[k]
      const auto& [v, e] = circuit[k];
      if (edges[e].real) {
        cur.points.push_back(pts[v]);
      } else {
        if (cur.points.size() > 1) out.push_back(std::move(cur));
        cur = CutterStroke();
        cur.points.push_back(pts[v]);
      }
    }
    if (cur.points.size() > 1) {
      if (!has_virtual && cur.points.size() > 3) {
        cur.points.pop_back();  // back at the start: a closed polyline
        cur.closed = true;
      }
      out.push_back(std::move(cur));
    }
  }
  return out;
}

CutterPlan plan_cutter_page(const Page& page, const CutterOptions& options) {
  CutterPaths paths = cutter_paths(page, options);
  CutterPlan plan;
  plan.start = Vec2(0, page.height);
  auto perforated = [&](FoldKind k) { return fold_action(options, k) == FoldAction::Perforate; };
  if (!options.order_paths) {
    for (const ScoreLine& s : paths.scores)
      plan.strokes.push_back({{s.line.a, s.line.b}, false, tool_of(s.kind), perforated(s.kind), s.piece});
    for (auto* group : {&paths.inner, &paths.open, &paths.outer})
      for (CutterPath& p : *group) plan.strokes.push_back({std::move(p.points), p.closed, CutterTool::Cut, false, p.piece});
  } else {
    // Per piece (in page order of first appearance; -1 collects what no face claims) and kind, the folds
    // joined into polylines; then the piece's cuts.
    std::map<int, size_t> slot;
    std::vector<PieceStages> pieces;
    auto piece_stages = [&](int piece) -> PieceStages& {
      auto [it, added] = slot.emplace(piece, pieces.size());
      if (added) pieces.emplace_back();
      return pieces[it->second];
    };
    std::map<std::pair<int, int>, std::vector<Segment>> folds;  // (piece, kind) -> segments in page order
    std::vector<std::pair<int, int>> fold_order;
    for (const ScoreLine& s : paths.scores) {
      const std::pair<int, int> k{s.piece, static_cast<int>(s.kind)};
      if (!folds.count(k)) fold_order.push_back(k);
      folds[k].push_back(s.line);
      piece_stages(s.piece);
    }
    for (const auto& k : fold_order) {
      const FoldKind kind = static_cast<FoldKind>(k.second);
      for (CutterStroke& st : join_segments(folds[k])) {
        st.tool = tool_of(kind);
        st.perforated = perforated(kind);
        st.piece = k.first;
        piece_stages(k.first).stage[stage_of(st.tool, options.group_tools)].push_back(std::move(st));
      }
    }
    const std::array<std::vector<CutterPath>*, 3> cuts = {&paths.inner, &paths.open, &paths.outer};
    for (size_t g = 0; g < cuts.size(); ++g)
      for (CutterPath& p : *cuts[g])
        piece_stages(p.piece).stage[3 + g].push_back({std::move(p.points), p.closed, CutterTool::Cut, false, p.piece});
    plan.strokes = order_pieces(std::move(pieces), plan.start);
  }
  plan.pen_up_mm = pen_up_travel(plan.strokes, plan.start, options.perforation);
  return plan;
}

double pen_up_travel(const std::vector<CutterStroke>& strokes, const Vec2& start,
                     const std::vector<double>& perforation) {
  double travel = 0;
  Vec2 pos = start;
  for (const CutterStroke& s : strokes) {
    if (s.points.empty()) continue;
    if (s.perforated && !perforation.empty()) {
      for (const auto& dash : dash_polyline(s.points, s.closed, perforation)) {
        travel += dist(pos, dash.front());
        pos = dash.back();
      }
    } else {
      travel += dist(pos, s.points.front());
      pos = exit_point(s);
    }
  }
  return travel;
}

std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& points, bool closed,
                                             const std::vector<double>& pattern) {
  std::vector<Vec2> pts = points;
  if (closed && !pts.empty()) pts.push_back(points.front());
  std::vector<double> on_off = pattern;
  if (on_off.size() % 2 == 1) on_off.insert(on_off.end(), pattern.begin(), pattern.end());  // as SVG repeats an odd list
  double period = 0;
  for (double d : on_off) period += d;
  if (on_off.empty() || !(period > 0) || pts.size() < 2) return {pts};
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> cur = {pts[0]};
  size_t k = 0;
  double left = on_off[0];  // of the current on or off piece
  bool on = true;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i], b = pts[i + 1];
    const double len = dist(a, b);
    if (len <= 0) continue;
    double t = 0;
    while (len - t > left) {
      t += left;
      const Vec2 p = a + (b - a) * (t / len);
      if (on) {
        cur.push_back(p);
        out.push_back(std::move(cur));
        cur.clear();
      } else {
        cur = {p};
      }
      on = !on;
      k = (k + 1) % on_off.size();
      left = on_off[k];
    }
    left -= len - t;
    if (on) cur.push_back(b);
  }
  if (on && cur.size() > 1) out.push_back(std::move(cur));
  return out;
}

int hpgl_pen(CutterTool tool) {
  switch (tool) {
    case CutterTool::Cut: return 1;
    case CutterTool::Mountain: return 2;
    case CutterTool::Valley: return 3;
    case CutterTool::Tab: return 4;
  }
  return 1;
}

}  // namespace flowfold
