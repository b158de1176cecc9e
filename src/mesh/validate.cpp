#include "mesh/validate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/error.h"
#include "core/union_find.h"
#include "mesh/topology.h"

namespace flowfold {

namespace {

bool finite(const Vec3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

void keep_faces(Mesh& mesh, const std::vector<char>& keep) {
  size_t out = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (!keep[f]) continue;
    mesh.faces[out] = mesh.faces[f];
    mesh.face_id[out] = mesh.face_id[f];
    if (f < mesh.face_polygon.size()) mesh.face_polygon[out] = mesh.face_polygon[f];
    if (f < mesh.face_material.size()) mesh.face_material[out] = mesh.face_material[f];
    if (mesh.has_uv()) mesh.corner_uv[out] = mesh.corner_uv[f];
    ++out;
  }
  mesh.faces.resize(out);
  mesh.face_id.resize(out);
  mesh.face_polygon.resize(std::min(mesh.face_polygon.size(), out));
  mesh.face_material.resize(std::min(mesh.face_material.size(), out));
  if (mesh.has_uv()) mesh.corner_uv.resize(out);
}

void flip_face(Mesh& mesh, int f) {
  std::swap(mesh.faces[f][1], mesh.faces[f][2]);
  if (mesh.has_uv()) std::swap(mesh.corner_uv[f][1], mesh.corner_uv[f][2]);
}

// Removes degenerate and duplicate faces (recording them in the report), keeping the first of duplicates.
void find_bad_faces(Mesh& mesh, const ValidateOptions& options, MeshReport& r) {
  const int nf = mesh.num_faces();
  const double min_area = options.degenerate_area * r.bbox.diagonal() * r.bbox.diagonal();
  std::vector<char> keep(nf, 1);
  for (int f = 0; f < nf; ++f) {
    const Triangle& t = mesh.faces[f];
    bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    bool all_finite = finite(mesh.positions[t[0]]) && finite(mesh.positions[t[1]]) && finite(mesh.positions[t[2]]);
    if (repeated || (all_finite && face_area(mesh.positions, t) <= min_area)) {
      keep[f] = 0;
      if (r.degenerate_faces++ == 0) r.first_degenerate_face = mesh.face_id[f];
    }
  }
  std::vector<std::pair<Triangle, int>> sorted;
  sorted.reserve(nf);
  for (int f = 0; f < nf; ++f) {
    if (!keep[f]) continue;
    Triangle t = mesh.faces[f];
    std::sort(t.begin(), t.end());
    sorted.push_back({t, f});
  }
  std::sort(sorted.begin(), sorted.end());
  int first_dup_index = -1;
  for (size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first) {
      keep[sorted[i].second] = 0;
      ++r.duplicate_faces;
      if (first_dup_index < 0 || sorted[i].second < first_dup_index) first_dup_index = sorted[i].second;
    }
  if (first_dup_index >= 0) r.first_duplicate_face = mesh.face_id[first_dup_index];
  if (options.repair) keep_faces(mesh, keep);
}

void drop_unused_vertices(Mesh& mesh, MeshReport& r) {
  std::vector<int> remap(mesh.num_vertices(), -1);
  for (const Triangle& t : mesh.faces)
    for (int v : t) remap[v] = 0;
  int next = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (remap[v] < 0) {
      ++r.unused_vertices;
      continue;
    }
    remap[v] = next;
    mesh.positions[next++] = mesh.positions[v];
  }
  mesh.positions.resize(next);
  for (Triangle& t : mesh.faces)
    for (int& v : t) v = remap[v];
}

bool is_non_manifold(const Edge& e) {
  return e.sides.size() > 2 || (e.sides.size() == 2 && e.sides[0][0] == e.sides[1][0]);
}

// At a non-manifold edge, pairs the faces that bound one wedge of space: neighbours in the angular order
// around the edge whose normals both point away from the wedge between them, as two faces of one solid do.
// Faces without such a partner (a fin, or a face against the others' orientation) get none: the edge is a
// cut there. Returns pairs of sides (face, k).
std::vector<std::array<std::array<int, 2>, 2>> wedge_pairs(const Mesh& mesh, const Edge& e) {
  const Vec3 a = mesh.positions[e.v0], b = mesh.positions[e.v1];
  const Vec3 d = (b - a).normalized();
  struct Side {
    std::array<int, 2> side;
    double angle;
    bool normal_forward;  // the face's normal points towards increasing angle around d
  };
  std::vector<Side> sides;
  Vec3 u0 = Vec3::Zero();
  for (const auto& side : e.sides) {
    const Triangle& t = mesh.faces[side[0]];
    const Vec3 c = mesh.positions[t[(side[1] + 2) % 3]];
    Vec3 u = (c - a) - d * d.dot(c - a);
    if (!(u.norm() > 0)) return {};  // degenerate: leave the edge cut
    u.normalize();
    if (sides.empty()) u0 = u;
    const double angle = std::atan2(d.dot(u0.cross(u)), u0.dot(u));
    const Vec3 n = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
    sides.push_back({side, angle, n.dot(d.cross(u)) > 0});
  }
  std::stable_sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.angle < y.angle; });
  std::vector<std::array<std::array<int, 2>, 2>> pairs;
  const std::size_t n = sides.size();
  for (std::size_t i = 0; i < n; ++i) {
    // A face whose normal points backwards has its wedge ahead: it pairs with the next face if that one's
    // normal points forwards (away from the same wedge).
    const Side& x = sides[i];
    const Side& y = sides[(i + 1) % n];
    if (!x.normal_forward && y.normal_forward && x.side[0] != y.side[0]) pairs.push_back({x.side, y.side});
  }
  return pairs;
}

