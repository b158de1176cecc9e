#include "unfold/unfold_tree.h"

#include <stdexcept>

namespace flowfold {

UnfoldTree::UnfoldTree(const Mesh& mesh, const Topology& topo, const std::vector<int>& parent,
                       std::shared_ptr<const FlatRegions> flat)
    : mesh_(mesh), topo_(topo), placer_(flat) {
  const Net net = make_net(mesh, topo, parent, flat);  // validates the forest and places every face
  const int n = mesh.num_faces();
  parent_ = parent;
  parent_edge_.assign(n, -1);
  hinge_.assign(n, {0, 0, 0});
  for (int f = 0; f < n; ++f) {
    if (parent_[f] < 0) continue;
    const int k = shared_edge(topo, f, parent_[f]);
    parent_edge_[f] = k;
    hinge_[f][k] = 1;
    hinge_[parent_[f]][topo.neighbor_edge[f][k]] = 1;
  }
  corners_ = net.corners;
  frame_.resize(n);
  for (int f = 0; f < n; ++f)
    for (int k = 0; k < 3; ++k) frame_[f][k] = face_edge_frame(mesh, f, k);
  // Sizes and pieces from the net's pieces (parents first, so a reverse sweep sees children first).
  size_.assign(n, 1);
  piece_.assign(n, -1);
  for (const NetPiece& piece : net.pieces) {
    const int id = static_cast<int>(piece_faces_.size());
    piece_faces_.push_back(static_cast<int>(piece.faces.size()));
    for (int f : piece.faces) piece_[f] = id;
    for (auto it = piece.faces.rbegin(); it != piece.faces.rend(); ++it)
      if (parent_[*it] >= 0) size_[parent_[*it]] += size_[*it];
  }
  mark_.assign(n, 0);
  visit_.assign(n, 0);
  pos_.assign(n, -1);
}

void UnfoldTree::restore_corners(const std::vector<int>& faces, const std::vector<Corners2>& corners) {
  for (int f : faces) corners_[f] = corners[f];
}

void UnfoldTree::build_order(int r) {
  const int n = num_faces();
  if (static_cast<int>(tin_.size()) != n) tin_.assign(n, 0), tout_.assign(n, 0);
  preorder_.clear();
  // Iterative DFS: tin = preorder position, tout = one past the subtree's last position.
  std::vector<std::array<int, 2>> stack{{r, 0}};
  tin_[r] = 0;
  preorder_.push_back(r);
  while (!stack.empty()) {
    auto& [f, k] = stack.back();
    if (k == 3) {
      tout_[f] = static_cast<int>(preorder_.size());
      stack.pop_back();
      continue;
    }
    const int j = k++;
    if (!hinge_[f][j] || j == parent_edge_[f]) continue;
    const int g = topo_.neighbor[f][j];
    tin_[g] = static_cast<int>(preorder_.size());
    preorder_.push_back(g);
    stack.push_back({g, 0});
  }
  order_valid_ = true;
}

bool UnfoldTree::in_subtree(int q, int v) const {
  if (in_order(v) && in_order(q)) return tin_[v] <= tin_[q] && tin_[q] < tout_[v];
  for (int f = q; f >= 0; f = parent_[f])
    if (f == v) return true;
  return false;
}

void UnfoldTree::reroot(int r) { reroot_within(r, piece_size(r)); }

void UnfoldTree::reroot_within(int r, int total) {
  order_valid_ = false;
  // Walk r → root, turning each link around: the old parent becomes the child, and its new subtree is
  // everything but the old subtree of the face below it.
  int cur = r, new_parent = -1, new_edge = -1, below = 0;
  while (cur >= 0) {
    const int old_parent = parent_[cur];
    const int old_edge = parent_edge_[cur];
    parent_[cur] = new_parent;
    parent_edge_[cur] = new_edge;
    const int old_size = size_[cur];
    size_[cur] = total - below;
    below = old_size;
    if (old_parent < 0) break;
    new_parent = cur;
    new_edge = topo_.neighbor_edge[cur][old_edge];  // the hinge seen from the old parent
    cur = old_parent;
  }
}

const UnfoldTree::Split& UnfoldTree::split(int v) {
  split_.v = v;
  split_.faces.clear();
  ++stamp_;
  const int p = parent_[v];
  if (p < 0) {  // a root: nothing hangs above it, the whole piece is its subtree
    split_.moves_subtree = true;
    return split_;
  }
  if (in_order(v)) {
    // Subtree = preorder range [tin, tout), the rest = everything else of the piece.
    const int a = tin_[v], b = tout_[v], m = static_cast<int>(preorder_.size());
    split_.moves_subtree = b - a <= m - (b - a);
    auto take = [&](int i) {
      const int f = preorder_[i];
      mark_[f] = stamp_;
      pos_[f] = static_cast<int>(split_.faces.size());
      split_.faces.push_back(f);
    };
    if (split_.moves_subtree) {
      for (int i = a; i < b; ++i) take(i);
    } else {
      for (int i = 0; i < a; ++i) take(i);
      for (int i = b; i < m; ++i) take(i);
    }
    return split_;
  }
  // The sizes say which side is smaller; walk that side only, in the order the preorder would give.
  split_.moves_subtree = size_[v] <= piece_size(v) - size_[v];
  if (split_.moves_subtree) {
    collect_preorder(v, -1);
  } else {
    int root = p;
    while (parent_[root] >= 0) root = parent_[root];
    collect_preorder(root, v);
  }
  return split_;
}

void UnfoldTree::collect_preorder(int f, int skip) {
  auto take = [&](int g) {
    mark_[g] = stamp_;
    pos_[g] = static_cast<int>(split_.faces.size());
    split_.faces.push_back(g);
  };
  stack_.clear();
  stack_.push_back({f, 0});
  take(f);
  while (!stack_.empty()) {
    auto& [g, k] = stack_.back();
    if (k == 3) {
      stack_.pop_back();
      continue;
    }
    const int j = k++;
    if (!hinge_[g][j] || j == parent_edge_[g]) continue;
    const int c = topo_.neighbor[g][j];
    if (c == skip) continue;
    take(c);
    stack_.push_back({c, 0});
  }
}

void UnfoldTree::add_size_upwards(int f, int delta) {
  for (; f >= 0; f = parent_[f]) size_[f] += delta;
}

void UnfoldTree::place_split(int k, std::vector<Corners2>& out) const {
  place_split_until(k, out, [](int, const Corners2&) { return true; });
}

void UnfoldTree::unlink(int v) {
  const int k = parent_edge_[v];
  hinge_[v][k] = 0;
  hinge_[parent_[v]][topo_.neighbor_edge[v][k]] = 0;
  parent_[v] = -1;
  parent_edge_[v] = -1;
}

void UnfoldTree::link(int v, int k) {
  parent_[v] = topo_.neighbor[v][k];
  parent_edge_[v] = k;
  hinge_[v][k] = 1;
  hinge_[parent_[v]][topo_.neighbor_edge[v][k]] = 1;
}

void UnfoldTree::commit_split(int k, const std::vector<Corners2>& placed) {
  order_valid_ = false;
  const int v = split_.v;
  // v moves under q whichever side was re-placed: q is outside v's subtree, so the links stay a tree.
  add_size_upwards(parent_[v], -size_[v]);
  unlink(v);
  link(v, k);
  add_size_upwards(parent_[v], size_[v]);
  for (size_t i = 0; i < split_.faces.size(); ++i) corners_[split_.faces[i]] = placed[i];
}

void UnfoldTree::commit_swap(int x, int kx, const std::vector<Corners2>& placed) {
  order_valid_ = false;
  const int v = split_.v, y = topo_.neighbor[x][kx];
  const bool x_below = in_subtree_of_split(x);
  const int c = x_below ? x : y, other = x_below ? y : x;
  const int kc = x_below ? kx : topo_.neighbor_edge[x][kx];
  const int moved = size_[v];
  add_size_upwards(parent_[v], -moved);
  unlink(v);
  reroot_within(c, moved);
  link(c, kc);
  add_size_upwards(other, moved);
  for (size_t i = 0; i < split_.faces.size(); ++i) corners_[split_.faces[i]] = placed[i];
}

std::vector<int> UnfoldTree::reattach(int v, int k) {
  const int q = topo_.neighbor[v][k];
  if (parent_[v] < 0 || q < 0 || k == parent_edge_[v]) throw std::invalid_argument("reattach: not a move");
  // Collect the subtree by a walk over children.
  split_.v = v;
  split_.moves_subtree = true;
  split_.faces.clear();
  ++stamp_;
  split_.faces.push_back(v);
  for (size_t h = 0; h < split_.faces.size(); ++h) {
    const int f = split_.faces[h];
    mark_[f] = stamp_;
    pos_[f] = static_cast<int>(h);
    for (int j = 0; j < 3; ++j)
      if (hinge_[f][j] && j != parent_edge_[f]) split_.faces.push_back(topo_.neighbor[f][j]);
  }
  if (mark_[q] == stamp_) throw std::invalid_argument("reattach: new parent inside the subtree");
  std::vector<Corners2> placed;
  place_side_from(v, k, corners_[q], placed, [](int, const Corners2&) { return true; });
  commit_split(k, placed);
  return split_.faces;
}

Net UnfoldTree::to_net(const Mesh& mesh) const {
  const int n = num_faces();
  Net net;
  net.positions = mesh.positions;
  net.parent = parent_;
  net.corners = corners_;
  for (int r = 0; r < n; ++r) {
    if (parent_[r] >= 0) continue;
    NetPiece piece;
    piece.root = r;
    piece.faces.push_back(r);
    for (size_t h = 0; h < piece.faces.size(); ++h) {
      const int f = piece.faces[h];
      for (int k = 0; k < 3; ++k)
        if (hinge_[f][k] && k != parent_edge_[f]) piece.faces.push_back(topo_.neighbor[f][k]);
    }
    net.pieces.push_back(std::move(piece));
  }
  return net;
}

}  // namespace flowfold
