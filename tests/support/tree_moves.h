#pragma once
// Random legal changes of an unfold tree, for the tests that check the tree's and the overlap index's
// bookkeeping against fresh computations.
#include <vector>

#include "core/random.h"
#include "mesh/topology.h"
#include "unfold/unfold_tree.h"

namespace flowfold::test {

/// A random legal move: face v (not a root) onto its neighbour across edge k, a cut edge, outside its subtree.
inline bool random_move(const UnfoldTree& tree, const Topology& topo, Rng& rng, int& v, int& k) {
  const int n = tree.num_faces();
  for (int attempt = 0; attempt < 100; ++attempt) {
    v = static_cast<int>(rng.below(n));
    if (tree.parent(v) < 0) continue;
    k = static_cast<int>(rng.below(3));
    const int q = topo.neighbor[v][k];
    if (q < 0 || tree.is_hinge(v, k) || tree.in_subtree(q, v)) continue;
    return true;
  }
  return false;
}

/// A random legal edge swap: the cut edge k of face x becomes a hinge and v, a face on the tree path between x
/// and its neighbour y below their lowest common ancestor (found by walking up, independently of the tree's
/// own bookkeeping), is cut from its parent.
inline bool random_swap(const UnfoldTree& tree, const Topology& topo, Rng& rng, int& x, int& k, int& v) {
  const int n = tree.num_faces();
  for (int attempt = 0; attempt < 100; ++attempt) {
    x = static_cast<int>(rng.below(n));
    k = static_cast<int>(rng.below(3));
    const int y = topo.neighbor[x][k];
    if (y < 0 || tree.is_hinge(x, k)) continue;
    std::vector<int> up_x, up_y;
    for (int a = x; a >= 0; a = tree.parent(a)) up_x.push_back(a);
    for (int a = y; a >= 0; a = tree.parent(a)) up_y.push_back(a);
    // Drop the common top of both ways up: what is left lies strictly below the common ancestor.
    while (!up_x.empty() && !up_y.empty() && up_x.back() == up_y.back()) {
      up_x.pop_back();
      up_y.pop_back();
    }
    // v: a random face of the cycle, up_x then up_y (no joined copy: GCC 12 warns falsely on that insert).
    const size_t length = up_x.size() + up_y.size();
    if (length == 0) continue;
    const size_t i = rng.below(length);
    v = i < up_x.size() ? up_x[i] : up_y[i - up_x.size()];
    return true;
  }
  return false;
}

}  // namespace flowfold::test
