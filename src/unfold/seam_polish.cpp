#include "unfold/seam_polish.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "unfold/cut_ends.h"
#include "unfold/overlap_index.h"
#include "unfold/predicates.h"
#include "unfold/unfold_tree.h"

namespace flowfold {

namespace {

// A cut edge as its first side (face, edge) with its cost.
struct CutEdge {
  double cost;
  int edge, x, kx;
};

class Polisher {
 public:
  Polisher(const Mesh& mesh, const Topology& topo, const Net& net, const SeamPolishOptions& options)
      : mesh_(mesh), topo_(topo), opt_(options), flat_(options.flat && !options.flat->empty() ? options.flat : nullptr),
        tree_(mesh, topo, net.parent, flat_) {
    const int n = mesh.num_faces();
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    tree_.restore_corners(all, net.corners);  // the bits that were counted overlap-free
    face_components(topo, component_);
    cell_ = mean_edge_length(mesh);
    if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = 1.0;
    index_ = std::make_unique<OverlapIndex>(all, tree_.all_corners(), component_, cell_);
    normal_.resize(n);
    for (int f = 0; f < n; ++f) {
      const Vec3 a = face_area_vector(mesh.positions, mesh.faces[f]);
      const double len = a.norm();
      normal_[f] = len > 0.0 ? Vec3(a / len) : Vec3::Zero();
    }
    const int nc = *std::max_element(component_.begin(), component_.end()) + 1;
    open_.assign(nc, 1);
    for (int f : index_->overlapping_faces()) open_[component_[f]] = 0;
    if (flat_)
      for (int f = 0; f < n; ++f)
        for (int k = 0; k < 3; ++k)
          if (flat_->locked[f][k] && !tree_.is_hinge(f, k)) open_[component_[f]] = 0;
    ends_ = cut_end_weights(mesh, topo, opt_.end_cost * cell_);
    ends_.degree.assign(mesh.positions.size(), 0);
    for (const Edge& e : topo_.edges)
      if (e.sides.size() == 2 && is_cut(e.sides[0][0], e.sides[0][1])) ++ends_.degree[e.v0], ++ends_.degree[e.v1];
    mark_.assign(n, 0);
    budget_ = opt_.max_faces_placed > 0 ? opt_.max_faces_placed : 40L * n;
  }

  SeamPolishResult run(Net& net) {
    SeamPolishResult r;
    r.cost_before = total_cost();
    for (int pass = 0; pass < opt_.passes && placed_ < budget_; ++pass) {
      bool changed = false;
      for (const CutEdge& c : cut_edges()) {
        if (placed_ >= budget_) break;
        if (tree_.is_hinge(c.x, c.kx)) continue;
        if (try_hinge(c)) {
          changed = true;
          ++r.swaps;
        }
      }
      if (!changed) break;
    }
    r.cost_after = total_cost();
    r.faces_placed = placed_;
    if (r.swaps > 0) {
      const Net polished = tree_.to_net(mesh_);
      net.parent = polished.parent;
      net.corners = polished.corners;
      net.pieces = polished.pieces;
    }
    return r;
  }

 private:
  double cost(int f, int k) const {
    const int g = topo_.neighbor[f][k];
    const double len = (mesh_.corner(f, (k + 1) % 3) - mesh_.corner(f, k)).norm();
    const double shortness = std::max(0.0, 1.0 - len / (opt_.short_cut_length * cell_));
    return seam_cost(len, normal_[f], normal_[g]) + opt_.short_cut_cost * cell_ * shortness;
  }

  // A glued edge, as polishing sees it: manifold, not a hinge, not inside a flat region (a closed cut).
  bool is_cut(int f, int k) const {
    const int g = topo_.neighbor[f][k];
    return g >= 0 && !tree_.is_hinge(f, k) && !(flat_ && flat_->same_region(f, g));
  }