// Unites the corners of faces f and g that sit at the same vertex of their shared edge (f's edge k, g's edge kg).
void unite_across(const Mesh& mesh, int f, int k, int g, int kg, UnionFind& corners) {
  for (int c : {k, (k + 1) % 3}) {
    const int v = mesh.faces[f][c];
    for (int cg : {kg, (kg + 1) % 3})
      if (mesh.faces[g][cg] == v) corners.unite(3 * f + c, 3 * g + cg);
  }
}

// Where a surface is pinched along a non-manifold edge (one fan around its end passes through it more than
// once), splitting fans cannot separate its sides. Cutting, for every side but those of its first wedge pair
// (or its first side), that face's other edge at the edge's first vertex isolates the side there, so the
// next split gives it its own copy of that vertex. Marks those face edges (3f + k) in `cut`.
void mark_pinch_cuts(const Mesh& mesh, const Topology& topo, std::vector<char>& cut) {
  for (const Edge& e : topo.edges) {
    if (!is_non_manifold(e)) continue;
    const auto pairs = wedge_pairs(mesh, e);
    std::vector<std::array<int, 2>> keep;
    if (!pairs.empty()) keep = {pairs[0][0], pairs[0][1]};
    else keep = {e.sides[0]};
    for (const auto& side : e.sides) {
      if (std::find(keep.begin(), keep.end(), side) != keep.end()) continue;
      const auto [f, k] = side;
      // Edge k runs from corner k to k + 1; the face's other edge at e.v0 is the one before or after it.
      const int other = mesh.faces[f][k] == e.v0 ? (k + 2) % 3 : (k + 1) % 3;
      cut[3 * f + other] = 1;
    }
  }
}

// The fan of each face corner: corners around one vertex joined through manifold edges (except those marked
// in `cut`, when given), and with `join_wedge_pairs` through the wedge pairs of non-manifold edges, share a
// class. Returns the class root per corner 3f + k.
std::vector<int> corner_fans(const Mesh& mesh, const Topology& topo, const std::vector<char>* cut,
                             bool join_wedge_pairs) {
  const int nf = mesh.num_faces();
  UnionFind corners(3 * nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int n = topo.neighbor[f][k];
      if (n < 0 || (cut && ((*cut)[3 * f + k] || (*cut)[3 * n + topo.neighbor_edge[f][k]]))) continue;
      unite_across(mesh, f, k, n, topo.neighbor_edge[f][k], corners);
    }
  if (join_wedge_pairs)
    for (const Edge& e : topo.edges)
      if (is_non_manifold(e))
        for (const auto& [x, y] : wedge_pairs(mesh, e)) unite_across(mesh, x[0], x[1], y[0], y[1], corners);
  std::vector<int> fan(3 * nf);
  for (int i = 0; i < 3 * nf; ++i) fan[i] = corners.find(i);
  return fan;
}

