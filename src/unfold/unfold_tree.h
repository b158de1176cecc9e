#pragma once
// The unfold tree of a mesh with the 2D corners of every face, kept up to date under moves.
// A move relinks face v (with everything hanging off it) from its parent to another dual neighbour q
// across v's edge k. Positions do not depend on the root, so a move may re-place either side of the cut:
// `split` finds the smaller side in time proportional to it, and only that side is re-placed.
// Face indices are mesh face indices; edge k of f runs from corner k to corner k+1 (mesh/topology.h).
#include <vector>

#include "mesh/mesh.h"
#include "mesh/topology.h"
#include "unfold/flat_regions.h"
#include "unfold/net.h"
#include "unfold/placement.h"

namespace flowfold {

class UnfoldTree {
 public:
  /// `parent` per face (-1 at each piece's root), a forest over dual edges; every face is placed.
  /// The mesh and topology must outlive the tree. With `flat`, each flat region is placed as one rigid polygon
  /// (\pre `parent` holds its locked edges, and moves never cut them). \throw std::invalid_argument for a bad forest.
  UnfoldTree(const Mesh& mesh, const Topology& topo, const std::vector<int>& parent,
             std::shared_ptr<const FlatRegions> flat = nullptr);

  int num_faces() const { return static_cast<int>(parent_.size()); }
  int parent(int f) const { return parent_[f]; }
  /// Edge of f (0..2) that hinges on its parent, -1 at a root.
  int parent_edge(int f) const { return parent_edge_[f]; }
  bool is_hinge(int f, int k) const { return hinge_[f][k] != 0; }
  const Corners2& corners(int f) const { return corners_[f]; }
  const std::vector<Corners2>& all_corners() const { return corners_; }
  const std::vector<int>& parents() const { return parent_; }
  const Topology& topology() const { return topo_; }

  /// Gives `faces` the corners they have in `corners` (indexed by face). \pre their parent links are the
  /// ones those corners were placed with (e.g. solved pieces kept across a rebuild: placed afresh along
  /// another chain of hinges, their corners could differ in the last bits, and exactly touching faces overlap).
  void restore_corners(const std::vector<int>& faces, const std::vector<Corners2>& corners);

  /// Makes r the root of its piece by reversing the parent links on its path; no face moves. O(depth of r).
  void reroot(int r);

  /// Faces in f's subtree (f included), kept up to date by reroot and moves in O(depth).
  int subtree_size(int f) const { return size_[f]; }
  /// Faces in f's piece.
  int piece_size(int f) const { return piece_faces_[piece_[f]]; }

  /// Preorder of r's piece from r (call after reroot(r)): until the next change of the tree, `in_subtree`
  /// answers from it in O(1) and `split` reads the side off it. O(piece). Optional: split and split_size
  /// give the same answers without it (from the subtree sizes, in O(|side|) and O(1)).
  void build_order(int r);
  /// Whether q lies in v's subtree (q == v included). O(1) with a current order, else O(depth of q).
  bool in_subtree(int q, int v) const;

  /// The smaller side of cutting v from its parent (v's subtree on a tie), and whether it is v's subtree
  /// (`moves_subtree`) or the rest of the piece. Faces come in preorder (children in edge order; the rest
  /// from the root, skipping v's subtree). Faces are marked so `in_side` answers in O(1) until the next
  /// split. O(|side|), plus O(depth of v) for the rest.
  struct Split {
    int v = -1;
    bool moves_subtree = true;
    std::vector<int> faces;
  };
  const Split& split(int v);
  /// The last split's result (valid until the next split or change of the tree).
  const Split& last_split() const { return split_; }
  /// |split(v).faces| without splitting, O(1); -1 at a root.
  int split_size(int v) const {
    if (parent_[v] < 0) return -1;
    const int sub = size_[v], rest = piece_size(v) - sub;
    return sub <= rest ? sub : rest;
  }
  bool in_side(int f) const { return mark_[f] == stamp_; }
  /// Whether q (a dual neighbour of the last split's v) lies in v's subtree, from the last split's marks.
  bool in_subtree_of_split(int q) const { return split_.moves_subtree ? in_side(q) : !in_side(q); }

  /// Corners the last split's side would have after relinking v across its edge k, in the order of
  /// split().faces. \pre edge k of v is not its hinge and neighbor[v][k] is not in v's subtree (it may be v's
  /// parent when the two share a second edge).
  void place_split(int k, std::vector<Corners2>& out) const;
  /// As place_split, but calls visit(f, corners) -> bool as each face is placed (outward from the new hinge)
  /// and stops early when it returns false (then `out` is incomplete). Returns whether all faces were placed.
  template <class Visit>
  bool place_split_until(int k, std::vector<Corners2>& out, Visit&& visit) const {
    const int v = split_.v;
    const int q = topo_.neighbor[v][k];
    if (split_.moves_subtree) return place_side_from(v, k, corners_[q], out, visit);  // v hinges on q, which stays
    return place_side_from(q, topo_.neighbor_edge[v][k], corners_[v], out, visit);     // q hinges on v, which stays
  }
  /// Commits the relink of the last split's v across its edge k with the corners from place_split.
  void commit_split(int k, const std::vector<Corners2>& placed);