  double total_cost() const {
    double sum = 0.0;
    for (const Edge& e : topo_.edges) {
      if (e.sides.size() != 2) continue;
      const auto [f, k] = e.sides[0];
      if (is_cut(f, k)) sum += cost(f, k);
    }
    return sum + ends_.total();
  }

  // The cut edges of the open pieces, costliest first (ties in edge order).
  std::vector<CutEdge> cut_edges() const {
    std::vector<CutEdge> out;
    for (int e = 0; e < topo_.num_edges(); ++e) {
      const Edge& edge = topo_.edges[e];
      if (edge.sides.size() != 2) continue;
      const auto [f, k] = edge.sides[0];
      if (!open_[component_[f]] || !is_cut(f, k)) continue;
      out.push_back({cost(f, k), e, f, k});
    }
    std::sort(out.begin(), out.end(), [](const CutEdge& a, const CutEdge& b) {
      return std::tie(b.cost, a.edge) < std::tie(a.cost, b.edge);
    });
    return out;
  }

  // The tree edges on the cycle that hinging x–y closes (each as the face below it), or empty when the path is
  // longer than max_cycle.
  std::vector<int> cycle(int x, int y) {
    ++stamp_;
    std::vector<int> up_x, up_y;
    for (int a = x; a >= 0 && static_cast<int>(up_x.size()) <= opt_.max_cycle; a = tree_.parent(a)) {
      mark_[a] = stamp_;
      up_x.push_back(a);
    }
    int lca = -1;
    for (int a = y; a >= 0 && static_cast<int>(up_y.size()) <= opt_.max_cycle; a = tree_.parent(a)) {
      if (mark_[a] == stamp_) {
        lca = a;
        break;
      }
      up_y.push_back(a);
    }
    if (lca < 0) return {};
    std::vector<int> out = up_y;
    for (int a : up_x) {
      if (a == lca) break;
      out.push_back(a);
    }
    return out;
  }

  // How the cost of cut ends changes when edge (fc, kc) is hinged and edge (fa, ka) cut: the first's
  // vertices lose a cut edge, the second's gain one.
  double end_change(int fc, int kc, int fa, int ka) const {
    const std::array<int, 4> v = {mesh_.faces[fc][kc], mesh_.faces[fc][(kc + 1) % 3], mesh_.faces[fa][ka],
                                  mesh_.faces[fa][(ka + 1) % 3]};
    constexpr std::array<int, 4> step = {-1, -1, 1, 1};
    double change = 0.0;
    for (int i = 0; i < 4; ++i) {
      bool seen = false;
      int net = 0;
      for (int j = 0; j < 4; ++j) {
        seen |= j < i && v[j] == v[i];
        if (v[j] == v[i]) net += step[j];
      }
      if (seen || net == 0) continue;
      const int deg = ends_.degree[v[i]];
      change += ends_.cost(v[i], deg + net) - ends_.cost(v[i], deg);
    }
    return change;
  }

  void move_ends(int fc, int kc, int fa, int ka) {
    --ends_.degree[mesh_.faces[fc][kc]], --ends_.degree[mesh_.faces[fc][(kc + 1) % 3]];
    ++ends_.degree[mesh_.faces[fa][ka]], ++ends_.degree[mesh_.faces[fa][(ka + 1) % 3]];
  }