// Per vertex, the fan of the first corner (in face order) that uses it; -1 for unused vertices.
std::vector<int> first_fan_of_vertex(const Mesh& mesh, const std::vector<int>& fan) {
  std::vector<int> first(mesh.num_vertices(), -1);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (first[mesh.faces[f][c]] < 0) first[mesh.faces[f][c]] = fan[3 * f + c];
  return first;
}

struct NonManifold {
  int edges = 0, vertices = 0;
  std::array<int, 2> first_edge{-1, -1};
  int first_edge_face = -1, first_vertex = -1;
};

// Non-manifold edges (more than two face sides) and vertices (corners in more than one fan through manifold
// edges: bow ties, and the ends of non-manifold edges).
NonManifold count_non_manifold(const Mesh& mesh, const Topology& topo) {
  NonManifold out;
  for (const Edge& e : topo.edges)
    if (is_non_manifold(e) && out.edges++ == 0) {
      out.first_edge = {e.v0, e.v1};
      out.first_edge_face = mesh.face_id[e.sides[0][0]];
    }
  const std::vector<int> fan = corner_fans(mesh, topo, nullptr, false);
  const std::vector<int> first = first_fan_of_vertex(mesh, fan);
  std::vector<char> bad(mesh.num_vertices(), 0);
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c)
      if (fan[3 * f + c] != first[mesh.faces[f][c]]) bad[mesh.faces[f][c]] = 1;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (bad[v] && out.vertices++ == 0) out.first_vertex = v;
  return out;
}

// Gives every fan (`fan`, from corner_fans) of a vertex its own copy of the vertex but the first fan's, at the
// same position. Returns the vertices added.
int give_fans_own_vertices(Mesh& mesh, const std::vector<int>& fan) {
  const std::vector<int> first_fan = first_fan_of_vertex(mesh, fan);
  std::vector<int> copy_of_fan(3 * mesh.num_faces(), -1);  // by fan root: the vertex its corners now use
  int added = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int c = 0; c < 3; ++c) {
      int& v = mesh.faces[f][c];
      const int root = fan[3 * f + c];
      if (root == first_fan[v]) continue;
      if (copy_of_fan[root] < 0) {
        copy_of_fan[root] = mesh.num_vertices();
        mesh.positions.push_back(mesh.positions[v]);
        ++added;
      }
      v = copy_of_fan[root];
    }
  return added;
}

// Splits every non-manifold vertex into one vertex per fan. At a bow tie the fans only touched at a point,
// which paper cannot hold together anyway; at a non-manifold edge each wedge pair keeps its hinge and the
// edge becomes one edge per pair (a fin's edge a cut). Returns the vertices added.
int split_fans(Mesh& mesh, const Topology& topo, bool cut_pinches) {
  std::vector<char> cut(3 * mesh.faces.size(), 0);
  if (cut_pinches) mark_pinch_cuts(mesh, topo, cut);
  return give_fans_own_vertices(mesh, corner_fans(mesh, topo, &cut, true));
}

// Breadth-first orientation walk over manifold edges from the first face of each component: flip[f] is 1
// when f must be reversed to agree with the face the walk reached it from.
std::vector<int> orientation_walk(const Mesh& mesh, const Topology& topo) {
  const int nf = mesh.num_faces();
  std::vector<int> flip(nf, -1);
  std::vector<int> queue;
  for (int seed = 0; seed < nf; ++seed) {
    if (flip[seed] >= 0) continue;
    flip[seed] = 0;
    queue.assign(1, seed);
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int k = 0; k < 3; ++k) {
        const int n = topo.neighbor[f][k];
        if (n < 0 || flip[n] >= 0) continue;
        // Consistent neighbours traverse the shared edge in opposite directions.
        flip[n] = flip[f] ^ (mesh.faces[f][k] == mesh.faces[n][topo.neighbor_edge[f][k]] ? 1 : 0);
        queue.push_back(n);
      }
    }
  }
  return flip;
}

