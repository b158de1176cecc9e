// Reading a flowfold-net file back (unfold/net_json.h): an untrusted file, so every size, id and number is
// checked before it is used, and the net is verified (check_net and an overlap count) before layout sees it.
#include <nlohmann/json.hpp>

#include <cmath>
#include <unordered_map>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/read_file.h"
#include "mesh/topology.h"
#include "unfold/net_check.h"
#include "unfold/net_json.h"
#include "unfold/net_overlap_index.h"

namespace flowfold {

namespace {

using Json = nlohmann::json;

constexpr uintmax_t kMaxNetBytes = uintmax_t{1} << 30;  // a million-face net is about 400 MB

// The reasons are one line each: what is wrong and where ("pieces[2].faces[5].uv").
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(path_, reason); }

  const Json& member(const Json& object, const char* key, const std::string& where) const {
    if (!object.is_object()) fail(where + " is not an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where + " has no \"" + key + "\"");
    return *it;
  }
  const Json& array(const Json& object, const char* key, const std::string& where, size_t max) const {
    const Json& a = member(object, key, where);
    if (!a.is_array()) fail(where + "." + key + " is not an array");
    if (a.size() > max) fail(where + "." + key + " has " + std::to_string(a.size()) + " entries, more than " + std::to_string(max));
    return a;
  }
  long integer(const Json& v, const std::string& where, long lo, long hi) const {
    if (!v.is_number_integer()) fail(where + " is not an integer");
    const long x = v.get<long>();
    if (x < lo || x > hi) fail(where + " is " + std::to_string(x) + ", outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  double number(const Json& v, const std::string& where) const {
    if (!v.is_number()) fail(where + " is not a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where + " is not finite");
    return x;
  }
  template <int N>
  Eigen::Matrix<double, N, 1> point(const Json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != N) fail(where + " is not " + std::to_string(N) + " numbers");
    Eigen::Matrix<double, N, 1> p;
    for (int i = 0; i < N; ++i) p[i] = number(v[i], where);
    return p;
  }

 private:
  std::string path_;
};

Json parse(const std::string& path, const std::string& bytes) {
  if (bytes.empty()) throw InputError(path, "empty file, not a flowfold-net JSON");
  if (size_t at = json_too_deep_at(bytes); at != std::string::npos)
    throw InputError(path, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels at byte " + std::to_string(at));
  try {
    return Json::parse(bytes);
  } catch (const Json::parse_error& e) {
    const bool truncated = e.byte >= bytes.size();
    throw InputError(path, std::string(truncated ? "truncated JSON" : "not valid JSON") + " at byte " +
                               std::to_string(e.byte));
  }
}

}  // namespace

LoadedNet read_net_json(const std::string& path) {
  const FileRead file = read_regular_file(path, kMaxNetBytes);
  if (!file.error.empty()) throw InputError(path, file.error);
  const Json j = parse(path, file.bytes);
  const Reader r(path);
  if (!j.is_object() || !j.contains("format") || j["format"] != "flowfold-net")
    r.fail("not a flowfold-net file (no \"format\": \"flowfold-net\")");
  if (r.integer(r.member(j, "version", "the file"), "version", 0, 1000) != 1) r.fail("version is not 1");
  if (!j.contains("mesh"))
    r.fail("no \"mesh\" section (written by an older flowfold): unfold the model again with --net-json");

  LoadedNet out;
  Mesh& mesh = out.mesh;
  Net& net = out.net;
  mesh.source_path = path;
  // Every count is bounded by what the file can hold: a vertex takes at least 7 bytes ("[0,0,0]").
  const size_t max_items = file.bytes.size() / 7 + 1;
  const Json& m = r.member(j, "mesh", "the file");
  const Json& vertices = r.array(m, "vertices", "mesh", max_items);
  const Json& faces = r.array(m, "faces", "mesh", max_items);
  const Json& ids = r.array(m, "face_ids", "mesh", max_items);
  const Json& source = r.member(j, "source", "the file");
  const long nv = r.integer(r.member(source, "vertices", "source"), "source.vertices", 0, 1L << 40);
  const long nf = r.integer(r.member(source, "faces", "source"), "source.faces", 0, 1L << 40);
  if (nv != static_cast<long>(vertices.size()))
    r.fail("source.vertices says " + std::to_string(nv) + ", mesh.vertices has " + std::to_string(vertices.size()));
  if (nf != static_cast<long>(faces.size()))
    r.fail("source.faces says " + std::to_string(nf) + ", mesh.faces has " + std::to_string(faces.size()));
  if (ids.size() != faces.size()) r.fail("mesh.face_ids has " + std::to_string(ids.size()) + " entries for " + std::to_string(faces.size()) + " faces");
  if (faces.empty()) r.fail("the net has no faces");
  if (const auto& sp = source.find("path"); sp != source.end() && sp->is_string()) out.source_path = sp->get<std::string>();

  for (size_t v = 0; v < vertices.size(); ++v) mesh.positions.push_back(r.point<3>(vertices[v], "mesh.vertices[" + std::to_string(v) + "]"));
  std::unordered_map<long, int> index_of_id;
  for (size_t f = 0; f < faces.size(); ++f) {
    const std::string where = "mesh.faces[" + std::to_string(f) + "]";
    if (!faces[f].is_array() || faces[f].size() != 3) r.fail(where + " is not 3 vertex indices");
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = static_cast<int>(r.integer(faces[f][k], where, 0, nv - 1));
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) r.fail(where + " repeats a vertex");
    mesh.faces.push_back(t);
    const long id = r.integer(ids[f], "mesh.face_ids[" + std::to_string(f) + "]", 0, 1L << 40);
    if (!index_of_id.emplace(id, static_cast<int>(f)).second) r.fail("face id " + std::to_string(id) + " appears twice in mesh.face_ids");
    mesh.face_id.push_back(static_cast<int>(id));
  }
  mesh.face_polygon = mesh.face_id;
  mesh.face_material.assign(mesh.faces.size(), -1);

