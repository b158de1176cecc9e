#include "mesh/decimate.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModAspectRatioT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <cmath>
#include <array>
#include <limits>
#include <map>
#include <string>

#include "core/error.h"
#include "mesh/openmesh_types.h"

namespace flowfold {

namespace {

using CornerUv = std::array<float, 2>;
/// A face's corners by vertex, with their UVs. Kept per face, not per half-edge: a collapse hands a removed
/// face's half-edge to its neighbour (OpenMesh's collapse_loop), but faces keep their handles.
struct FaceCorners {
  std::array<int, 3> vertex{};
  std::array<CornerUv, 3> uv{};
  CornerUv at(int v) const {
    for (int k = 0; k < 3; ++k)
      if (vertex[k] == v) return uv[k];
    return uv[0];
  }
};

// Carries each face corner's UV through the collapses. A half-edge collapse v0 -> v1 keeps every other face;
// those around v0 now have v1 for a corner, which takes v1's UV in its own sector of v0's fan (the side of
// the seam it is on), read from the face of that sector the collapse removes: fl (left of v0 -> v1) or fr.
// Seams are features, so a collapse along one keeps both sides apart.
template <class MeshT>
class ModCornerUvT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModCornerUvT, MeshT, CornerUv);
  explicit ModCornerUvT(MeshT& mesh) : Base(mesh, true) {}
  void set_property(OpenMesh::FPropHandleT<FaceCorners> corners) { corners_ = corners; }

  // A feature vertex slides along its line only while it is on exactly one line (two feature edges): lines
  // that met or ended during the decimation stop it, as the initial locks do.
  float collapse_priority(const CollapseInfo& ci) override {
    const Mesh& m = Base::mesh();
    if (!m.status(ci.v0).feature()) return Base::LEGAL_COLLAPSE;
    int features = 0;
    for (auto e : m.ve_range(ci.v0)) features += m.status(e).feature();
    return features == 2 ? Base::LEGAL_COLLAPSE : Base::ILLEGAL_COLLAPSE;
  }

  void preprocess_collapse(const CollapseInfo& ci) override {
    Mesh& m = Base::mesh();
    const int v0 = ci.v0.idx(), v1 = ci.v1.idx();
    const bool has_left = ci.fl.is_valid(), has_right = ci.fr.is_valid();
    const CornerUv left = has_left ? m.property(corners_, ci.fl).at(v1) : CornerUv{};
    const CornerUv right = has_right ? m.property(corners_, ci.fr).at(v1) : CornerUv{};
    for (auto h : m.vih_range(ci.v0)) {
      const auto f = m.face_handle(h);
      if (!f.is_valid() || f == ci.fl || f == ci.fr) continue;
      const bool on_left = has_left && (!has_right || sector_of(m, h, ci) == 0);
      FaceCorners& c = m.property(corners_, f);
      for (int k = 0; k < 3; ++k)
        if (c.vertex[k] == v0) c.vertex[k] = v1, c.uv[k] = on_left ? left : right;
    }
    // The collapse merges the edges v0-vl and v1-vl (and v0-vr, v1-vr) into one, keeping either: a seam or
    // sharp edge among them must stay one.
    for (const auto& f0 : {ci.v0v1, ci.v1v0}) {
      if (!m.face_handle(f0).is_valid()) continue;
      const auto a = m.next_halfedge_handle(f0), b = m.next_halfedge_handle(a);  // the face's other two edges
      const auto ea = m.edge_handle(a), eb = m.edge_handle(b);
      if (m.status(ea).feature() || m.status(eb).feature()) m.status(ea).set_feature(true), m.status(eb).set_feature(true);
    }
  }

 private:
  // 0 when the face of `h` (a half-edge into v0) reaches fl around v0 without crossing a seam, 1 for fr.
  static int sector_of(const Mesh& m, typename Mesh::HalfedgeHandle h, const CollapseInfo& ci) {
    for (int dir = 0; dir < 2; ++dir) {
      auto in = h;
      for (size_t steps = 0; steps < 10000; ++steps) {
        // The edge of in's face on the side we walk to, and the face across it (also at v0).
        const auto edge_he = dir == 0 ? m.next_halfedge_handle(in) : in;
        if (m.status(m.edge_handle(edge_he)).feature() || m.is_boundary(m.edge_handle(edge_he))) break;
        const auto across = m.opposite_halfedge_handle(edge_he);
        in = dir == 0 ? across : m.prev_halfedge_handle(across);
        const auto f = m.face_handle(in);
        if (f == ci.fl) return 0;
        if (f == ci.fr) return 1;
        if (in == h) break;
      }
    }
    return 0;
  }

