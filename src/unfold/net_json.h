#pragma once
// The flowfold-net JSON format (docs in ../shared/DESIGN.md, "Net JSON"): a contract other tools read.
//   {"format": "flowfold-net", "version": 1, "source": {"path", "faces", "vertices"}, "method", "approximated",
//    "scale", "overlaps", ["approximation": {"flow", "step", "steps", "hausdorff"} when approximated,] "pieces": [{"faces": [{"face", "parent", "xyz": [[x,y,z]×3], "uv": [[u,v]×3]}]}]}
// `face` and `parent` are INPUT face ids (Mesh::face_id), −1 for a piece's root; faces are listed parents first;
// `xyz` are net.positions at the face's corners (mesh.faces order), `uv` the net's 2D corners in the same order.
#include <string>

#include "mesh/mesh.h"
#include "unfold/net.h"

namespace flowfold {

/// The JSON text, one line per face, deterministic (doubles printed so that they read back exactly).
std::string net_to_json(const Mesh& mesh, const Net& net);

/// A net read back with the model it unfolds.
struct LoadedNet {
  Mesh mesh;   ///< vertices and faces from the file's "mesh" (no materials, UVs or textures); source_path = `path`
  Net net;     ///< checked by check_net: one forest over the faces, lengths congruent, no overlaps
  std::string source_path;  ///< "source"."path": the model the net was made from
};

/// Reads a flowfold-net file (an untrusted file): at most 1 GiB, nesting checked before parsing, every count,
/// id, index and number checked against the others, the tree and the 2D corners verified (check_net, no
/// overlaps allowed). \throw InputError naming `path` and the first cause (exit 3).
LoadedNet read_net_json(const std::string& path);

/// Writes net_to_json atomically to `path`. \throw OutputError when it cannot be written.
void write_net_json(const std::string& path, const Mesh& mesh, const Net& net);

}  // namespace flowfold
