#include "approx/local_edits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/error.h"
#include "mesh/openmesh_types.h"

namespace flowfold {

namespace {

OMesh openmesh_of(const Mesh& mesh) {
  OMesh om;
  std::vector<OMesh::VertexHandle> vh;
  vh.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) vh.push_back(om.add_vertex(OMesh::Point(p.x(), p.y(), p.z())));
  for (const Triangle& t : mesh.faces)
    if (!om.add_face(vh[t[0]], vh[t[1]], vh[t[2]]).is_valid())
      throw TopologyError(mesh.source_path, "cannot simplify: the surface is not manifold");
  om.request_vertex_status();
  om.request_edge_status();
  om.request_face_status();
  om.request_halfedge_status();
  return om;
}

// The UV of every face's corners, by vertex, carried through the collapses: a face that loses a vertex to the kept
// one takes the kept vertex's UV there (empty when the mesh has none).
class CornerUvs {
 public:
  explicit CornerUvs(const Mesh& mesh) {
    if (!mesh.has_uv()) return;
    corners_.resize(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) corners_[f][k] = {mesh.faces[f][k], mesh.corner_uv[f][k]};
  }

  bool empty() const { return corners_.empty(); }

  const Eigen::Vector2f& at(int face, int vertex) const {
    for (const auto& [v, uv] : corners_[face])
      if (v == vertex) return uv;
    throw std::logic_error("CornerUvs: vertex not on face");
  }

  // Half-edge h's from-vertex may go to its to-vertex without tearing the texture: no UV seam at `from` (one UV in
  // all its faces) and the to-vertex's UV the same in the faces of the edge (so the edge is no seam either).
  bool may_collapse(const OMesh& om, OMesh::HalfedgeHandle h) const {
    if (empty()) return true;
    const int from = om.from_vertex_handle(h).idx(), to = om.to_vertex_handle(h).idx();
    const auto first = *om.vf_range(om.from_vertex_handle(h)).begin();
    for (auto f : om.vf_range(om.from_vertex_handle(h)))
      if ((at(f.idx(), from) - at(first.idx(), from)).norm() > kSame) return false;
    const OMesh::FaceHandle a = om.face_handle(h), b = om.opposite_face_handle(h);
    return !a.is_valid() || !b.is_valid() || (at(a.idx(), to) - at(b.idx(), to)).norm() <= kSame;
  }

  // Before om.collapse(h): the faces around the from-vertex that survive take the to-vertex and its UV.
  void collapse(const OMesh& om, OMesh::HalfedgeHandle h) {
    if (empty()) return;
    const int from = om.from_vertex_handle(h).idx(), to = om.to_vertex_handle(h).idx();
    const OMesh::FaceHandle edge_face = om.face_handle(h).is_valid() ? om.face_handle(h) : om.opposite_face_handle(h);
    const Eigen::Vector2f uv = at(edge_face.idx(), to);
    for (auto f : om.vf_range(om.from_vertex_handle(h)))
      for (auto& corner : corners_[f.idx()])
        if (corner.first == from) corner = {to, uv};
  }

