#pragma once
// Shape measures the flow tests check.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/operators.h"

namespace flowfold::test {

inline double mean_distortion(const std::vector<Vec3>& from, const std::vector<Vec3>& to,
                              const std::vector<Triangle>& faces) {
  const std::vector<double> q = quasi_conformal_distortions(from, to, faces);
  double s = 0.0;
  for (double x : q) s += x;
  return s / static_cast<double>(q.size());
}

/// Distance from x to triangle (a, b, c) (Ericson, Real-Time Collision Detection §5.1.5).
inline double point_triangle_distance(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (x - a).norm();
  const Vec3 bp = x - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (x - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (x - (a + d1 / (d1 - d3) * ab)).norm();
  const Vec3 cp = x - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (x - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (x - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (x - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (x - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// One-sided sampled Hausdorff distance: max over samples of A (vertices and face centroids) of the distance
/// to surface B. Brute force: small meshes only.
inline double sampled_distance(const std::vector<Vec3>& pa, const std::vector<Vec3>& pb,
                               const std::vector<Triangle>& faces) {
  std::vector<Vec3> samples = pa;
  for (const Triangle& t : faces) samples.push_back((pa[t[0]] + pa[t[1]] + pa[t[2]]) / 3.0);
  double worst = 0.0;
  for (const Vec3& x : samples) {
    double best = std::numeric_limits<double>::infinity();
    for (const Triangle& t : faces) best = std::min(best, point_triangle_distance(x, pb[t[0]], pb[t[1]], pb[t[2]]));
    worst = std::max(worst, best);
  }
  return worst;
}
inline double hausdorff(const std::vector<Vec3>& pa, const std::vector<Vec3>& pb, const std::vector<Triangle>& faces) {
  return std::max(sampled_distance(pa, pb, faces), sampled_distance(pb, pa, faces));
}

/// Standard deviation of all corner angles.
inline double angle_spread(const std::vector<Vec3>& p, const std::vector<Triangle>& faces) {
  const auto angles = corner_angles(p, faces);
  double s2 = 0.0;
  for (const auto& a : angles) {
    for (double x : a) s2 += (x - std::numbers::pi / 3.0) * (x - std::numbers::pi / 3.0);
  }
  return std::sqrt(s2 / (3.0 * static_cast<double>(angles.size())));
}

inline double squared_deficits(const std::vector<Vec3>& p, const std::vector<Triangle>& faces) {
  const Eigen::VectorXd d = angle_deficits(p, faces);
  return d.squaredNorm();
}

}  // namespace flowfold::test
