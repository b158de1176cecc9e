#include "layout/tabs.h"

#include <algorithm>
#include <cmath>

#include "layout/geometry2d.h"

namespace flowfold {

std::vector<Vec2> tab_polygon(const Vec2& a, const Vec2& b, double angle_a, double angle_b, double height) {
  const Vec2 e = b - a;
  const double len = e.norm();
  if (len <= 0) return {a, b};
  const Vec2 u = e / len;
  const Vec2 out(u.y(), -u.x());  // right of a→b: away from the face
  const double ca = 1.0 / std::tan(angle_a), cb = 1.0 / std::tan(angle_b);
  // Where the sides would meet. A top edge shorter than a fifth of the base looks like a sliver: make a
  // triangle instead, apex at the same fraction of the base, never steeper than the given angles.
  const double apex_h = len / (ca + cb);
  if (height >= 0.8 * apex_h) {
    const double h = std::min(height, apex_h);
    return {a, b, Vec2(a + u * (len * ca / (ca + cb)) + out * h)};
  }
  return {a, b, Vec2(b - u * (height * cb) + out * height), Vec2(a + u * (height * ca) + out * height)};
}

PolygonGrid::PolygonGrid(const Vec2& lo, const Vec2& hi, double cell) : lo_(lo), cell_(std::max(cell, 1e-9)) {
  // Cap the grid so a degenerate cell size cannot allocate without bound; queries stay correct either way.
  const double w = std::max(hi.x() - lo.x(), 0.0), h = std::max(hi.y() - lo.y(), 0.0);
  nx_ = std::clamp(static_cast<int>(w / cell_) + 1, 1, 2048);
  ny_ = std::clamp(static_cast<int>(h / cell_) + 1, 1, 2048);
  cells_.resize(static_cast<size_t>(nx_) * ny_);
}

void PolygonGrid::cell_range(const std::vector<Vec2>& polygon, int& i0, int& j0, int& i1, int& j1) const {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& p : polygon) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  }
  auto clampi = [](double v, int n) { return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(n - 1))); };
  i0 = clampi(std::floor((x0 - lo_.x()) / cell_), nx_);
  i1 = clampi(std::floor((x1 - lo_.x()) / cell_), nx_);
  j0 = clampi(std::floor((y0 - lo_.y()) / cell_), ny_);
  j1 = clampi(std::floor((y1 - lo_.y()) / cell_), ny_);
}

void PolygonGrid::add(std::vector<Vec2> polygon) {
  const int id = static_cast<int>(polygons_.size());
  int i0, j0, i1, j1;
  cell_range(polygon, i0, j0, i1, j1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) cells_[static_cast<size_t>(j) * nx_ + i].push_back(id);
  polygons_.push_back(std::move(polygon));
  seen_.push_back(0);
}

bool PolygonGrid::overlaps(const std::vector<Vec2>& polygon) const {
  int i0, j0, i1, j1;
  cell_range(polygon, i0, j0, i1, j1);
  ++stamp_;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (int id : cells_[static_cast<size_t>(j) * nx_ + i]) {
        if (seen_[id] == stamp_) continue;
        seen_[id] = stamp_;
        if (convex_overlap(polygon, polygons_[id])) return true;
      }
  return false;
}

}  // namespace flowfold
