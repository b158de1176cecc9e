#pragma once
// Internal to the oversize split: parts grown on the mesh rather than cut from the net's tree.
#include <array>
#include <functional>
#include <vector>

#include "mesh/mesh.h"
#include "unfold/net.h"

namespace flowfold {

struct GrownParts {
  std::vector<NetPiece> parts;                 ///< mesh faces of each part, parents before children
  std::vector<int> parent;                     ///< per mesh face of the piece: its new hinge (-1 at a part's root)
  std::vector<std::array<Vec2, 3>> corners;    ///< per mesh face of the piece: its new corners (net units)
  double compactness_sum = 0;                  ///< Σ over parts of outline / sqrt(area)
};

/// Cuts `piece` into parts that fit (`fits` on points in mm, `scale` mm per net unit) by unfolding it again
/// part by part: each part starts at the face farthest (in 3D) from the middle of what is left and takes,
/// nearest first (3D distance to a point `radius_mm` inside), every face that shares an edge with it and can
/// hinge on that edge without overlapping the part's faces (exact test) or leaving the page. Parts are
/// discs on the surface instead of subtrees of the net's branches; each face keeps its triangle's shape
/// from the net (the two hinge corners are the parent's). Deterministic.
/// Σ over the parts of outline / sqrt(area), `scale` mm per net unit.
double compactness_sum(const GrownParts& g, double scale);

struct PieceTree;
/// The parts of a tree cut (layout/split_compact.h) in the same form: the net's hinges and corners, cut faces
/// made roots.
GrownParts parts_from_cut(const Net& net, const PieceTree& tree, const std::vector<char>& cut);

/// Empties small parts, smallest first: their faces, leaves of the part's tree first, hinge onto a
/// neighbouring part of the same piece across any edge they share on the mesh, where the face overlaps none
/// of that part's faces (exact test) and the part still fits; a part is only changed when it empties.
/// compactness_sum is not updated.
void dissolve_across(GrownParts& g, const NetPiece& piece, const std::vector<Triangle>& faces, double scale,
                     const std::function<bool(const std::vector<Vec2>&)>& fits);

GrownParts grow_parts(const Net& net, const NetPiece& piece, const std::vector<Triangle>& faces,
                      const std::vector<Vec3>& positions, double scale, double radius_mm,
                      const std::function<bool(const std::vector<Vec2>&)>& fits);

}  // namespace flowfold