  OpenMesh::FPropHandleT<FaceCorners> corners_;
};


OMesh to_openmesh(const Mesh& mesh) {
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) vh.push_back(om.add_vertex(OMesh::Point(p.x(), p.y(), p.z())));
  for (const Triangle& t : mesh.faces) {
    if (!om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid())
      throw TopologyError(mesh.source_path, "cannot decimate: the surface is not manifold");
  }
  return om;
}

// Sharp edges, UV seams and material borders become OpenMesh features: the decimater then moves a feature
// vertex only along a feature edge. Vertices where the features do not run through as one line (an end, or
// three or more edges) are locked, as are boundary corners sharper than `feature_angle`.
void mark_features(OMesh& om, const Mesh& mesh, double feature_angle_deg) {
  om.request_vertex_status();
  om.request_edge_status();
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180.0);
  const bool sharp_bends = feature_angle_deg < 180;
  auto corner_of = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (mesh.faces[f][k] == v) return k;
    return 0;
  };
  std::vector<int> degree(om.n_vertices(), 0);
  for (auto e : om.edges()) {
    if (om.is_boundary(e)) continue;
    const auto h0 = om.halfedge_handle(e, 0), h1 = om.halfedge_handle(e, 1);
    const int f0 = om.face_handle(h0).idx(), f1 = om.face_handle(h1).idx();
    // At 180° no bend is sharp: rounding would otherwise make a scan's folded-back fins (normals opposite,
    // dot a hair below -1) features, and their locked ends stopped the Stanford dragon at 981 faces.
    bool feature = sharp_bends && OpenMesh::dot(om.calc_face_normal(om.face_handle(h0)).normalized(),
                                                om.calc_face_normal(om.face_handle(h1)).normalized()) < cos_limit;
    if (mesh.face_material[f0] != mesh.face_material[f1]) feature = true;
    if (mesh.has_uv()) {
      for (const auto h : {h0, h1}) {
        const int a = om.from_vertex_handle(h).idx(), b = om.to_vertex_handle(h).idx();
        if ((mesh.corner_uv[f0][corner_of(f0, a)] - mesh.corner_uv[f1][corner_of(f1, a)]).norm() > 1e-6f ||
            (mesh.corner_uv[f0][corner_of(f0, b)] - mesh.corner_uv[f1][corner_of(f1, b)]).norm() > 1e-6f)
          feature = true;
      }
    }
    if (!feature) continue;
    om.status(e).set_feature(true);
    for (const auto h : {h0, h1}) ++degree[om.to_vertex_handle(h).idx()];
  }
  for (auto v : om.vertices()) {
    if (degree[v.idx()] > 0) om.status(v).set_feature(true);
    if (degree[v.idx()] == 1 || degree[v.idx()] > 2) om.status(v).set_locked(true);
    if (degree[v.idx()] > 0 && om.is_boundary(v)) om.status(v).set_locked(true);  // a seam meets the boundary
    if (!om.is_boundary(v)) continue;
    for (auto h : om.voh_range(v)) {
      if (!om.is_boundary(h)) continue;  // the boundary half-edge leaving v, and the one entering it
      const auto in = om.prev_halfedge_handle(h);
      const auto a = om.point(om.from_vertex_handle(in)), b = om.point(v), c = om.point(om.to_vertex_handle(h));
      const double turn = OpenMesh::dot((b - a).normalized(), (c - b).normalized());
      if (sharp_bends && turn < cos_limit) om.status(v).set_locked(true);
    }
  }
}

