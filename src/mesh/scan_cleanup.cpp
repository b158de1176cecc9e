#include "mesh/scan_cleanup.h"

#include <cstdio>
#include <numeric>

#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

namespace flowfold {

namespace {

// Faces of every component that is not debris, or all faces when every component is.
std::vector<int> kept_faces(const Mesh& mesh, const ScanCleanupOptions& o, ScanCleanupReport& report) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> component;
  const int n = face_components(topo, component);
  std::vector<int> faces(n, 0);
  std::vector<double> area(n, 0.0);
  double total = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double a = face_area(mesh.positions, mesh.faces[f]);
    ++faces[component[f]];
    area[component[f]] += a;
    total += a;
  }
  std::vector<char> debris(n, 0);
  bool any_kept = false;
  for (int c = 0; c < n; ++c) {
    debris[c] = faces[c] < o.debris_faces && area[c] < o.debris_area * total;
    any_kept |= !debris[c];
  }
  std::vector<int> kept;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (!any_kept || !debris[component[f]]) kept.push_back(f);
  if (any_kept)
    for (int c = 0; c < n; ++c)
      if (debris[c]) {
        ++report.debris_dropped;
        report.debris_faces += faces[c];
        report.debris_area_share += total > 0 ? area[c] / total : 0.0;
      }
  return kept;
}

// A boundary half-edge: face f's edge k, from vertex `from` to `to`.
struct BoundaryEdge {
  int f, k, from, to;
};

// Closes the pinholes of `m` in place.
void fill_pinholes(Mesh& m, const ScanCleanupOptions& o, ScanCleanupReport& report) {
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  std::vector<BoundaryEdge> edges;
  std::vector<int> out_of(m.num_vertices(), -1), outgoing(m.num_vertices(), 0);
  for (const Edge& e : topo.edges) {
    if (e.sides.size() != 1) continue;
    const auto [f, k] = e.sides[0];
    const int from = m.faces[f][k], to = m.faces[f][(k + 1) % 3];
    out_of[from] = static_cast<int>(edges.size());
    ++outgoing[from];
    edges.push_back({f, k, from, to});
  }
  const double diagonal = bounding_box(m.positions).diagonal();
  std::vector<char> done(edges.size(), 0);
  const int faces_before = m.num_faces();
  int next_id = 0, next_polygon = 0;
  for (int f = 0; f < faces_before; ++f) {
    next_id = std::max(next_id, m.face_id[f] + 1);
    next_polygon = std::max(next_polygon, m.face_polygon[f] + 1);
  }
  for (size_t start = 0; start < edges.size(); ++start) {
    if (done[start]) continue;
    std::vector<int> loop;
    bool closed = false, clean = true;
    double perimeter = 0.0;
    for (int e = static_cast<int>(start); e >= 0 && !done[e];) {
      done[e] = 1;
      loop.push_back(e);
      perimeter += (m.positions[edges[e].to] - m.positions[edges[e].from]).norm();
      clean &= outgoing[edges[e].to] == 1;
      if (edges[e].to == edges[start].from) {
        closed = true;
        break;
      }
      e = out_of[edges[e].to];
    }
    const int n = static_cast<int>(loop.size());
    if (!closed || !clean || n < 3 || n > o.hole_edges || perimeter > o.hole_perimeter * diagonal) continue;
    int centre = -1;
    if (n > 3) {
      Vec3 c = Vec3::Zero();
      for (int e : loop) c += m.positions[edges[e].from];
      centre = m.num_vertices();
      m.positions.push_back(c / n);
    }
    auto add = [&](const Triangle& t, int across, const std::array<Eigen::Vector2f, 3>& uv) {
      m.faces.push_back(t);
      m.face_id.push_back(next_id++);
      m.face_polygon.push_back(next_polygon++);
      m.face_material.push_back(m.face_material[across]);
      if (m.has_uv()) m.corner_uv.push_back(uv);
      ++report.faces_added;
    };
    // The UV at `v` in face g (the face across a loop edge), so the texture runs on across the patch.
    auto uv_at = [&](int g, int v) {
      for (int c = 0; c < 3; ++c)
        if (m.faces[g][c] == v) return m.corner_uv[g][c];
      return Eigen::Vector2f(0, 0);
    };
    if (n == 3) {
      const BoundaryEdge& a = edges[loop[0]];
      const int v0 = a.from, v1 = a.to, v2 = edges[loop[1]].to;
      std::array<Eigen::Vector2f, 3> uv{};
      if (m.has_uv()) uv = {uv_at(a.f, v0), uv_at(edges[loop[2]].f, v2), uv_at(a.f, v1)};
      add({v0, v2, v1}, a.f, uv);
    } else {
      for (int e : loop) {
        const BoundaryEdge& b = edges[e];
        std::array<Eigen::Vector2f, 3> uv{};
        if (m.has_uv()) {
          const Eigen::Vector2f ua = uv_at(b.f, b.from), ub = uv_at(b.f, b.to);
          uv = {ub, ua, 0.5f * (ua + ub)};
        }
        add({b.to, b.from, centre}, b.f, uv);
      }
    }
    ++report.holes_filled;
  }
}

}  // namespace

std::string ScanCleanupReport::summary() const {
  std::string s;
  char buf[96];
  if (debris_dropped > 0) {
    std::snprintf(buf, sizeof buf, "dropped %d loose bit(s) of %d faces (%.2g %% of the area)", debris_dropped,
                  debris_faces, 100.0 * debris_area_share);
    s += buf;
  }
  if (holes_filled > 0) {
    std::snprintf(buf, sizeof buf, "%sclosed %d pinhole(s)", s.empty() ? "" : ", ", holes_filled);
    s += buf;
  }
  return s;
}

Mesh clean_scan(const Mesh& mesh, const ScanCleanupOptions& options, ScanCleanupReport& report) {
  report = ScanCleanupReport{};
  Mesh out = extract_faces(mesh, kept_faces(mesh, options, report)).mesh;
  fill_pinholes(out, options, report);
  if (!report.changed()) return mesh;
  // The same safe repairs as on loading (a patch's sliver may be degenerate, a closed part turned outward).
  if (!validate_mesh(out).unfoldable()) {
    report = ScanCleanupReport{};
    return mesh;
  }
  return out;
}

}  // namespace flowfold