  /// Edge swap: hinge x to y = neighbor[x][kx] (a cut edge now) and cut the last split's v from its parent,
  /// v on the tree path between x and y (so exactly one of x, y lies in v's subtree). Places the split's side
  /// where it would be after the swap, in the order of split().faces, with visit as for place_split_until.
  template <class Visit>
  bool place_swap_until(int x, int kx, std::vector<Corners2>& out, Visit&& visit) const {
    const int y = topo_.neighbor[x][kx];
    if (in_side(x)) return place_side_from(x, kx, corners_[y], out, visit);  // x's side hinges on y, which stays
    return place_side_from(y, topo_.neighbor_edge[x][kx], corners_[x], out, visit);
  }
  /// Commits that swap with the corners from place_swap_until: the one of x, y below v becomes the root of
  /// v's old subtree (the links on its path to v turn round) and hangs on the other. O(|side| + depth).
  void commit_swap(int x, int kx, const std::vector<Corners2>& placed);

  /// Relinks v (with its subtree) onto its neighbour across edge k and re-places the subtree only.
  /// Returns the moved faces. O(subtree). \pre as for place_split.
  std::vector<int> reattach(int v, int k);

  /// The current tree and corners as a Net (pieces rooted at the current roots, faces parents first).
  Net to_net(const Mesh& mesh) const;

 private:
  // Whether f is in the current preorder (which covers one piece only).
  bool in_order(int f) const {
    return order_valid_ && tin_[f] < static_cast<int>(preorder_.size()) && preorder_[tin_[f]] == f;
  }
  // Places the last split's side breadth-first from `start` hinged across its edge `start_edge` on `anchor`.
  template <class Visit>
  bool place_side_from(int start, int start_edge, const Corners2& anchor, std::vector<Corners2>& out,
                       Visit&& visit) const;
  // Makes r the root of its tree of `total` faces (reroot without the piece size, for a detached subtree).
  void reroot_within(int r, int total);
  void unlink(int v);
  void link(int v, int k);
  // Appends the preorder of f's subtree to split_, skipping the subtree of `skip` (-1: none).
  void collect_preorder(int f, int skip);
  // Adds `delta` to the subtree sizes of f and its ancestors.
  void add_size_upwards(int f, int delta);

  const Mesh& mesh_;
  const Topology& topo_;
  std::vector<int> parent_;
  std::vector<int> parent_edge_;
  std::vector<std::array<char, 3>> hinge_;
  std::vector<Corners2> corners_;
  std::vector<std::array<EdgeFrame, 3>> frame_;  // face_edge_frame per face and edge (placing is then 2D only)
  std::vector<int> size_;         // subtree size per face under the current roots
  std::vector<int> piece_;        // piece id per face (dual components; moves stay inside a piece)
  std::vector<int> piece_faces_;  // faces per piece
  std::vector<int> tin_, tout_, preorder_;
  std::vector<std::array<int, 2>> stack_;
  bool order_valid_ = false;
  // Scratch for split (mutable for place_split's traversal order).
  std::vector<unsigned> mark_;
  unsigned stamp_ = 0;
  Split split_;
  mutable std::vector<unsigned> visit_;
  mutable unsigned visit_stamp_ = 0;
  mutable std::vector<int> order_;
  mutable std::vector<int> pos_;
  mutable FlatPlacer placer_;  // rigid placement of flat regions (inactive without them)
};

// ---- template bodies ----

template <class Visit>
bool UnfoldTree::place_side_from(int start, int start_edge, const Corners2& anchor, std::vector<Corners2>& out,
                                 Visit&& visit) const {
  out.resize(split_.faces.size());
  order_.clear();
  ++visit_stamp_;
  placer_.begin();
  out[pos_[start]] = placer_.place(start, start_edge, place_child_on_hinge(topo_, start, start_edge, frame_[start][start_edge], anchor));
  visit_[start] = visit_stamp_;
  order_.push_back(start);
  if (!visit(start, out[pos_[start]])) return false;
  for (size_t h = 0; h < order_.size(); ++h) {
    const int f = order_[h];
    for (int k = 0; k < 3; ++k) {
      if (!hinge_[f][k]) continue;
      const int g = topo_.neighbor[f][k];
      if (mark_[g] != stamp_ || visit_[g] == visit_stamp_) continue;
      visit_[g] = visit_stamp_;
      const int kg = topo_.neighbor_edge[f][k];
      out[pos_[g]] = placer_.place(g, kg, place_child_on_hinge(topo_, g, kg, frame_[g][kg], out[pos_[f]]));
      order_.push_back(g);
      if (!visit(g, out[pos_[g]])) return false;
    }
  }
  return true;
}

}  // namespace flowfold