Mesh from_openmesh(const OMesh& om, const Mesh& source, const OpenMesh::FPropHandleT<FaceCorners>* uv) {
  Mesh out;
  out.source_path = source.source_path;
  std::vector<int> index(om.n_vertices(), -1);
  for (auto v : om.vertices()) {
    index[v.idx()] = out.num_vertices();
    const auto& p = om.point(v);
    out.positions.push_back(Vec3(p[0], p[1], p[2]));
  }
  if (uv) out.materials = source.materials;
  for (auto f : om.faces()) {
    int c[3], k = 0;
    std::array<Eigen::Vector2f, 3> corner_uv;
    for (auto v : om.fv_range(f)) {
      if (uv) {
        const CornerUv t = om.property(*uv, f).at(v.idx());
        corner_uv[k] = Eigen::Vector2f(t[0], t[1]);
      }
      c[k++] = index[v.idx()];
    }
    out.add_face(c[0], c[1], c[2]);
    if (!uv) continue;
    // Without garbage collection a face keeps its handle through the collapses: its index is the input face's.
    out.face_material.back() = source.face_material[f.idx()];
    if (source.has_uv()) out.corner_uv.push_back(corner_uv);
  }
  return out;
}


// Quadric collapses keep the shape, not even edges: on a scan, knots of tiny crumpled faces stay (folded so
// that every collapse there turns some face over, which the normal-flipping guard refuses), and on paper
// their edges are too short for a tab or an id. This pass orders collapses shortest edge first, refuses
// edges longer than `max_length` and, as OpenMesh's aspect-ratio module does (which cannot run on a mesh
// already decimated without a garbage collection), any that leaves a face longer than `max_aspect` × its
// height unless the worst face around gets better. It has no normal guard: a net is made from lengths and
// angles, and a tiny face turned over does not show at paper scale.
template <class MeshT>
class ModShortEdgeT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModShortEdgeT, MeshT, ShortEdge);
  explicit ModShortEdgeT(MeshT& mesh) : Base(mesh, false) {}
  void set_limits(double max_length, double max_aspect) {
    max_length_squared_ = max_length * max_length;
    max_aspect_ = max_aspect;
  }

  float collapse_priority(const CollapseInfo& ci) override {
    const double length_squared = (ci.p1 - ci.p0).sqrnorm();
    if (length_squared >= max_length_squared_) return Base::ILLEGAL_COLLAPSE;
    if (max_aspect_ > 0) {
      const Mesh& m = Base::mesh();
      double before = 0, after = 0;
      for (auto f : m.vf_range(ci.v0)) {
        typename Mesh::Point p[3];
        int k = 0;
        for (auto v : m.fv_range(f)) p[k++] = m.point(v);
        before = std::max(before, aspect(p[0], p[1], p[2]));
        if (f == ci.fl || f == ci.fr) continue;
        for (auto& q : p)
          if (q == ci.p0) q = ci.p1;
        after = std::max(after, aspect(p[0], p[1], p[2]));
      }
      if (after > max_aspect_ && after > before) return Base::ILLEGAL_COLLAPSE;
    }
    return static_cast<float>(length_squared);
  }

 private:
  // Longest side over the height onto it: 1.15 for an equilateral triangle, unbounded for a sliver.
  static double aspect(const typename Mesh::Point& a, const typename Mesh::Point& b, const typename Mesh::Point& c) {
    const double longest = std::max({(b - a).sqrnorm(), (c - b).sqrnorm(), (a - c).sqrnorm()});
    const double twice_area = OpenMesh::cross(b - a, c - a).norm();
    return twice_area > 0 ? longest / twice_area : std::numeric_limits<double>::infinity();
  }

  double max_length_squared_ = 0, max_aspect_ = 0;
};

double median_edge_length(const OMesh& om) {
  std::vector<double> lengths;
  for (auto e : om.edges()) lengths.push_back(om.calc_edge_length(e));
  return middle_value(lengths);
}

