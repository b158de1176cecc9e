#include "unfold/net_json.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "mesh/topology.h"
#include "unfold/cut_figures.h"

namespace flowfold {

std::string net_to_json(const Mesh& mesh, const Net& net) {
  using Json = nlohmann::ordered_json;  // keys in the documented order
  Json j;
  j["format"] = "flowfold-net";
  j["version"] = 1;
  j["source"] = {{"path", mesh.source_path}, {"faces", mesh.num_faces()}, {"vertices", mesh.num_vertices()}};
  j["method"] = net.method;
  j["approximated"] = net.approximated;
  j["scale"] = net.scale;
  j["overlaps"] = net.overlaps;
  j["flat_length_error"] = net.flat_length_error;
  if (net.approximated)
    j["approximation"] = {{"flow", net.approximation.flow},
                          {"step", net.approximation.step},
                          {"steps", net.approximation.steps},
                          {"hausdorff", net.approximation.hausdorff}};
  if (net.num_faces() == mesh.num_faces()) {
    const CutFigures seams = cut_figures(mesh, build_topology(mesh.num_vertices(), mesh.faces), net);
    j["seams"] = {{"faces", seams.faces},           {"flat_faces", seams.flat_faces},
                  {"glued_edges", seams.glued_edges}, {"flat_cuts", seams.flat_cuts},
                  {"closed_cuts", seams.closed_cuts}, {"cut_length", seams.cut_length},
                  {"flat_cut_length", seams.flat_cut_length}};
  }
  Json pieces = Json::array();
  auto input_id = [&](int f) {
    return f < 0 ? -1 : (f < static_cast<int>(mesh.face_id.size()) ? mesh.face_id[f] : f);
  };
  for (const auto& piece : net.pieces) {
    Json faces = Json::array();
    for (int f : piece.faces) {
      Json xyz = Json::array(), uv = Json::array();
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = net.positions[mesh.faces[f][k]];
        xyz.push_back({p.x(), p.y(), p.z()});
        uv.push_back({net.corners[f][k].x(), net.corners[f][k].y()});
      }
      Json face = {{"face", input_id(f)}, {"parent", input_id(net.parent[f])}, {"xyz", xyz}, {"uv", uv}};
      if (f < static_cast<int>(net.face_region.size()) && net.face_region[f] >= 0) face["flat_face"] = net.face_region[f];
      faces.push_back(face);
    }
    pieces.push_back({{"faces", faces}});
  }
  j["pieces"] = pieces;
  // The model itself (its own positions, not an approximation's), so `flowfold layout` can lay the net out
  // again without the model file: vertices, faces by vertex index, and each face's input id.
  Json vertices = Json::array(), faces = Json::array(), ids = Json::array();
  for (const Vec3& p : mesh.positions) vertices.push_back({p.x(), p.y(), p.z()});
  for (int f = 0; f < mesh.num_faces(); ++f) {
    faces.push_back({mesh.faces[f][0], mesh.faces[f][1], mesh.faces[f][2]});
    ids.push_back(input_id(f));
  }
  j["mesh"] = {{"vertices", vertices}, {"faces", faces}, {"face_ids", ids}};
  // One line per face keeps big nets readable and diffable; dump() prints doubles so they read back exactly.
  std::string out = "{\n";
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) out += ",\n";
    first = false;
    out += " " + Json(it.key()).dump() + ": ";
    if (it.key() == "mesh") {
      out += "{";
      bool first_key = true;
      for (auto m = it.value().begin(); m != it.value().end(); ++m) {
        out += std::string(first_key ? "\n" : ",\n") + "  " + Json(m.key()).dump() + ": [";
        first_key = false;
        if (m.key() == "face_ids") {  // plain numbers: one line
          out += m.value().dump().substr(1);
          continue;
        }
        for (size_t i = 0; i < m.value().size(); ++i) out += (i ? ",\n   " : "\n   ") + m.value()[i].dump();
        out += "\n  ]";
      }
      out += "\n }";
      continue;
    }
    if (it.key() != "pieces") {
      out += it.value().dump();
      continue;
    }
    out += "[";
    for (size_t p = 0; p < it.value().size(); ++p) {
      out += p ? ",\n  {\"faces\": [\n" : "\n  {\"faces\": [\n";
      const Json& piece_faces = it.value()[p]["faces"];
      for (size_t i = 0; i < piece_faces.size(); ++i)
        out += "   " + piece_faces[i].dump() + (i + 1 < piece_faces.size() ? ",\n" : "\n");
      out += "  ]}";
    }
    out += "\n ]";
  }
  out += "\n}\n";
  return out;
}

void write_net_json(const std::string& path, const Mesh& mesh, const Net& net) {
  write_file_atomically(path, net_to_json(mesh, net));
}

}  // namespace flowfold