 private:
  static constexpr float kSame = 1e-6f;
  std::vector<std::array<std::pair<int, Eigen::Vector2f>, 3>> corners_;
};

// Without garbage collection a face keeps its handle through the collapses: its index is the input face's.
CollapseResult surviving_part(const OMesh& om, const Mesh& source, const CornerUvs& uvs) {
  CollapseResult out;
  out.mesh.source_path = source.source_path;
  out.mesh.materials = source.materials;
  std::vector<int> index(om.n_vertices(), -1);
  for (auto v : om.vertices()) {
    index[v.idx()] = out.mesh.num_vertices();
    const auto& p = om.point(v);
    out.mesh.positions.push_back(Vec3(p[0], p[1], p[2]));
  }
  for (auto f : om.faces()) {
    // Corners from the input face's first surviving corner on, so an untouched face keeps its corner order.
    const Triangle& t = source.faces[f.idx()];
    Triangle c{};
    int k = 0;
    for (auto v : om.fv_range(f)) c[k++] = v.idx();
    for (int first : t) {
      const auto at = std::find(c.begin(), c.end(), first);
      if (at == c.end()) continue;
      std::rotate(c.begin(), at, c.end());
      break;
    }
    out.mesh.faces.push_back({index[c[0]], index[c[1]], index[c[2]]});
    if (!uvs.empty()) out.mesh.corner_uv.push_back({uvs.at(f.idx(), c[0]), uvs.at(f.idx(), c[1]), uvs.at(f.idx(), c[2])});
    out.mesh.face_id.push_back(source.face_id[f.idx()]);
    out.mesh.face_polygon.push_back(source.face_polygon[f.idx()]);
    out.mesh.face_material.push_back(source.face_material[f.idx()]);
    out.old_face.push_back(f.idx());
  }
  return out;
}

double quality(const OMesh::Point& a, const OMesh::Point& b, const OMesh::Point& c) {
  const double area2 = OpenMesh::cross(b - a, c - a).norm();
  const double edges = (b - a).sqrnorm() + (c - b).sqrnorm() + (a - c).sqrnorm();
  return edges > 0.0 ? std::sqrt(3.0) * 2.0 * area2 / edges : 0.0;  // 1 for an equilateral triangle
}

// The faces around h's from-vertex that survive the collapse keep their normal within 60° and are no slivers.
bool collapse_keeps_faces(const OMesh& om, OMesh::HalfedgeHandle h) {
  const auto from = om.from_vertex_handle(h), to = om.to_vertex_handle(h);
  const OMesh::Point target = om.point(to);
  for (auto f : om.vf_range(from)) {
    OMesh::Point p[3], q[3];
    int k = 0;
    bool has_to = false;
    for (auto v : om.fv_range(f)) {
      has_to = has_to || v == to;
      p[k] = om.point(v);
      q[k] = v == from ? target : p[k];
      ++k;
    }
    if (has_to) continue;  // removed by the collapse
    const OMesh::Point n0 = OpenMesh::cross(p[1] - p[0], p[2] - p[0]), n1 = OpenMesh::cross(q[1] - q[0], q[2] - q[0]);
    if (n1.norm() <= 0.0 || OpenMesh::dot(n0, n1) < 0.5 * n0.norm() * n1.norm()) return false;
    if (quality(q[0], q[1], q[2]) < std::min(0.1, quality(p[0], p[1], p[2]))) return false;
  }
  return true;
}

// cos of the border's turn at a boundary vertex (1 = straight on).
double border_straightness(const OMesh& om, OMesh::VertexHandle v) {
  for (auto h : om.voh_range(v)) {
    if (!om.is_boundary(h)) continue;
    const auto in = om.prev_halfedge_handle(h);
    const auto a = om.point(om.from_vertex_handle(in)), b = om.point(v), c = om.point(om.to_vertex_handle(h));
    return OpenMesh::dot((b - a).normalized(), (c - b).normalized());
  }
  return -1.0;
}

bool may_remove(const OMesh& om, OMesh::HalfedgeHandle h) {
  const auto from = om.from_vertex_handle(h);
  if (!om.is_boundary(from)) return true;
  // Along the border only, where it runs almost straight (cos 30°).
  return om.is_boundary(om.edge_handle(h)) && border_straightness(om, from) > std::cos(M_PI / 6.0);
}

bool try_collapse(OMesh& om, CornerUvs& uvs, OMesh::VertexHandle a, OMesh::VertexHandle b) {
  if (om.status(a).deleted() || om.status(b).deleted()) return false;
  const auto ab = om.find_halfedge(a, b);
  if (!ab.is_valid()) return false;
  for (auto h : {ab, om.opposite_halfedge_handle(ab)}) {
    if (!may_remove(om, h) || !uvs.may_collapse(om, h) || !om.is_collapse_ok(h) || !collapse_keeps_faces(om, h)) continue;
    uvs.collapse(om, h);
    om.collapse(h);
    return true;
  }
  return false;
}

}  // namespace

std::vector<int> vertex_ring_faces(const Mesh& mesh, const std::vector<int>& faces) {
  std::vector<char> touched(mesh.positions.size(), 0);
  for (int f : faces)
    for (int v : mesh.faces[f]) touched[v] = 1;
  std::vector<int> ring;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Triangle& t = mesh.faces[f];
    if (touched[t[0]] || touched[t[1]] || touched[t[2]]) ring.push_back(f);
  }
  return ring;
}

