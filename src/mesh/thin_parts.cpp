#include "mesh/thin_parts.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mesh/scan_cleanup.h"
#include "mesh/sub_mesh.h"
#include "mesh/thin_shells.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

namespace flowfold {

namespace {

// A face belongs to a side when its normal is within this angle of the thin axis.
const double kSideCos = std::cos(10.0 * M_PI / 180.0);
// A side must hold at least this share of the part's area: a plate's is near a half, a square beam's a
// quarter, a tube's none (no face of it is within 10° of one direction over a sixth of its round).
constexpr double kSideShare = 0.25;
// A plate has two sides facing away from each other, of nearly the same area; a wedge or a tetrahedron, however
// flat its principal axes say it is, has one.
constexpr double kOppositeShare = 0.8;
// Corners closer than this share of a part's diagonal to an outline edge lie on it.
constexpr double kTouching = 1e-6;
// A side whose outline has more edges than this is not tested (quadratic) and not flattened.
constexpr size_t kMaxOutline = 2000;

// The thinnest principal axis of some vertices and their extent along it.
struct ThinAxis {
  Vec3 axis = Vec3::UnitZ();
  double thickness = 0;
  double width = 0;  ///< the extent along the middle principal axis
};

// A plate or a beam is at most this thick for its width (regr01's 8 x 10 beams: 0.8); a lump (a cube, a
// tetrahedron, whose principal axes are any) is not, and has no side of a quarter of its area besides.
constexpr double kPlateAspect = 0.9;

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

// An outline edge of a side (its face and the edge's index in it) with the outline's corners lying on it
// between its ends, in order from its start: a T-junction, where the model's members meet without sharing
// corners.
struct CornersOnEdge {
  int face = 0, k = 0;
  std::vector<std::pair<double, int>> at;  ///< (parameter along the edge, vertex)
};

// Every outline edge of `side` with corners on it; `touching` is set when a corner lies on an end of another
// stretch of the outline (two corners in one place), which no split mends.
std::vector<CornersOnEdge> corners_on_outline(const Mesh& mesh, const std::vector<int>& side, double tolerance,
                                              bool& touching) {
  std::vector<Triangle> faces;
  for (int f : side) faces.push_back(mesh.faces[f]);
  const Topology topo = build_topology(mesh.num_vertices(), faces);
  std::vector<std::array<int, 2>> outline;  // (local face, k)
  std::vector<int> corners;
  for (const Edge& e : topo.edges)
    if (e.sides.size() == 1) {
      outline.push_back(e.sides[0]);
      corners.push_back(e.v0);
      corners.push_back(e.v1);
    }
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  touching = outline.size() > kMaxOutline;
  std::vector<CornersOnEdge> out;
  if (touching) return out;
  for (const auto& [local, k] : outline) {
    const int a = faces[local][k], b = faces[local][(k + 1) % 3];
    const Vec3 p = mesh.positions[a], d = mesh.positions[b] - p;
    const double length2 = d.squaredNorm();
    CornersOnEdge on{side[local], k, {}};
    for (int v : corners) {
      if (v == a || v == b) continue;
      const double t = (mesh.positions[v] - p).dot(d) / length2;
      if (!(t > -1e-9 && t < 1 + 1e-9) || (p + std::clamp(t, 0.0, 1.0) * d - mesh.positions[v]).norm() > tolerance)
        continue;
      if (t * std::sqrt(length2) <= tolerance || (1 - t) * std::sqrt(length2) <= tolerance) touching = true;
      else on.at.push_back({t, v});
    }
    if (!on.at.empty()) {
      std::sort(on.at.begin(), on.at.end());
      out.push_back(std::move(on));
    }
  }
  return out;
}

// Face `on.face` split at the corners on its edge `on.k` into a fan from its third corner: the first part keeps
// the face's index, the others are appended to `work` (and to `side`) with its data, their UVs interpolated.
void split_at_corners(Mesh& work, const CornersOnEdge& on, std::vector<int>& side) {
  const int f = on.face, k = on.k;
  const Triangle t = work.faces[f];
  const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
  std::vector<int> chain = {a};
  std::vector<double> along = {0.0};
  for (const auto& [s, v] : on.at) chain.push_back(v), along.push_back(s);
  chain.push_back(b);
  along.push_back(1.0);
  std::array<Eigen::Vector2f, 3> uv = {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero()};
  if (work.has_uv()) uv = {work.corner_uv[f][k], work.corner_uv[f][(k + 1) % 3], work.corner_uv[f][(k + 2) % 3]};
  auto uv_at = [&](double s) { return Eigen::Vector2f(uv[0] + static_cast<float>(s) * (uv[1] - uv[0])); };
  for (size_t i = 0; i + 1 < chain.size(); ++i) {
    const int g = i == 0 ? f : work.num_faces();
    const Triangle part = {chain[i], chain[i + 1], c};
    if (i == 0) {
      work.faces[f] = part;
    } else {
      work.faces.push_back(part);
      work.face_id.push_back(work.face_id[f]);
      work.face_polygon.push_back(work.face_polygon[f]);
      work.face_material.push_back(work.face_material[f]);
      if (work.has_uv()) work.corner_uv.push_back(uv);
      side.push_back(g);
    }
    if (work.has_uv()) work.corner_uv[g] = {uv_at(along[i]), uv_at(along[i + 1]), uv[2]};
  }
}

// Splits the side's outline edges at the corners lying on them (a few passes: one edge per face per pass), so
// that members meeting without sharing corners share them and the side is one sheet. False when the outline
// still touches itself after: laid flat, two stretches on one line would cross where the unfolder places faces
// by their edge lengths, and the part stays as modelled.
bool stitch_outline(Mesh& work, std::vector<int>& side, double tolerance) {
  // What to put back when the outline cannot be mended: the split faces as they were, and the face count.
  const size_t faces_before = work.faces.size(), side_before = side.size();
  std::vector<std::pair<int, Triangle>> original;
  std::vector<std::array<Eigen::Vector2f, 3>> original_uv;
  for (int pass = 0; pass < 8; ++pass) {
    bool touching = false;
    const std::vector<CornersOnEdge> splits = corners_on_outline(work, side, tolerance, touching);
    if (touching) break;
    if (splits.empty()) return true;
    std::vector<char> split(work.num_faces(), 0);
    for (const CornersOnEdge& on : splits)
      if (!split[on.face]) {
        split[on.face] = 1;
        original.push_back({on.face, work.faces[on.face]});
        if (work.has_uv()) original_uv.push_back(work.corner_uv[on.face]);
        split_at_corners(work, on, side);
      }
  }
  for (size_t i = original.size(); i-- > 0;) {  // latest first: a face split twice gets its first state back
    work.faces[original[i].first] = original[i].second;
    if (work.has_uv()) work.corner_uv[original[i].first] = original_uv[i];
  }
  work.faces.resize(faces_before);
  work.face_id.resize(faces_before);
  work.face_polygon.resize(faces_before);
  work.face_material.resize(faces_before);
  if (work.has_uv()) work.corner_uv.resize(faces_before);
  side.resize(side_before);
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
  // A scan's thin fragments are its debris, left to the cleanup (scan_cleanup.h), by its own rule.
  double total_area = 0;
  for (const Triangle& t : mesh.faces) total_area += face_area(mesh.positions, t);
  Mesh work = mesh;  // the sides' T-junctions split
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
    const bool debris = is_debris(static_cast<int>(faces_of[c].size()), area, total_area);
    const bool two_sided = std::min(plus_area, minus_area) >= kOppositeShare * side_area;
    const bool flatten = !debris && thin.thickness <= max_thickness && thin.thickness <= kPlateAspect * thin.width &&
                         two_sided && side_area >= kSideShare * area && side.size() < faces_of[c].size() &&
                         stitch_outline(work, side, kTouching * bounding_box_of(mesh, vertices_of[c]).diagonal());
    if (!flatten) {
      double wall = 0;
      const std::vector<int> skin = debris ? std::vector<int>{} : outer_skin(mesh, faces_of[c], max_thickness, &wall);
      const std::vector<int>& keep = skin.empty() ? faces_of[c] : skin;
      kept.insert(kept.end(), keep.begin(), keep.end());
      if (!skin.empty()) {
        ++found.shells;
        found.faces_removed += static_cast<int>(faces_of[c].size() - skin.size());
        found.thickest = std::max(found.thickest, wall);
      }
      continue;
    }
    ++found.parts;
    found.faces_removed += static_cast<int>(faces_of[c].size() - side.size());
    found.thickest = std::max(found.thickest, thin.thickness);
    kept.insert(kept.end(), side.begin(), side.end());
  }
  if (found.parts == 0 && found.shells == 0) return mesh;
  std::sort(kept.begin(), kept.end());
  Mesh out = extract_faces(work, kept).mesh;
  // The same safe repairs as on loading (a side may touch itself at a corner).
  if (!validate_mesh(out).unfoldable()) return mesh;
  report = found;
  return out;
}

}  // namespace flowfold
