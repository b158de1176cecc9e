#pragma once
// Glue tab shapes and the index that keeps tabs from overlapping their piece or each other.
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

/// The tab on the outer side of edge a→b of a counter-clockwise face (y up: the face is on the left).
/// Its sides leave a and b at `angle_a` and `angle_b` (radians, in (0, π/2]) from the edge and it is
/// `height` high; where the sides meet below that height it is the triangle they make.
/// Returns a convex polygon whose first two points are a and b (4 points, or 3 for a triangle).
std::vector<Vec2> tab_polygon(const Vec2& a, const Vec2& b, double angle_a, double angle_b, double height);

/// A uniform grid of convex polygons (triangles of a piece, tabs already placed) answering "does this
/// polygon overlap the interior of any stored one". Cell size is fixed at construction.
class PolygonGrid {
 public:
  PolygonGrid(const Vec2& lo, const Vec2& hi, double cell);
  void add(std::vector<Vec2> polygon);
  /// True when `polygon` overlaps (more than touching) any stored polygon.
  bool overlaps(const std::vector<Vec2>& polygon) const;

 private:
  void cell_range(const std::vector<Vec2>& polygon, int& i0, int& j0, int& i1, int& j1) const;
  Vec2 lo_;
  double cell_;
  int nx_, ny_;
  std::vector<std::vector<int>> cells_;
  std::vector<std::vector<Vec2>> polygons_;
  mutable std::vector<int> seen_;  // stamp per polygon so a query tests each candidate once
  mutable int stamp_ = 0;
};

}  // namespace flowfold