double smooth_vertices(Mesh& mesh, const Topology& topo, const std::vector<int>& faces, double step, double max_move) {
  const int nv = mesh.num_vertices();
  std::vector<Vec3> all_sum(nv, Vec3::Zero()), border_sum(nv, Vec3::Zero());
  std::vector<int> all_count(nv, 0), border_count(nv, 0);
  for (const Edge& e : topo.edges) {
    const bool border = e.sides.size() == 1;
    for (auto [v, w] : {std::pair{e.v0, e.v1}, std::pair{e.v1, e.v0}}) {
      all_sum[v] += mesh.positions[w];
      ++all_count[v];
      if (border) {
        border_sum[v] += mesh.positions[w];
        ++border_count[v];
      }
    }
  }
  std::vector<char> chosen(nv, 0);
  for (int f : faces)
    for (int v : mesh.faces[f]) chosen[v] = 1;
  const std::vector<Vec3> before = mesh.positions;
  double largest = 0.0;
  for (int v = 0; v < nv; ++v) {
    if (!chosen[v] || all_count[v] == 0) continue;
    Vec3 mean;
    if (border_count[v] == 0) mean = all_sum[v] / all_count[v];
    else if (border_count[v] == 2) mean = border_sum[v] / 2.0;
    else continue;  // a vertex where two borders meet
    Vec3 move = step * (mean - mesh.positions[v]);
    if (move.norm() > max_move) move *= max_move / move.norm();
    mesh.positions[v] += move;
    largest = std::max(largest, (mesh.positions[v] - before[v]).norm());
  }
  return largest;
}

namespace {

// Corner angles at v over its faces `ring`, with v at `at`.
double angle_sum_at(const Mesh& mesh, int v, const Vec3& at, const std::vector<int>& ring) {
  double sum = 0.0;
  for (int f : ring) {
    const Triangle& t = mesh.faces[f];
    const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
    const Vec3 a = mesh.positions[t[(k + 1) % 3]] - at, b = mesh.positions[t[(k + 2) % 3]] - at;
    sum += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return sum;
}

}  // namespace

int cone_saddles(Mesh& mesh, const Topology& topo, const std::vector<int>& faces, double step, double max_move) {
  const int nv = mesh.num_vertices();
  std::vector<char> border(nv, 0), chosen(nv, 0);
  for (const Edge& e : topo.edges)
    if (e.sides.size() != 2) border[e.v0] = border[e.v1] = 1;
  for (int f : faces)
    for (int v : mesh.faces[f]) chosen[v] = 1;
  std::vector<std::vector<int>> ring(nv);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int v : mesh.faces[f])
      if (chosen[v] && !border[v]) ring[v].push_back(f);
  int moved = 0;
  for (int v = 0; v < nv; ++v) {
    if (ring[v].empty()) continue;
    const Vec3 p = mesh.positions[v];
    if (angle_sum_at(mesh, v, p, ring[v]) <= 2.0 * M_PI + 1e-9) continue;  // flat within rounding: no saddle
    Vec3 normal = Vec3::Zero();
    double edges = 0.0;
    for (int f : ring[v]) {
      normal += face_area_vector(mesh.positions, mesh.faces[f]);
      for (int w : mesh.faces[f])
        if (w != v) edges += (mesh.positions[w] - p).norm() / 2.0;
    }
    if (!(normal.norm() > 0.0)) continue;
    normal.normalize();
    const double full = std::min(max_move, step * edges / ring[v].size()), before = angle_sum_at(mesh, v, p, ring[v]);
    // The smallest of full/4, full/2, full that makes a cone; else full to the side that lowers the sum most.
    for (double h : {full / 4.0, full / 2.0, full}) {
      const double up = angle_sum_at(mesh, v, p + h * normal, ring[v]), down = angle_sum_at(mesh, v, p - h * normal, ring[v]);
      if (std::min(up, down) >= (h == full ? before : 2.0 * M_PI)) continue;
      mesh.positions[v] = p + (up < down ? h : -h) * normal;
      ++moved;
      break;
    }
  }
  return moved;
}

CollapseResult collapse_short_edges(const Mesh& mesh, const std::vector<int>& faces, int max_collapses, int min_faces,
                                   double max_length) {
  OMesh om = openmesh_of(mesh);
  CornerUvs uvs(mesh);
  // The candidate edges, each once, shortest first (ties by vertex ids: deterministic).
  std::vector<std::pair<double, std::pair<int, int>>> candidates;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      candidates.push_back({(mesh.positions[a] - mesh.positions[b]).norm(), {std::min(a, b), std::max(a, b)}});
    }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  int faces_left = mesh.num_faces(), collapsed = 0;
  for (const auto& [length, edge] : candidates) {
    if (collapsed >= max_collapses || faces_left - 2 < min_faces || length > max_length) break;
    const auto a = om.vertex_handle(edge.first), b = om.vertex_handle(edge.second);
    const auto h = om.find_halfedge(a, b);
    const int removed = h.is_valid() ? (om.is_boundary(om.edge_handle(h)) ? 1 : 2) : 0;
    if (!try_collapse(om, uvs, a, b)) continue;
    faces_left -= removed;
    ++collapsed;
  }
  CollapseResult out = surviving_part(om, mesh, uvs);
  out.collapsed = collapsed;
  return out;
}

}  // namespace flowfold
