// Wavefront OBJ (+ MTL): v, vt, f (n-gons, negative indices, v/vt/vn), usemtl, mtllib, map_Kd, Kd, d/Tr.
// Points (p) and lines (l) are counted, not unfolded; everything else (vn, g, o, s, curves) is ignored.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.h"
#include "mesh/polygon.h"
#include "mesh/readers.h"
#include "mesh/safe_path.h"
#include "mesh/text_scan.h"

namespace flowfold::io {

namespace {

struct ObjState {
  const ReadContext& context;
  ReadResult result;
  std::vector<Vec2> uvs;
  std::map<std::string, int> material_index;
  int current_material = -1;
  int polygons = 0;
  bool any_uv = false;
  int skipped_faces = 0;
  std::set<std::string> mtl_named;  // references as written, each resolved once
  std::set<std::string> mtl_read;   // canonical paths: each material library is read once, however often named

  [[noreturn]] void fail(int line_no, const std::string& why) const {
    throw InputError(context.path, "line " + std::to_string(line_no) + ": " + why);
  }
};

// Joins lines ending in a backslash (OBJ line continuation).
std::string_view logical_line(std::string_view text, size_t& pos, int& line_no, std::string& buffer, bool& ok) {
  std::string_view line;
  ok = next_line(text, pos, line);
  if (!ok) return {};
  ++line_no;
  if (line.empty() || line.back() != '\\') return line;
  buffer.assign(line.substr(0, line.size() - 1));
  while (next_line(text, pos, line)) {
    ++line_no;
    buffer += ' ';
    if (!line.empty() && line.back() == '\\') {
      buffer.append(line.substr(0, line.size() - 1));
    } else {
      buffer.append(line);
      break;
    }
  }
  return buffer;
}

std::string rest_of_line(std::string_view line, std::string_view keyword) {
  size_t at = line.find(keyword);
  std::string_view rest = line.substr(at + keyword.size());
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t' || rest.back() == '\r')) rest.remove_suffix(1);
  return std::string(rest);
}

int material_for(ObjState& s, const std::string& name) {
  auto it = s.material_index.find(name);
  if (it != s.material_index.end()) return it->second;
  Material m;
  m.name = name;
  s.result.mesh.materials.push_back(m);
  int id = static_cast<int>(s.result.mesh.materials.size()) - 1;
  s.material_index[name] = id;
  return id;
}

void read_mtl(ObjState& s, const std::string& reference) {
  if (!s.mtl_named.insert(reference).second) return;  // named again: nothing new to resolve or read
  std::string path = resolve_reference(s.context.path, s.context.folder, reference, false);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    s.result.warnings.push_back("material library \"" + reference + "\" not found; materials left default");
    return;
  }
  const std::string identity = std::filesystem::weakly_canonical(path, ec).string();
  if (!s.mtl_read.insert(ec ? path : identity).second) return;
  std::string text = without_utf8_bom(read_whole_file(path, s.context.limits.file_bytes()));
  std::string mtl_prefix = reference;
  for (char& c : mtl_prefix)
    if (c == '\\') c = '/';
  mtl_prefix = mtl_prefix.substr(0, mtl_prefix.find_last_of('/') + 1);
  size_t pos = 0;
  std::string_view line;
  std::vector<std::string_view> tok;
  int current = -1;
  while (next_line(text, pos, line)) {
    split_tokens(line, tok);
    if (tok.empty() || tok[0][0] == '#') continue;
    if (tok[0] == "newmtl") {
      current = material_for(s, rest_of_line(line, "newmtl"));
    } else if (current < 0) {
      continue;
    } else if (tok[0] == "Kd" && tok.size() >= 4) {
      Material& m = s.result.mesh.materials[current];
      for (int k = 0; k < 3; ++k)
        if (auto v = parse_double(tok[k + 1]); v && *v >= 0 && *v <= 1) m.base_color[k] = *v;
    } else if ((tok[0] == "d" || tok[0] == "Tr") && tok.size() >= 2) {
      if (auto v = parse_double(tok[1]); v && *v >= 0 && *v <= 1)
        s.result.mesh.materials[current].base_color[3] = tok[0] == "d" ? *v : 1.0 - *v;
    } else if (tok[0] == "map_Kd" && tok.size() >= 2) {
      // Options (-s 1 1 1, -clamp on, ...) come first; the file name is the last token.
      std::string ref(tok.back());
      // map_Kd is relative to the MTL file, which may sit in a subfolder of the model's folder; either way the
      // texture must stay inside the model's folder.
      std::string tex = resolve_reference(s.context.path, s.context.folder, mtl_prefix + ref, false);
      if (std::filesystem::is_regular_file(tex, ec)) {
        Material& m = s.result.mesh.materials[current];
        m.texture_path = tex;
        for (size_t i = 1; i + 2 < tok.size(); ++i)
          if (tok[i] == "-clamp" && tok[i + 1] == "on") m.wrap_u = m.wrap_v = TextureWrap::clamp_to_edge;
      } else {
        s.result.warnings.push_back("texture \"" + ref + "\" not found; left out");
      }
    }
  }
}

// One corner "v", "v/vt", "v//vn" or "v/vt/vn"; OBJ indices are 1-based, negative ones count back from the end.
void parse_corner(ObjState& s, int line_no, std::string_view token, int& v, int& vt) {
  auto resolve = [&](std::string_view part, int count, const char* what) -> int {
    auto i = parse_int(part);
    if (!i) s.fail(line_no, std::string("bad ") + what + " index \"" + std::string(part) + "\"");
    int64_t idx = *i > 0 ? *i - 1 : count + *i;
    if (*i == 0 || idx < 0 || idx >= count)
      s.fail(line_no, std::string(what) + " index " + std::to_string(*i) + " out of range (" + std::to_string(count) +
                          " defined so far)");
    return static_cast<int>(idx);
  };
  size_t slash = token.find('/');
  v = resolve(token.substr(0, slash), s.result.mesh.num_vertices(), "vertex");
  vt = -1;
  if (slash == std::string_view::npos) return;
  std::string_view rest = token.substr(slash + 1);
  size_t slash2 = rest.find('/');
  std::string_view t = rest.substr(0, slash2);
  if (!t.empty()) vt = resolve(t, static_cast<int>(s.uvs.size()), "texture coordinate");
}

}  // namespace

