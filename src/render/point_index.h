#pragma once
// Page points merged within a snap distance, for the cutter writers (cutter_paths, cutter_order): the ends of
// two lines that meet are one point even when the layout computed them along different routes.
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "mesh/mesh.h"

namespace flowfold {

inline constexpr double kCutterSnap = 1e-6;  // mm: end points this close are one point

/// Points merged within kCutterSnap, numbered in order of first appearance.
class PointIndex {
 public:
  int find(const Vec2& p) const {
    const auto [cx, cy] = cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find({cx + dx, cy + dy});
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((points_[i] - p).norm() <= kCutterSnap) return i;
      }
    return -1;
  }
  int insert(const Vec2& p) {
    if (int i = find(p); i >= 0) return i;
    points_.push_back(p);
    cells_[cell(p)].push_back(static_cast<int>(points_.size()) - 1);
    return static_cast<int>(points_.size()) - 1;
  }
  const Vec2& operator[](int i) const { return points_[i]; }
  int size() const { return static_cast<int>(points_.size()); }

 private:
  static constexpr double kCell = 1e-5;  // mm: larger than the snap, so 3×3 cells cover a neighbourhood
  static std::pair<long long, long long> cell(const Vec2& p) {
    return {std::llround(p.x() / kCell), std::llround(p.y() / kCell)};
  }
  std::vector<Vec2> points_;
  std::map<std::pair<long long, long long>, std::vector<int>> cells_;
};

}  // namespace flowfold
