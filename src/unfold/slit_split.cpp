#include "unfold/slit_split.h"

#include <algorithm>

namespace flowfold {

namespace {

bool has_corner(const Triangle& t, int v) { return t[0] == v || t[1] == v || t[2] == v; }

// The faces of the subtree rooted at `top`, over the piece's `faces` (parents before children).
std::vector<char> subtree(const Net& net, const std::vector<int>& faces, int top) {
  std::vector<char> in(net.num_faces(), 0);
  in[top] = 1;
  for (int f : faces)
    if (f != top && net.parent[f] >= 0 && in[net.parent[f]]) in[f] = 1;
  return in;
}

// The tree path's edges between faces a and b, each as its child face (whose parent is the other end).
std::vector<int> path_children(const Net& net, int a, int b) {
  std::vector<int> up_a, up_b;
  for (int f = a; f >= 0; f = net.parent[f]) up_a.push_back(f);
  for (int f = b; f >= 0; f = net.parent[f]) up_b.push_back(f);
  // Drop the shared ancestors but the lowest one.
  while (up_a.size() > 1 && up_b.size() > 1 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) up_a.pop_back(), up_b.pop_back();
  std::vector<int> children(up_a.begin(), up_a.end() - 1);
  children.insert(children.end(), up_b.begin(), up_b.end() - 1);
  return children;
}

}  // namespace

int split_at_slits(Net& net, const Mesh& mesh, const std::vector<SlitApex>& slits) {
  std::vector<int> piece_of(net.num_faces(), -1);
  for (size_t p = 0; p < net.pieces.size(); ++p)
    for (int f : net.pieces[p].faces) piece_of[f] = static_cast<int>(p);
  int added = 0;
  for (const SlitApex& s : slits) {
    if (s.face_a < 0 || s.face_b < 0 || s.face_a >= net.num_faces() || s.face_b >= net.num_faces()) continue;
    const int p = piece_of[s.face_a];
    if (p < 0 || p != piece_of[s.face_b]) continue;  // parted already
    NetPiece& piece = net.pieces[p];
    const int n = static_cast<int>(piece.faces.size());
    int best = -1;
    long best_even = -1;
    std::vector<char> below;  // the best hinge's subtree
    for (int child : path_children(net, s.face_a, s.face_b)) {
      const int parent = net.parent[child];
      if (parent < 0 || !has_corner(mesh.faces[child], s.vertex) || !has_corner(mesh.faces[parent], s.vertex)) continue;
      std::vector<char> in = subtree(net, piece.faces, child);
      long size = 0;
      for (int f : piece.faces) size += in[f];
      const long even = std::min<long>(size, n - size);
      if (even > best_even || (even == best_even && child < best)) best = child, best_even = even, below = std::move(in);
    }
    if (best < 0) continue;
    NetPiece part;
    part.root = best;
    std::vector<int> rest;
    for (int f : piece.faces) (below[f] ? part.faces : rest).push_back(f);
    piece.faces = std::move(rest);
    net.parent[best] = -1;
    const int id = static_cast<int>(net.pieces.size());
    for (int f : part.faces) piece_of[f] = id;
    net.pieces.push_back(std::move(part));
    ++added;
  }
  return added;
}

}  // namespace flowfold