// Every edge shorter than the option's fraction of the median collapsed where ModShortEdgeT allows.
void collapse_short_edges(OMesh& om, const DecimateOptions& options, OpenMesh::FPropHandleT<FaceCorners> uv) {
  double limit = options.short_edge_fraction * median_edge_length(om);
  if (options.short_edge_max_length > 0) limit = std::min(limit, options.short_edge_max_length);
  if (!(limit > 0)) return;
  OpenMesh::Decimater::DecimaterT<OMesh> decimater(om);
  ModShortEdgeT<OMesh>::Handle short_edges;
  decimater.add(short_edges);
  decimater.module(short_edges).set_limits(limit, options.max_aspect);
  if (options.keep_features) {
    ModCornerUvT<OMesh>::Handle corner_uv;
    decimater.add(corner_uv);
    decimater.module(corner_uv).set_property(uv);
  }
  if (!decimater.initialize()) throw SolverError("the OpenMesh decimater could not be initialised");
  decimater.decimate(0);
}

}  // namespace

Mesh decimate_mesh(const Mesh& mesh, const DecimateOptions& options) {
  if (options.target_faces < 4) throw UsageError("--faces must be at least 4");
  if (mesh.num_faces() <= options.target_faces && !(options.short_edge_fraction > 0)) {
    Mesh copy = mesh;
    for (int f = 0; f < copy.num_faces(); ++f) copy.face_id[f] = f;
    return copy;
  }
  OMesh om = to_openmesh(mesh);
  om.request_face_normals();  // the normal-flipping guard needs them (and says so on stdout otherwise)
  om.update_face_normals();
  // Each decimater releases the status it requested when it goes: held here, collapsed faces stay marked
  // deleted for the short-edge pass and for the copy out.
  om.request_vertex_status();
  om.request_edge_status();
  om.request_halfedge_status();
  om.request_face_status();
  OpenMesh::FPropHandleT<FaceCorners> uv;
  if (options.keep_features) {
    mark_features(om, mesh, options.feature_angle);
    om.add_property(uv);
    for (auto f : om.faces()) {
      FaceCorners& c = om.property(uv, f);
      for (int k = 0; k < 3; ++k) {
        c.vertex[k] = mesh.faces[f.idx()][k];
        if (mesh.has_uv()) c.uv[k] = {mesh.corner_uv[f.idx()][k].x(), mesh.corner_uv[f.idx()][k].y()};
      }
    }
  }
  // The decimater refuses collapses that would make the surface non-manifold or change its topology
  // (OpenMesh's is_collapse_ok link condition), so manifoldness and genus are kept.
  {
    OpenMesh::Decimater::DecimaterT<OMesh> decimater(om);
    OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
    OpenMesh::Decimater::ModNormalFlippingT<OMesh>::Handle no_flips;
    decimater.add(quadric);
    decimater.add(no_flips);
    OpenMesh::Decimater::ModAspectRatioT<OMesh>::Handle no_slivers;
    if (options.max_aspect > 0) {
      decimater.add(no_slivers);
      decimater.module(no_slivers).set_aspect_ratio(static_cast<float>(options.max_aspect));
    }
    ModCornerUvT<OMesh>::Handle corner_uv;
    if (options.keep_features) {
      decimater.add(corner_uv);
      decimater.module(corner_uv).set_property(uv);
    }
    decimater.module(quadric).unset_max_err();
    if (!decimater.initialize()) throw SolverError("the OpenMesh decimater could not be initialised");
    decimater.decimate_to_faces(0, static_cast<size_t>(options.target_faces));
  }
  if (options.short_edge_fraction > 0) collapse_short_edges(om, options, uv);
  // Carrying attributes over needs the input's vertex indices: no garbage collection then (the ranges skip
  // what was collapsed). Without, the compacted order the evaluation and the multilevel start were measured with.
  if (!options.keep_features) om.garbage_collection();
  Mesh out = from_openmesh(om, mesh, options.keep_features ? &uv : nullptr);
  const double miss = std::abs(out.num_faces() - options.target_faces) / double(options.target_faces);
  if (!options.best_effort && miss > options.tolerance + 1.0 / options.target_faces)
    throw UsageError("cannot decimate " + mesh.source_path + " to " + std::to_string(options.target_faces) +
                     " faces while keeping its topology (stopped at " + std::to_string(out.num_faces()) + ")");
  return out;
}

double middle_value(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

double median_edge_length(const Mesh& mesh) {
  std::vector<double> lengths;
  lengths.reserve(3 * mesh.faces.size());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) lengths.push_back((mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm());
  return middle_value(lengths);
}

}  // namespace flowfold
