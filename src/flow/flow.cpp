#include "flow/flow.h"

#include <array>

#include "core/error.h"
#include "flow/flow_common.h"
#include "mesh/topology.h"

namespace flowfold {
namespace {

constexpr std::array<const char*, 7> kNames{"ccf0", "ccf1", "ccf2", "cmcf", "iif", "enaf", "aef"};

// Refuses surfaces a flow cannot run on, with the reason a user can act on.
void check_surface(FlowKind kind, const Mesh& mesh) {
  const std::string name = flow_name(kind);
  if (mesh.faces.empty()) throw TopologyError(mesh.source_path, "the mesh has no faces");
  for (const Triangle& t : mesh.faces) {
    for (int v : t) {
      if (v < 0 || v >= mesh.num_vertices()) throw TopologyError(mesh.source_path, "a face indexes no vertex");
    }
  }
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  int boundary_edges = 0;
  for (const Edge& e : topo.edges) {
    if (e.sides.size() > 2) throw TopologyError(mesh.source_path, name + " needs a manifold surface (an edge has " +
                                                                      std::to_string(e.sides.size()) + " faces)");
    if (e.sides.size() == 1) ++boundary_edges;
  }
  if (boundary_edges > 0 && flow_needs_closed(kind)) {
    throw TopologyError(mesh.source_path, name + " needs a closed surface (" + std::to_string(boundary_edges) +
                                              " boundary edges); aef and enaf also run on open surfaces");
  }
  if (!flow_needs_genus0(kind)) return;
  std::vector<int> component;
  const int components = face_components(topo, component);
  if (components != 1) {
    throw TopologyError(mesh.source_path,
                        name + " needs one connected surface (found " + std::to_string(components) + " pieces)");
  }
  std::vector<bool> used(static_cast<std::size_t>(mesh.num_vertices()), false);
  int vertices = 0;
  for (const Triangle& t : mesh.faces) {
    for (int v : t) {
      if (!used[v]) ++vertices;
      used[v] = true;
    }
  }
  const int euler = vertices - topo.num_edges() + mesh.num_faces();
  if (euler != 2) {
    throw TopologyError(mesh.source_path, name + " needs a genus-0 surface (closed, no handles); this one has genus " +
                                              std::to_string((2 - euler) / 2) + "; ccf2, aef and enaf run on any genus");
  }
}

}  // namespace

const char* flow_name(FlowKind kind) { return kNames[static_cast<std::size_t>(kind)]; }

std::optional<FlowKind> flow_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (name == kNames[i]) return static_cast<FlowKind>(i);
  }
  return std::nullopt;
}

const std::vector<FlowKind>& all_flows() {
  static const std::vector<FlowKind> kinds{FlowKind::kCcf0, FlowKind::kCcf1, FlowKind::kCcf2, FlowKind::kCmcf,
                                           FlowKind::kIif,  FlowKind::kEnaf, FlowKind::kAef};
  return kinds;
}

bool flow_needs_genus0(FlowKind kind) { return kind == FlowKind::kCmcf || kind == FlowKind::kIif; }

bool flow_needs_closed(FlowKind kind) {
  return kind != FlowKind::kEnaf && kind != FlowKind::kAef;
}

std::unique_ptr<Flow> make_flow(FlowKind kind, const Mesh& mesh, const FlowOptions& options) {
  check_surface(kind, mesh);
  switch (kind) {
    case FlowKind::kCcf0: return flow_detail::make_ccf(0, mesh, options);
    case FlowKind::kCcf1: return flow_detail::make_ccf(1, mesh, options);
    case FlowKind::kCcf2: return flow_detail::make_ccf(2, mesh, options);
    case FlowKind::kCmcf: return flow_detail::make_cmcf(mesh, options);
    case FlowKind::kIif: return flow_detail::make_iif(mesh, options);
    case FlowKind::kEnaf: return flow_detail::make_enaf(mesh, options);
    case FlowKind::kAef: return flow_detail::make_aef(mesh, options);
  }
  throw UsageError("unknown flow");
}

}  // namespace flowfold
