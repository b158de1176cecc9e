// `flowfold info FILE [--json] [--weld-tolerance T]`: what the loader read and what validation found.
// Exit 0 when the surface can be unfolded, 4 (kExitTopology) when not, 3 for an unreadable file.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command.h"
#include "core/error.h"
#include "mesh/load.h"
#include "mesh/validate.h"

namespace flowfold::cli {

namespace {

struct InfoArgs {
  std::string path;
  bool json = false;
  double weld_tolerance = LoadOptions{}.weld_tolerance;
};

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// The same verdict and reason as require_unfoldable(report, info, path), which sets the exit code.
bool unfoldable(const LoadInfo& info, const MeshReport& r) { return info.input_triangles > 0 && r.unfoldable(); }
std::string problem(const LoadInfo& info, const MeshReport& r) {
  return info.input_triangles == 0 ? no_triangles_problem(info) : r.problem();
}

std::string vec(const Vec3& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

nlohmann::ordered_json to_json(const std::string& path, const LoadInfo& info, const Mesh& mesh,
                               const MeshReport& r) {
  using J = nlohmann::ordered_json;
  J j;
  j["file"] = path;
  j["format"] = info.format;
  j["input"] = {{"vertices", info.input_vertices},
                {"polygons", info.input_polygons},
                {"triangles", info.input_triangles},
                {"points", info.points},
                {"line_segments", info.line_segments}};
  j["weld"] = {{"vertices_before", info.weld.vertices_before},
               {"vertices_after", info.weld.vertices_after},
               {"unreferenced", info.weld.unreferenced},
               {"tolerance", info.weld.tolerance}};
  j["vertices"] = r.vertices;
  j["faces"] = r.faces;
  j["edges"] = r.edges;
  j["boundary_edges"] = r.boundary_edges;
  j["boundary_loops"] = r.boundary_loops;
  J comps = J::array();
  for (const ComponentReport& c : r.components) {
    J jc = {{"faces", c.faces},   {"vertices", c.vertices},         {"edges", c.edges},
            {"euler", c.euler},   {"boundary_loops", c.boundary_loops}, {"orientable", c.orientable},
            {"area", c.area}};
    jc["genus"] = c.genus >= 0 ? J(c.genus) : J(nullptr);
    comps.push_back(jc);
  }
  j["components"] = comps;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["non_manifold_edges_left"] = r.non_manifold_edges_left;
  j["non_manifold_vertices_left"] = r.non_manifold_vertices_left;
  j["orientable"] = r.orientable;
  j["non_orientable_components"] = r.non_orientable_components;
  j["non_finite_vertices"] = r.non_finite_vertices;
  j["repaired"] = {{"flipped_faces", r.flipped_faces},
                   {"degenerate_faces", r.degenerate_faces},
                   {"duplicate_faces", r.duplicate_faces},
                   {"unused_vertices", r.unused_vertices},
                   {"split_vertices", r.split_vertices},
                   {"orientation_cuts", r.orientation_cuts},
                   {"orientation_cut_vertices", r.orientation_cut_vertices}};
  if (r.bbox.empty()) {
    j["bbox"] = nullptr;
  } else {
    j["bbox"] = {{"min", {r.bbox.min.x(), r.bbox.min.y(), r.bbox.min.z()}},
                 {"max", {r.bbox.max.x(), r.bbox.max.y(), r.bbox.max.z()}},
                 {"diagonal", r.bbox.diagonal()}};
  }
  j["area"] = r.area;
  j["uv"] = mesh.has_uv();
  J mats = J::array();
  for (const Material& m : mesh.materials) {
    J jm = {{"name", m.name}, {"base_color", m.base_color}};
    if (!m.texture_path.empty()) jm["texture"] = m.texture_path;
    else if (!m.texture_bytes.empty()) jm["texture"] = "embedded " + m.texture_mime + ", " +
                                                          std::to_string(m.texture_bytes.size()) + " bytes";
    mats.push_back(jm);
  }
  j["materials"] = mats;
  j["warnings"] = info.warnings;
  j["unfoldable"] = unfoldable(info, r);
  if (!unfoldable(info, r)) j["problem"] = problem(info, r);
  return j;
}

std::string to_text(const std::string& path, const LoadInfo& info, const Mesh& mesh, const MeshReport& r) {
  std::ostringstream o;
  o << path << ": " << info.format << ", " << info.input_vertices << " vertices and " << info.input_polygons
    << " polygons read\n";
  o << "  welded       " << info.weld.vertices_before << " -> " << info.weld.vertices_after << " vertices (tolerance "
    << num(info.weld.tolerance) << ")";
  if (info.weld.unreferenced > 0) o << ", " << info.weld.unreferenced << " unreferenced dropped";
  o << "\n";
  o << "  surface      " << r.vertices << " vertices, " << r.faces << " faces, " << r.edges << " edges, area "
    << num(r.area) << "\n";
  o << "  components   " << r.components.size() << "\n";
  const size_t shown = std::min<size_t>(r.components.size(), 10);
  for (size_t i = 0; i < shown; ++i) {
    const ComponentReport& c = r.components[i];
    o << "    #" << i << ": " << c.faces << " faces, chi " << c.euler << ", "
      << (c.boundary_loops == 0 ? std::string("closed") : std::to_string(c.boundary_loops) + " boundary loops")
      << ", " << (c.orientable ? "genus " + std::to_string(c.genus) : std::string("non-orientable")) << "\n";
  }
  if (shown < r.components.size()) o << "    ... " << r.components.size() - shown << " more\n";
  o << "  boundary     " << r.boundary_loops << " loops, " << r.boundary_edges << " edges\n";
  o << "  manifold     " << r.non_manifold_edges << " non-manifold edges, " << r.non_manifold_vertices
    << " non-manifold vertices" << (r.non_manifold_edges + r.non_manifold_vertices > 0
                                         ? ", " + std::to_string(r.non_manifold_edges_left) + " and " +
                                               std::to_string(r.non_manifold_vertices_left) + " left after the split"
                                         : std::string())
    << "\n";
  o << "  orientable   " << (r.orientable ? "yes" : "no");
  if (r.orientation_cuts > 0)
    o << " after orientation cuts: " << r.non_orientable_components << " non-orientable component"
      << (r.non_orientable_components == 1 ? "" : "s") << " (first conflict at input face "
      << r.first_non_orientable_face << ") cut along " << r.orientation_cuts << " edge"
      << (r.orientation_cuts == 1 ? "" : "s");
  o << "\n";
  o << "  non-finite   " << r.non_finite_vertices << " vertices\n";
  o << "  repaired     " << r.flipped_faces << " faces flipped, " << r.degenerate_faces << " degenerate and "
    << r.duplicate_faces << " duplicate faces removed, " << r.unused_vertices << " unused vertices removed, "
    << r.split_vertices << " vertices split where fans touch";
  if (r.orientation_cuts > 0)
    o << ", " << r.orientation_cuts << (r.orientation_cuts == 1 ? " edge" : " edges") << " cut for orientation ("
      << r.orientation_cut_vertices
      << " vertices added)";
  o << "\n";
  if (!r.bbox.empty())
    o << "  bbox         " << vec(r.bbox.min) << " .. " << vec(r.bbox.max) << ", diagonal " << num(r.bbox.diagonal())
      << "\n";
  o << "  uv           " << (mesh.has_uv() ? "yes" : "no") << ", " << mesh.materials.size() << " materials\n";
  for (const Material& m : mesh.materials) {
    o << "    " << (m.name.empty() ? std::string("(unnamed)") : m.name);
    if (!m.texture_path.empty()) o << ": texture " << m.texture_path;
    else if (!m.texture_bytes.empty()) o << ": embedded " << m.texture_mime << " texture";
    o << "\n";
  }
  for (const std::string& w : info.warnings) o << "  warning      " << w << "\n";
  o << "  unfoldable   " << (unfoldable(info, r) ? "yes" : "no: " + problem(info, r)) << "\n";
  return o.str();
}

std::function<int()> setup_info(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "Report what flowfold reads from a model and whether it can be unfolded");
  cmd->add_option("FILE", args->path, "Model: glTF/GLB, OBJ, STL, PLY or OFF")->required();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->add_option("--weld-tolerance", args->weld_tolerance,
                  "Weld corners closer than this fraction of the bounding-box diagonal (default 1e-7)");
  return [args, &global]() {
    if (!(args->weld_tolerance >= 0 && args->weld_tolerance < 1))
      throw UsageError("--weld-tolerance must be in [0, 1)");
    LoadInfo info;
    LoadOptions load;
    load.weld_tolerance = args->weld_tolerance;
    load.limits = global.limits;
    Mesh mesh = load_mesh(args->path, load, info);
    MeshReport report = validate_mesh(mesh, {});
    if (args->json) std::cout << to_json(args->path, info, mesh, report).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
    else std::cout << to_text(args->path, info, mesh, report);
    std::cout.flush();
    require_unfoldable(report, info, args->path);
    return static_cast<int>(kExitOk);
  };
}

const Registrar reg("info", setup_info);

}  // namespace

}  // namespace flowfold::cli