ReadResult read_obj(std::string_view text, const ReadContext& context) {
  ObjState s{context, {}, {}, {}, -1, 0, false, 0, {}, {}};
  Mesh& mesh = s.result.mesh;
  size_t pos = 0;
  int line_no = 0;
  std::string buffer;
  std::vector<std::string_view> tok;
  std::vector<int> corners, corner_uv;
  bool recognised = false;
  for (;;) {
    bool ok = false;
    std::string_view line = logical_line(text, pos, line_no, buffer, ok);
    if (!ok) break;
    split_tokens(line, tok);
    if (tok.empty() || tok[0][0] == '#') continue;
    const std::string_view key = tok[0];
    if (key == "v") {
      if (tok.size() < 4) s.fail(line_no, "vertex needs three coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        auto x = parse_double(tok[k + 1]);
        if (!x) s.fail(line_no, "bad coordinate \"" + printable(tok[k + 1]) + "\"");
        p[k] = *x;
      }
      mesh.positions.push_back(p);
      recognised = true;
    } else if (key == "vt") {
      if (tok.size() < 2) s.fail(line_no, "texture coordinate needs a value");
      auto u = parse_double(tok[1]);
      auto v = tok.size() >= 3 ? parse_double(tok[2]) : std::optional<double>(0.0);
      if (!u || !v) s.fail(line_no, "bad texture coordinate");
      s.uvs.emplace_back(*u, 1.0 - *v);  // OBJ's v grows up from the image's bottom; Mesh::corner_uv's grows down
    } else if (key == "f" || key == "fo") {
      corners.clear();
      corner_uv.clear();
      for (size_t k = 1; k < tok.size(); ++k) {
        int v = -1, vt = -1;
        parse_corner(s, line_no, tok[k], v, vt);
        corners.push_back(v);
        corner_uv.push_back(vt);
      }
      if (corners.size() < 3) {
        ++s.skipped_faces;
        continue;
      }
      const int polygon = s.polygons++;
      bool has_uv = true;
      for (int vt : corner_uv) has_uv = has_uv && vt >= 0;
      if (has_uv && !s.any_uv) {
        s.any_uv = true;
        mesh.corner_uv.resize(mesh.faces.size(), {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(),
                                                  Eigen::Vector2f::Zero()});
      }
      for (const auto& t : add_polygon_faces(mesh, corners, polygon, s.current_material)) {
        if (s.any_uv) {
          std::array<Eigen::Vector2f, 3> uv;
          for (int k = 0; k < 3; ++k)
            uv[k] = has_uv ? Eigen::Vector2f(s.uvs[corner_uv[t[k]]].cast<float>()) : Eigen::Vector2f::Zero();
          mesh.corner_uv.push_back(uv);
        }
      }
      recognised = true;
    } else if (key == "usemtl") {
      s.current_material = material_for(s, rest_of_line(line, "usemtl"));
    } else if (key == "mtllib") {
      if (tok.size() < 2) continue;
      // Names may hold spaces; try the whole rest of the line first, then each token.
      std::string whole = rest_of_line(line, "mtllib");
      std::vector<std::string> refs;
      if (tok.size() == 2) refs.push_back(whole);
      else
        for (size_t k = 1; k < tok.size(); ++k) refs.emplace_back(tok[k]);
      for (const std::string& r : refs) read_mtl(s, r);
    } else if (key == "p" || key == "l") {
      // Points and polylines are listed (for the no-triangles message) but not unfolded.
      const int n = static_cast<int>(tok.size()) - 1;
      if (key == "p") s.result.points += n;
      else s.result.line_segments += std::max(0, n - 1);
    } else if (key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" ||
               key == "mg" || key == "usemap" || key == "maplib" || key == "lod" || key == "shadow_obj" ||
               key == "trace_obj" || key == "ctech" || key == "stech" || key == "cstype" || key == "deg" ||
               key == "curv" || key == "curv2" || key == "surf" || key == "parm" || key == "end" || key == "bmat" ||
               key == "step" || key == "trim" || key == "hole" || key == "scrv" || key == "sp" || key == "con" ||
               key == "call" || key == "csh" || key == "bevel" || key == "c_interp" || key == "d_interp") {
      continue;
    } else {
      s.fail(line_no, "not an OBJ statement: \"" + printable(key) + "\"");
    }
  }
  if (!recognised) throw InputError(context.path, "no OBJ vertices or faces found");
  if (s.skipped_faces > 0)
    s.result.warnings.push_back(std::to_string(s.skipped_faces) + " faces with fewer than 3 corners skipped");
  return std::move(s.result);
}

}  // namespace flowfold::io
