#include "mesh/scan_cleanup.h"

#include <cstdio>
#include <numeric>

#include "mesh/close_loop.h"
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
    debris[c] = is_debris(faces[c], area[c], total, o);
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

// Closes the pinholes of `m` in place.
void fill_pinholes(Mesh& m, const ScanCleanupOptions& o, ScanCleanupReport& report) {
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  std::vector<LoopEdge> edges;  // the boundary half-edges
  std::vector<int> out_of(m.num_vertices(), -1), outgoing(m.num_vertices(), 0);
  for (const Edge& e : topo.edges) {
    if (e.sides.size() != 1) continue;
    const auto [f, k] = e.sides[0];
    const int from = m.faces[f][k], to = m.faces[f][(k + 1) % 3];
    out_of[from] = static_cast<int>(edges.size());
    ++outgoing[from];
    edges.push_back({f, from, to});
  }
  const double diagonal = bounding_box(m.positions).diagonal();
  std::vector<char> done(edges.size(), 0);
  NewFaceIds ids = next_face_ids(m);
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
    std::vector<LoopEdge> sides;
    for (int e : loop) sides.push_back(edges[e]);
    report.faces_added += close_loop(m, sides, ids);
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
  if (tunnels_cut > 0) {
    std::snprintf(buf, sizeof buf, "%sfilled %d tiny tunnel(s)", s.empty() ? "" : ", ", tunnels_cut);
    s += buf;
  }
  return s;
}

bool is_debris(int faces, double area, double total_area, const ScanCleanupOptions& options) {
  return faces < options.debris_faces && area < options.debris_area * total_area;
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
