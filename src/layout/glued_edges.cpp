#include "layout/glued_edges.h"

#include <algorithm>
#include <cmath>

namespace flowfold {

namespace {

class GluedEdgeFinder {
 public:
  GluedEdgeFinder(const Net& net, const Topology& topo, const NetEdges& edges, const std::vector<int>& piece_of,
                  const GluedEdgeOptions& options)
      : net_(net), topo_(topo), edges_(edges), piece_of_(piece_of), opt_(options) {}

  GluedEdges run() {
    out_.glued_of.assign(topo_.edges.size(), -1);
    out_.closed.assign(topo_.edges.size(), 0);
    find_closed();
    link_collinear();
    number();
    return std::move(out_);
  }

 private:
  int half(const EdgeSide& s) const { return 3 * s.face + s.k; }
  Vec2 start(const EdgeSide& s) const { return net_.corners[s.face][s.k]; }
  Vec2 end(const EdgeSide& s) const { return net_.corners[s.face][(s.k + 1) % 3]; }
  int edge_of(const EdgeSide& s) const { return topo_.face_edge[s.face][s.k]; }
  bool open_cut(int e) const { return edges_.role[e] == EdgeRole::CutPair && !out_.closed[e]; }
  bool on_outline(int e) const { return edges_.role[e] == EdgeRole::Boundary || open_cut(e); }

  /// The other side of a cut pair's side.
  EdgeSide twin(const EdgeSide& s) const {
    const auto& sides = topo_.edges[edge_of(s)].sides;
    const EdgeSide a{sides[0][0], sides[0][1]}, b{sides[1][0], sides[1][1]};
    return a == s ? b : a;
  }

  void find_closed() {
    // Tolerance per piece from its bounding-box diagonal.
    std::vector<double> tol(net_.pieces.size(), 0);
    for (size_t p = 0; p < net_.pieces.size(); ++p) {
      Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
      for (int f : net_.pieces[p].faces)
        for (const Vec2& c : net_.corners[f]) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
      tol[p] = opt_.closed_tolerance * (net_.pieces[p].faces.empty() ? 0.0 : (hi - lo).norm());
    }
    for (size_t e = 0; e < topo_.edges.size(); ++e) {
      if (edges_.role[e] != EdgeRole::CutPair) continue;
      const auto& sides = topo_.edges[e].sides;
      const EdgeSide a{sides[0][0], sides[0][1]}, b{sides[1][0], sides[1][1]};
      const int p = piece_of_[a.face];
      if (p != piece_of_[b.face]) continue;
      // The sides run in opposite directions: a's start is b's end.
      if ((start(a) - end(b)).norm() <= tol[p] && (end(a) - start(b)).norm() <= tol[p]) {
        out_.closed[e] = 1;
        ++out_.closed_cuts;
      }
    }
  }

  /// The outline side after `s` at its end vertex: turn about that vertex through the faces joined there
  /// by hinges and closed cuts (laid out edge to edge) until an edge on the outline. {-1, 0} if none.
  EdgeSide next_outline(const EdgeSide& s) const {
    EdgeSide at{s.face, (s.k + 1) % 3};  // the edge of s.face that leaves the vertex
    for (size_t guard = 0; guard <= topo_.edges.size(); ++guard) {
      if (on_outline(edge_of(at))) return at;
      const int n = topo_.neighbor[at.face][at.k];
      if (n < 0) return {-1, 0};
      // Across the shared edge, neighbour edge j arrives at the vertex; the one after it leaves it.
      at = {n, (topo_.neighbor_edge[at.face][at.k] + 1) % 3};
    }
    return {-1, 0};
  }

  bool collinear(const EdgeSide& x, const EdgeSide& y) const {
    const Vec2 u = end(x) - start(x), v = end(y) - start(y);
    const double lu = u.norm(), lv = v.norm();
    if (!(lu > 0 && lv > 0)) return false;
    return u.dot(v) > 0 && std::abs(u.x() * v.y() - u.y() * v.x()) <= opt_.collinear_tolerance * lu * lv;
  }

  void link_collinear() {
    next_.assign(3 * net_.num_faces(), -1);
    prev_.assign(3 * net_.num_faces(), -1);
    for (int f = 0; f < net_.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const EdgeSide s{f, k};
        if (!open_cut(edge_of(s))) continue;
        const EdgeSide n = next_outline(s);
        if (n.face < 0 || !open_cut(edge_of(n)) || edge_of(n) == edge_of(s) || !collinear(s, n)) continue;
        // The other side must run on as well, the other way round: twin(n) then twin(s), straight on.
        const EdgeSide tn = twin(n), ts = twin(s);
        if (!(next_outline(tn) == ts) || !collinear(tn, ts)) continue;
        next_[half(s)] = half(n);
        prev_[half(n)] = half(s);
      }
  }

  void number() {
    for (const NetPiece& piece : net_.pieces)
      for (int f : piece.faces)
        for (int k = 0; k < 3; ++k) {
          const int e = topo_.face_edge[f][k];
          if (!open_cut(e) || out_.glued_of[e] >= 0) continue;
          // Back to the first member of the chain (a loop of collinear edges cannot close; guard anyway).
          int h = 3 * f + k;
          for (size_t guard = 0; prev_[h] >= 0 && prev_[h] != 3 * f + k && guard < next_.size(); ++guard) h = prev_[h];
          GluedEdge g;
          for (int x = h, guard = 0; x >= 0 && guard < static_cast<int>(next_.size()); x = next_[x], ++guard) {
            const EdgeSide s{x / 3, x % 3};
            if (out_.glued_of[edge_of(s)] >= 0) break;  // back at the start of a loop
            out_.glued_of[edge_of(s)] = static_cast<int>(out_.glued.size());
            g.edges.push_back(edge_of(s));
            g.sides[0].push_back(s);
          }
          for (auto it = g.sides[0].rbegin(); it != g.sides[0].rend(); ++it) g.sides[1].push_back(twin(*it));
          for (int side = 0; side < 2; ++side)
            g.base[side] = {start(g.sides[side].front()), end(g.sides[side].back())};
          out_.merged += static_cast<int>(g.edges.size()) - 1;
          out_.glued.push_back(std::move(g));
        }
  }

  const Net& net_;
  const Topology& topo_;
  const NetEdges& edges_;
  const std::vector<int>& piece_of_;
  const GluedEdgeOptions& opt_;
  GluedEdges out_;
  std::vector<int> next_, prev_;  // per half edge 3f + k: the collinear member after / before it, -1 for none
};

}  // namespace

GluedEdges find_glued_edges(const Net& net, const Topology& topo, const NetEdges& edges,
                            const std::vector<int>& piece_of, const GluedEdgeOptions& options) {
  return GluedEdgeFinder(net, topo, edges, piece_of, options).run();
}

}  // namespace flowfold