  // Hinges the cut edge c and cuts the tree edge of its cycle that lowers the cost most (the edges' costs and
  // their ends') whose side then overlaps nothing.
  bool try_hinge(const CutEdge& c) {
    const int y = topo_.neighbor[c.x][c.kx];
    std::vector<std::pair<double, int>> cuts;
    for (int a : cycle(c.x, y)) {
      const int k = tree_.parent_edge(a);
      if (flat_ && flat_->locked[a][k]) continue;
      const double change = cost(a, k) - c.cost + end_change(c.x, c.kx, a, k);
      if (change < -1e-9 * c.cost) cuts.emplace_back(change, a);
    }
    std::sort(cuts.begin(), cuts.end());
    if (static_cast<int>(cuts.size()) > opt_.cuts_tried) cuts.resize(opt_.cuts_tried);
    for (const auto& [change, a] : cuts) {
      const int ka = tree_.parent_edge(a);
      const auto& side = tree_.split(a);
      auto clear_of_rest = [&](int g, const Corners2& corners) {
        ++placed_;
        return index_->count_one(g, corners, [&](int h) { return tree_.in_side(h); }) == 0;
      };
      // Cutting x's or y's own link is a move of that face onto the other (UnfoldTree's swaps cut between them).
      const int mover_edge = a == c.x ? c.kx : a == y ? topo_.neighbor_edge[c.x][c.kx] : -1;
      const bool clear = mover_edge >= 0 ? tree_.place_split_until(mover_edge, placed_corners_, clear_of_rest)
                                         : tree_.place_swap_until(c.x, c.kx, placed_corners_, clear_of_rest);
      if (!clear) continue;
      if (!rigid(side.faces)) continue;
      index_->update(side.faces, placed_corners_);
      move_ends(c.x, c.kx, a, ka);
      if (mover_edge >= 0)
        tree_.commit_split(mover_edge, placed_corners_);
      else
        tree_.commit_swap(c.x, c.kx, placed_corners_);
      return true;
    }
    return false;
  }

  // Whether the side, at its new corners, still overlaps nothing of itself. It moved rigidly, but re-placed from
  // another face its corners may differ in the last bits, and faces that touched exactly (a vertex, an edge)
  // then overlap by a hair.
  // Sweep over the side's boxes along x: O(s log s + close pairs), independent of the mesh's size.
  bool rigid(const std::vector<int>& faces) const {
    const size_t s = faces.size();
    std::vector<std::array<double, 4>> box(s);  // x0, x1, y0, y1
    std::vector<int> order(s);
    for (size_t i = 0; i < s; ++i) {
      const Corners2& c = placed_corners_[i];
      box[i] = {std::min({c[0].x(), c[1].x(), c[2].x()}), std::max({c[0].x(), c[1].x(), c[2].x()}),
                std::min({c[0].y(), c[1].y(), c[2].y()}), std::max({c[0].y(), c[1].y(), c[2].y()})};
      order[i] = static_cast<int>(i);
    }
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::tie(box[a][0], a) < std::tie(box[b][0], b); });
    for (size_t i = 0; i < s; ++i)
      for (size_t j = i + 1; j < s && box[order[j]][0] <= box[order[i]][1]; ++j) {
        const int a = order[i], b = order[j];
        if (box[a][2] > box[b][3] || box[b][2] > box[a][3]) continue;
        if (triangles_overlap(placed_corners_[a], placed_corners_[b])) return false;
      }
    return true;
  }

  const Mesh& mesh_;
  const Topology& topo_;
  const SeamPolishOptions& opt_;
  std::shared_ptr<const FlatRegions> flat_;
  UnfoldTree tree_;
  std::unique_ptr<OverlapIndex> index_;
  std::vector<int> component_;
  std::vector<Vec3> normal_;
  std::vector<char> open_;  // per component: overlap-free with its flat regions whole
  CutEnds ends_;  // what the cuts' ends cost, and the cut edges at each vertex
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  std::vector<Corners2> placed_corners_;
  double cell_ = 1.0;
  long placed_ = 0, budget_ = 0;
};

}  // namespace

double seam_cost(double length, const Vec3& n1, const Vec3& n2) {
  const double c = std::clamp(n1.dot(n2), -1.0, 1.0);  // cos of the bend
  const double flatness = std::max(0.0, c);            // cos² of the bend, 0 from a right angle on
  return length * (1.0 + 3.0 * flatness * flatness);
}

SeamPolishResult polish_seams(const Mesh& mesh, const Topology& topo, Net& net, const SeamPolishOptions& options) {
  if (mesh.num_faces() == 0) return {};
  Polisher p(mesh, topo, net, options);
  return p.run(net);
}

}  // namespace flowfold
