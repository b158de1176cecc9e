#include "flow/shape_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace flowfold {

double sphericity(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces) {
  Vec3 centroid = Vec3::Zero();
  double area = 0.0;
  for (const Triangle& t : faces) {
    const double a = face_area(positions, t);
    centroid += a * (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
    area += a;
  }
  if (!(area > 0.0) || positions.empty()) return 0.0;
  centroid /= area;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, sum = 0.0;
  for (const Vec3& x : positions) {
    const double r = (x - centroid).norm();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
    sum += r;
  }
  const double mean = sum / static_cast<double>(positions.size());
  return mean > 0.0 ? (hi - lo) / mean : 0.0;
}

double isoperimetric_deficit(const std::vector<Vec3>& positions, const std::vector<Triangle>& faces) {
  double area = 0.0, volume = 0.0;
  for (const Triangle& t : faces) {
    area += face_area(positions, t);
    volume += positions[t[0]].dot(positions[t[1]].cross(positions[t[2]])) / 6.0;  // signed, outward faces
  }
  if (!(area > 0.0)) return 1.0;
  return 1.0 - 36.0 * std::numbers::pi * volume * volume / (area * area * area);
}

double relative_displacement(const std::vector<Vec3>& before, const std::vector<Vec3>& now) {
  const double diagonal = bounding_box(before).diagonal();
  double worst = 0.0;
  for (std::size_t i = 0; i < before.size() && i < now.size(); ++i) worst = std::max(worst, (now[i] - before[i]).norm());
  return diagonal > 0.0 ? worst / diagonal : 0.0;
}

}  // namespace flowfold