// True when f's edge k and the face across it disagree after the flips of orientation_walk: the walk met
// itself there with the other orientation. \pre topo.neighbor[f][k] >= 0.
bool orientation_conflict(const Mesh& mesh, const Topology& topo, const std::vector<int>& flip, int f, int k) {
  const int n = topo.neighbor[f][k];
  const bool same_direction = mesh.faces[f][k] == mesh.faces[n][topo.neighbor_edge[f][k]];
  return (flip[f] ^ flip[n]) != (same_direction ? 1 : 0);
}

// A non-orientable component (a Möbius strip) cannot be printed on one side of the paper in one piece. Cuts
// every edge where the orientation walk meets a conflict: its two faces get their own copies of its ends
// (give_fans_own_vertices), so it becomes a boundary and the walk's tree holds each piece together with one
// consistent orientation. Around a vertex the conflicts are even in number (its fan is a disc, which is
// orientable), so a cut edge always separates the fans at its ends. Returns the edges cut; `flip` is the walk
// over `topo` (still that of the mesh when nothing was cut, so orient need not walk again).
int cut_orientation_conflicts(Mesh& mesh, const Topology& topo, MeshReport& r, std::vector<int>& flip) {
  flip = orientation_walk(mesh, topo);
  std::vector<int> comp;
  const int ncomp = face_components(topo, comp);
  std::vector<char> cut(3 * mesh.faces.size(), 0), conflicted(ncomp, 0);
  int cuts = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int n = topo.neighbor[f][k];
      if (n < f || !orientation_conflict(mesh, topo, flip, f, k)) continue;  // each edge once, from its lower face
      cut[3 * f + k] = 1;
      ++cuts;
      r.non_orientable_components += !conflicted[comp[f]];
      conflicted[comp[f]] = 1;
      const int id = std::min(mesh.face_id[f], mesh.face_id[n]);
      if (r.first_non_orientable_face < 0 || id < r.first_non_orientable_face) r.first_non_orientable_face = id;
    }
  if (cuts > 0) r.orientation_cut_vertices = give_fans_own_vertices(mesh, corner_fans(mesh, topo, &cut, false));
  return cuts;
}

// Makes each component's orientation consistent by breadth-first propagation over manifold edges; a conflict
// means the component is non-orientable (a Möbius strip). Closed components end up with positive volume.
// `flip` is orientation_walk(mesh, topo) when the caller has it, else empty.
void orient(Mesh& mesh, const Topology& topo, const std::vector<int>& comp, int ncomp, bool repair, MeshReport& r,
            std::vector<int> flip) {
  const int nf = mesh.num_faces();
  if (static_cast<int>(flip.size()) != nf) flip = orientation_walk(mesh, topo);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int n = topo.neighbor[f][k];
      if (n < 0 || !r.components[comp[n]].orientable || !orientation_conflict(mesh, topo, flip, f, k)) continue;
      r.components[comp[n]].orientable = false;
      r.orientable = false;
      const int id = mesh.face_id[n];
      if (r.first_non_orientable_face < 0 || id < r.first_non_orientable_face) r.first_non_orientable_face = id;
    }
  // Per orientable component: flip the minority, then make closed ones enclose positive volume.
  std::vector<int> flipped(ncomp, 0);
  std::vector<double> volume(ncomp, 0.0);
  for (int f = 0; f < nf; ++f) flipped[comp[f]] += flip[f];
  for (int f = 0; f < nf; ++f) {
    const ComponentReport& c = r.components[comp[f]];
    if (!c.orientable) continue;
    bool invert = 2 * flipped[comp[f]] > c.faces;
    if (invert) flip[f] ^= 1;
    Vec3 a = mesh.corner(f, 0), b = mesh.corner(f, 1), d = mesh.corner(f, 2);
    double v6 = a.dot(b.cross(d));
    volume[comp[f]] += flip[f] ? -v6 : v6;
  }
  for (int f = 0; f < nf; ++f) {
    const ComponentReport& c = r.components[comp[f]];
    if (!c.orientable) continue;
    bool closed = c.boundary_loops == 0;
    int final_flip = flip[f] ^ (closed && volume[comp[f]] < 0 ? 1 : 0);
    if (final_flip) {
      ++r.flipped_faces;
      if (repair) flip_face(mesh, f);
    }
  }
}

}  // namespace