  net.scale = r.number(r.member(j, "scale", "the file"), "scale");
  if (!(net.scale > 0)) r.fail("scale must be positive");
  if (const auto it = j.find("method"); it != j.end() && it->is_string()) net.method = it->get<std::string>();
  if (const auto it = j.find("approximated"); it != j.end()) {
    if (!it->is_boolean()) r.fail("approximated is not true or false");
    net.approximated = it->get<bool>();
  }
  if (const auto it = j.find("flat_length_error"); it != j.end()) {
    net.flat_length_error = r.number(*it, "flat_length_error");
    // The flattening tolerance bounds it (1 - cos 2°): more would let any length through.
    if (net.flat_length_error < 0 || net.flat_length_error > 1e-3) r.fail("flat_length_error must be in [0, 0.001]");
  }
  const int n = mesh.num_faces();
  net.parent.assign(n, -2);
  net.corners.assign(n, {});
  net.positions.assign(mesh.positions.size(), Vec3(NAN, NAN, NAN));
  std::vector<int> region(n, -1);
  bool any_region = false;
  const Json& pieces = r.array(j, "pieces", "the file", max_items);
  std::vector<long> parent_id(n, -1);
  for (size_t p = 0; p < pieces.size(); ++p) {
    const std::string pw = "pieces[" + std::to_string(p) + "]";
    const Json& list = r.array(pieces[p], "faces", pw, max_items);
    if (list.empty()) r.fail(pw + " has no faces");
    NetPiece piece;
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string where = pw + ".faces[" + std::to_string(i) + "]";
      const long id = r.integer(r.member(list[i], "face", where), where + ".face", 0, 1L << 40);
      const auto found = index_of_id.find(id);
      if (found == index_of_id.end()) r.fail(where + ": face " + std::to_string(id) + " is not in mesh.face_ids");
      const int f = found->second;
      if (net.parent[f] != -2) r.fail(where + ": face " + std::to_string(id) + " is listed twice");
      parent_id[f] = r.integer(r.member(list[i], "parent", where), where + ".parent", -1, 1L << 40);
      net.parent[f] = -1;
      const Json& xyz = r.member(list[i], "xyz", where);
      const Json& uv = r.member(list[i], "uv", where);
      if (!xyz.is_array() || xyz.size() != 3) r.fail(where + ".xyz is not 3 points");
      if (!uv.is_array() || uv.size() != 3) r.fail(where + ".uv is not 3 points");
      for (int k = 0; k < 3; ++k) {
        net.corners[f][k] = r.point<2>(uv[k], where + ".uv");
        const Vec3 q = r.point<3>(xyz[k], where + ".xyz");
        Vec3& at = net.positions[mesh.faces[f][k]];
        // One vertex, one position: the corners of every face at a vertex must agree exactly.
        if (std::isnan(at.x())) at = q;
        else if (at != q) r.fail(where + ".xyz corner " + std::to_string(k) + " is not where the other faces at vertex " +
                                 std::to_string(mesh.faces[f][k]) + " have it");
      }
      if (const auto it = list[i].find("flat_face"); it != list[i].end()) {
        region[f] = static_cast<int>(r.integer(*it, where + ".flat_face", 0, n));
        any_region = true;
      }
      piece.faces.push_back(f);
    }
    piece.root = piece.faces.front();
    net.pieces.push_back(std::move(piece));
  }
  for (int f = 0; f < n; ++f) {
    if (net.parent[f] == -2) r.fail("face " + std::to_string(mesh.face_id[f]) + " is in no piece");
    if (parent_id[f] >= 0) {
      const auto found = index_of_id.find(parent_id[f]);
      if (found == index_of_id.end()) r.fail("face " + std::to_string(mesh.face_id[f]) + " has parent " + std::to_string(parent_id[f]) + ", which is not a face");
      net.parent[f] = found->second;
    }
  }
  for (const Vec3& p : net.positions)
    if (std::isnan(p.x())) r.fail("a vertex of mesh.vertices is a corner of no face");
  if (any_region) net.face_region = region;

  // The net itself: one tree per piece over shared edges, congruent to the model, not mirrored, no overlaps.
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  NetCheckOptions co;
  co.count_overlaps = false;  // counted below with the index, O(n log n) instead of O(n²)
  const NetCheck check = check_net(mesh, topo, net, co);
  if (!check.ok) r.fail("not a valid net: " + check.problems.front());
  const OverlapIndex index = net_overlap_index(mesh, net);
  if (index.total() > 0) {
    const int f = index.overlapping_faces().front(), g = index.partners(f).front();
    r.fail("not a valid net: " + std::to_string(index.total()) + " overlapping face pair(s), e.g. faces " +
           std::to_string(mesh.face_id[f]) + " and " + std::to_string(mesh.face_id[g]));
  }
  net.overlaps = 0;
  return out;
}

}  // namespace flowfold
