#include "mesh/thin_parts.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

namespace flowfold {

namespace {

// A face belongs to a side when its normal is within this angle of the thin axis.
const double kSideCos = std::cos(10.0 * M_PI / 180.0);
// A side must hold at least this share of the part's area: a plate's is near a half, a square beam's a
// quarter, a tube's none (no face of it is within 10° of one direction over a sixth of its round).
constexpr double kSideShare = 0.25;
// Debris as the scan cleanup counts it (ScanCleanupOptions): fewer faces and less of the area than this.
constexpr size_t kDebrisFaces = 10;
constexpr double kDebrisArea = 1e-3;
// A plate has two sides facing away from each other, of nearly the same area; a wedge or a tetrahedron, however
// flat its principal axes say it is, has one.
constexpr double kOppositeShare = 0.8;
// A side whose outline has more edges than this is not tested (quadratic) and not flattened.
constexpr size_t kMaxOutline = 2000;

// The thinnest principal axis of some vertices and their extent along it.
struct ThinAxis {
  Vec3 axis = Vec3::UnitZ();
  double thickness = 0;
  double width = 0;  ///< the extent along the middle principal axis
};

// A plate or a flat beam is at most this thick for its width; a lump (a cube, a tetrahedron, whose principal
// axes are any) is not.
constexpr double kPlateAspect = 0.7;

BoundingBox bounding_box_of(const Mesh& mesh, const std::vector<int>& vertices) {
  BoundingBox box;
  for (int v : vertices) {
    box.min = box.min.cwiseMin(mesh.positions[v]);
    box.max = box.max.cwiseMax(mesh.positions[v]);
  }
  return box;
}

ThinAxis thin_axis(const Mesh& mesh, const std::vector<int>& vertices) {
  Vec3 centroid = Vec3::Zero();
  for (int v : vertices) centroid += mesh.positions[v];
  centroid /= static_cast<double>(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int v : vertices) {
    const Vec3 d = mesh.positions[v] - centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  ThinAxis out;
  auto extent = [&](const Vec3& axis) {
    double lo = 1e300, hi = -1e300;
    for (int v : vertices) {
      const double s = axis.dot(mesh.positions[v]);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return hi - lo;
  };
  out.axis = solver.eigenvectors().col(0).normalized();  // eigenvalues ascending
  out.thickness = extent(out.axis);
  out.width = extent(solver.eigenvectors().col(1).normalized());
  return out;
}

// Whether the side's outline touches itself: a corner on another stretch of the outline (a T-junction
// where the model's members meet without sharing corners). Laid flat, the two stretches lie on one line and
// the unfolder, placing faces by their edge lengths, sees them cross: the part stays as modelled.
bool outline_touches_itself(const Mesh& mesh, const std::vector<int>& side, double extent) {
  std::vector<Triangle> faces;
  for (int f : side) faces.push_back(mesh.faces[f]);
  const Topology topo = build_topology(mesh.num_vertices(), faces);
  std::vector<std::array<int, 2>> outline;
  for (const Edge& e : topo.edges)
    if (e.sides.size() == 1) outline.push_back({e.v0, e.v1});
  if (outline.size() > kMaxOutline) return true;
  const double tolerance = 1e-6 * extent;
  for (const auto& [a, b] : outline) {
    const Vec3 p = mesh.positions[a], d = mesh.positions[b] - p;
    const double length2 = d.squaredNorm();
    if (!(length2 > 0)) return true;
    for (const auto& other : outline)
      for (int v : other) {
        if (v == a || v == b) continue;
        const double t = std::clamp((mesh.positions[v] - p).dot(d) / length2, 0.0, 1.0);
        if ((p + t * d - mesh.positions[v]).norm() <= tolerance) return true;
      }
  }
  return false;
}

}  // namespace

Mesh flatten_thin_parts(const Mesh& mesh, double max_thickness, ThinPartsReport& report) {
  report = ThinPartsReport{};
  if (!(max_thickness > 0) || mesh.num_faces() == 0) return mesh;
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> component;
  const int n = face_components(topo, component);
  std::vector<std::vector<int>> faces_of(n), vertices_of(n);
  for (int f = 0; f < mesh.num_faces(); ++f) faces_of[component[f]].push_back(f);
  std::vector<int> seen(mesh.num_vertices(), -1);
  for (int c = 0; c < n; ++c)
    for (int f : faces_of[c])
      for (int v : mesh.faces[f])
        if (seen[v] != c) {
          seen[v] = c;
          vertices_of[c].push_back(v);
        }
  // A scan's thin fragments are its debris, left to the cleanup (scan_cleanup.h): its rule, the same numbers.
  double total_area = 0;
  for (const Triangle& t : mesh.faces) total_area += face_area(mesh.positions, t);
  std::vector<int> kept;
  ThinPartsReport found;
  for (int c = 0; c < n; ++c) {
    const ThinAxis thin = thin_axis(mesh, vertices_of[c]);
    std::vector<int> plus, minus;
    double area = 0, plus_area = 0, minus_area = 0;
    for (int f : faces_of[c]) {
      const Vec3 twice = face_area_vector(mesh.positions, mesh.faces[f]);
      const double a = 0.5 * twice.norm();
      area += a;
      if (!(a > 0)) continue;
      const double along = thin.axis.dot(twice.normalized());
      if (along >= kSideCos) plus.push_back(f), plus_area += a;
      if (along <= -kSideCos) minus.push_back(f), minus_area += a;
    }
    const bool plus_side = plus_area >= minus_area;
    std::vector<int>& side = plus_side ? plus : minus;
    const double side_area = plus_side ? plus_area : minus_area;
    const bool debris = faces_of[c].size() < kDebrisFaces && area < kDebrisArea * total_area;
    const bool two_sided = std::min(plus_area, minus_area) >= kOppositeShare * side_area;
    const bool flatten = !debris && thin.thickness <= max_thickness && thin.thickness <= kPlateAspect * thin.width &&
                         two_sided && side_area >= kSideShare * area && side.size() < faces_of[c].size() &&
                         !outline_touches_itself(mesh, side, bounding_box_of(mesh, vertices_of[c]).diagonal());
    if (!flatten) {
      kept.insert(kept.end(), faces_of[c].begin(), faces_of[c].end());
      continue;
    }
    ++found.parts;
    found.faces_removed += static_cast<int>(faces_of[c].size() - side.size());
    found.thickest = std::max(found.thickest, thin.thickness);
    kept.insert(kept.end(), side.begin(), side.end());
  }
  if (found.parts == 0) return mesh;
  std::sort(kept.begin(), kept.end());
  Mesh out = extract_faces(mesh, kept).mesh;
  // The same safe repairs as on loading (a side may touch itself at a corner).
  if (!validate_mesh(out).unfoldable()) return mesh;
  report = found;
  return out;
}

}  // namespace flowfold