bool MeshReport::extent_out_of_range() const {
  return input_extent > kMaxModelExtent || (input_extent > 0 && input_extent < kMinModelExtent);
}

bool MeshReport::unfoldable() const {
  return !extent_out_of_range() && faces > 0 && non_manifold_edges_left == 0 && non_manifold_vertices_left == 0 && orientable &&
         non_finite_vertices == 0;
}

std::string MeshReport::problem() const {
  if (non_finite_vertices > 0)
    return std::to_string(non_finite_vertices) + " vertices with NaN or infinite coordinates (first: vertex " +
           std::to_string(first_non_finite_vertex) + ")";
  if (extent_out_of_range()) {
    char text[160];
    std::snprintf(text, sizeof text, "the model's largest side is %.3g, outside the %g to %g flowfold computes with; "
                  "scale the model", input_extent, kMinModelExtent, kMaxModelExtent);
    return text;
  }
  if (faces == 0) return "no faces left to unfold";
  if (non_manifold_edges_left > 0)
    return std::to_string(non_manifold_edges_left) + " non-manifold edges, shared by more than two faces, that "
           "splitting cannot separate (first: between vertices " + std::to_string(first_non_manifold_edge[0]) +
           " and " + std::to_string(first_non_manifold_edge[1]) + ", on input face " +
           std::to_string(first_non_manifold_edge_face) + ")";
  if (non_manifold_vertices_left > 0)
    return std::to_string(non_manifold_vertices_left) + " non-manifold vertices, where separate fans of faces touch "
           "(first: vertex " + std::to_string(first_non_manifold_vertex) + ")";
  if (!orientable) {
    int n = 0;
    for (const ComponentReport& c : components) n += !c.orientable;
    return "non-orientable surface (" + std::to_string(n) + " component" + (n == 1 ? "" : "s") +
           ", like a Möbius strip; first conflict at input face " + std::to_string(first_non_orientable_face) + ")";
  }
  return "";
}

