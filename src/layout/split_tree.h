#pragma once
// Internal to the oversize split (split.cpp, split_compact.cpp): one piece's unfold tree in local indices.
#include <vector>

#include "unfold/net.h"

namespace flowfold {

/// One piece's tree, indexed by position in NetPiece::faces (parents before children).
struct PieceTree {
  std::vector<int> faces;
  std::vector<int> parent;                 // local index, -1 at the root
  std::vector<std::vector<int>> children;  // local indices, in face order
};

PieceTree piece_tree(const Net& net, const NetPiece& piece);

/// Length of the edge face `f` shares with face `g` in the net (two corners in common), in net units.
double hinge_length(const Net& net, int f, int g);

}  // namespace flowfold