MeshReport validate_mesh(Mesh& mesh, const ValidateOptions& options) {
  MeshReport r;
  for (const Vec3& p : mesh.positions) {
    if (!finite(p)) continue;
    r.bbox.min = r.bbox.min.cwiseMin(p);
    r.bbox.max = r.bbox.max.cwiseMax(p);
  }
  r.input_extent = r.bbox.extent().maxCoeff();
  // Work on a copy when only reporting, so the analysis below sees the repaired faces either way.
  Mesh scratch;
  Mesh& m = options.repair ? mesh : (scratch = mesh);
  find_bad_faces(m, ValidateOptions{true, options.degenerate_area}, r);
  drop_unused_vertices(m, r);
  // Non-finite vertices that faces use (indices after the unused ones are gone).
  r.bbox = BoundingBox{};
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Vec3& p = m.positions[v];
    if (!finite(p)) {
      if (r.non_finite_vertices++ == 0) r.first_non_finite_vertex = v;
      continue;
    }
    r.bbox.min = r.bbox.min.cwiseMin(p);
    r.bbox.max = r.bbox.max.cwiseMax(p);
  }

  Topology topo = build_topology(m.num_vertices(), m.faces);
  NonManifold found = count_non_manifold(m, topo);
  r.non_manifold_edges = found.edges;
  r.non_manifold_vertices = found.vertices;
  if (found.edges > 0 || found.vertices > 0) {
    r.split_vertices = split_fans(m, topo, false);
    topo = build_topology(m.num_vertices(), m.faces);
    NonManifold left = count_non_manifold(m, topo);
    // Pinched edges: cut beside them and split again (each round separates at least one side per edge).
    for (int round = 0; round < 4 && left.edges > 0; ++round) {
      r.split_vertices += split_fans(m, topo, true);
      topo = build_topology(m.num_vertices(), m.faces);
      left = count_non_manifold(m, topo);
    }
    r.non_manifold_edges_left = left.edges;
    r.non_manifold_vertices_left = left.vertices;
    if (left.edges > 0 || left.vertices > 0) found = left;  // name an offender that is still there
  }
  // Non-orientable components are cut into orientable pieces (only on a manifold surface: one with
  // non-manifold edges left is refused for those first).
  std::vector<int> walk;  // the orientation walk over `topo`, kept for orient while `topo` is current
  if (r.non_manifold_edges_left == 0 && r.non_manifold_vertices_left == 0) {
    r.orientation_cuts = cut_orientation_conflicts(m, topo, r, walk);
    if (r.orientation_cuts > 0) {
      topo = build_topology(m.num_vertices(), m.faces);
      walk.clear();
    }
  }
  r.first_non_manifold_edge = found.first_edge;
  r.first_non_manifold_edge_face = found.first_edge_face;
  r.first_non_manifold_vertex = found.first_vertex;
  r.vertices = m.num_vertices();
  r.faces = m.num_faces();
  r.edges = topo.num_edges();
  std::vector<int> comp;
  const int ncomp = face_components(topo, comp);
  r.components.assign(ncomp, {});
  const std::vector<ComponentCounts> counts = component_counts(m.faces, topo, comp, ncomp);
  for (int c = 0; c < ncomp; ++c) {
    r.components[c].vertices = counts[c].vertices;
    r.components[c].edges = counts[c].edges;
    r.components[c].faces = counts[c].faces;
  }
  for (int f = 0; f < m.num_faces(); ++f) {
    ComponentReport& c = r.components[comp[f]];
    double a = face_area(m.positions, m.faces[f]);
    if (std::isfinite(a)) {
      c.area += a;
      r.area += a;
    }
  }
  UnionFind boundary(m.num_vertices());
  std::vector<char> on_boundary(m.num_vertices(), 0);
  for (const Edge& e : topo.edges) {
    if (e.sides.size() == 1) {
      ++r.boundary_edges;
      boundary.unite(e.v0, e.v1);
      on_boundary[e.v0] = on_boundary[e.v1] = 1;
    }
  }
  // Boundary loops: connected pieces of the boundary-edge graph, attributed to the component of one of its edges.
  std::vector<char> counted(m.num_vertices(), 0);
  for (const Edge& e : topo.edges) {
    if (e.sides.size() != 1) continue;
    int root = boundary.find(e.v0);
    if (counted[root]) continue;
    counted[root] = 1;
    ++r.boundary_loops;
    ++r.components[comp[e.sides[0][0]]].boundary_loops;
  }
  orient(m, topo, comp, ncomp, options.repair, r, std::move(walk));
  for (ComponentReport& c : r.components) {
    c.euler = c.vertices - c.edges + c.faces;
    int twice_genus = 2 - c.euler - c.boundary_loops;
    c.genus = c.orientable && twice_genus >= 0 && twice_genus % 2 == 0 ? twice_genus / 2 : -1;
  }
  return r;
}

void require_unfoldable(const MeshReport& report, const std::string& path) {
  if (!report.unfoldable()) throw TopologyError(path, "cannot be unfolded: " + report.problem());
}

std::string no_triangles_problem(const LoadInfo& info) {
  std::string held;
  auto add = [&](int64_t n, const char* one, const char* many) {
    if (n > 0) held += std::to_string(n) + " " + (n == 1 ? one : many) + ", ";
  };
  add(info.input_vertices, "vertex", "vertices");
  add(info.points, "point", "points");
  add(info.line_segments, "line segment", "line segments");
  return "the file holds " + held + "0 triangles";
}

void require_unfoldable(const MeshReport& report, const LoadInfo& info, const std::string& path) {
  if (info.input_triangles == 0) throw TopologyError(path, "cannot be unfolded: " + no_triangles_problem(info));
  require_unfoldable(report, path);
}

Mesh load_valid_mesh(const std::string& path, const LoadOptions& options) {
  LoadInfo info;
  return load_valid_mesh(path, options, info);
}

Mesh load_valid_mesh(const std::string& path, const LoadOptions& options, LoadInfo& info) {
  Mesh mesh = load_mesh(path, options, info);
  MeshReport report = validate_mesh(mesh, {});
  require_unfoldable(report, info, path);
  return mesh;
}

}  // namespace flowfold
