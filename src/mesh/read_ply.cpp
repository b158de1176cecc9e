// PLY, ASCII and binary (little and big endian): vertex x/y/z (+ u/v, s/t or texture_u/texture_v), face
// vertex_indices / vertex_index lists (n-gons triangulated) and optional texcoord lists; other elements and
// properties are skipped. "comment TextureFile NAME" gives a texture (resolved inside the model's folder).
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "mesh/polygon.h"
#include "mesh/readers.h"
#include "mesh/safe_path.h"
#include "mesh/text_scan.h"

namespace flowfold::io {

namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64, kInvalid };

Type parse_type(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kInt8;
  if (s == "uchar" || s == "uint8") return Type::kUint8;
  if (s == "short" || s == "int16") return Type::kInt16;
  if (s == "ushort" || s == "uint16") return Type::kUint16;
  if (s == "int" || s == "int32") return Type::kInt32;
  if (s == "uint" || s == "uint32") return Type::kUint32;
  if (s == "float" || s == "float32") return Type::kFloat32;
  if (s == "double" || s == "float64") return Type::kFloat64;
  return Type::kInvalid;
}

int type_size(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8: return 1;
    case Type::kInt16:
    case Type::kUint16: return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32: return 4;
    case Type::kFloat64: return 8;
    default: return 0;
  }
}

bool is_integer(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

struct Property {
  std::string name;
  Type type = Type::kInvalid;
  bool list = false;
  Type count_type = Type::kInvalid;
};

struct Element {
  std::string name;
  int64_t count = 0;
  std::vector<Property> properties;
};

enum class Encoding { kAscii, kLittle, kBig };

// Reads values one at a time from the body, in the file's encoding; every read is bounds-checked.
class Body {
 public:
  Body(std::string_view bytes, size_t pos, Encoding enc, const std::string& path)
      : bytes_(bytes), pos_(pos), enc_(enc), path_(path) {}

  double value(Type t) {
    if (enc_ == Encoding::kAscii) return ascii_value(t);
    const int n = type_size(t);
    if (pos_ + n > bytes_.size()) throw InputError(path_, "truncated PLY: data ends early");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    if ((enc_ == Encoding::kBig) == (std::endian::native == std::endian::little))
      for (int i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::kInt8: return static_cast<int8_t>(b[0]);
      case Type::kUint8: return b[0];
      case Type::kInt16: { int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kUint16: { uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::kInt32: { int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kUint32: { uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::kFloat64: { double v; std::memcpy(&v, b, 8); return v; }
      default: throw InputError(path_, "bad PLY property type");
    }
  }
  size_t remaining() const { return bytes_.size() - pos_; }
  bool ascii() const { return enc_ == Encoding::kAscii; }
  /// What the next values belong to, for the error message: element `e`'s item `i`, property `p`.
  void at(const std::string& e, int64_t i, const std::string& p, bool list_count) {
    element_ = &e, index_ = i, property_ = &p, list_count_ = list_count;
  }

 private:
  double ascii_value(Type t) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    if (start == pos_) throw InputError(path_, "truncated PLY: data ends early");
    std::string_view tok = bytes_.substr(start, pos_ - start);
    auto v = parse_double(tok);
    if (!v || (is_integer(t) && *v != std::floor(*v))) {
      // Line numbers are only counted here, on the way out.
      const int64_t line = 1 + std::count(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(start), '\n');
      std::string where;
      if (element_ != nullptr)
        where = " for " + *element_ + " " + std::to_string(index_) + ", property " + *property_ +
                (list_count_ ? " (the list's item count)" : "");
      throw InputError(path_, "line " + std::to_string(line) + ": bad PLY value \"" + printable(tok) + "\"" + where +
                                  (is_integer(t) ? ", expected an integer" : ", expected a number"));
    }
    return *v;
  }

  std::string_view bytes_;
  size_t pos_;
  Encoding enc_;
  const std::string& path_;
  const std::string* element_ = nullptr;
  int64_t index_ = 0;
  const std::string* property_ = nullptr;
  bool list_count_ = false;
};

}  // namespace

ReadResult read_ply(std::string_view bytes, const ReadContext& context) {
  const std::string& path = context.path;
  size_t header_end = bytes.find("end_header");
  if (bytes.substr(0, 3) != "ply" || header_end == std::string_view::npos)
    throw InputError(path, "not a PLY file (no \"ply\" ... \"end_header\" header)");
  std::string_view header = bytes.substr(0, header_end);
  size_t body_start = header_end + std::string_view("end_header").size();
  // The body starts after the end_header line's newline ("\r\n" tolerated).
  while (body_start < bytes.size() && bytes[body_start] != '\n') ++body_start;
  if (body_start < bytes.size()) ++body_start;

  Encoding enc = Encoding::kAscii;
  bool have_format = false;
  std::vector<Element> elements;
  std::vector<std::string> texture_files;
  std::vector<std::string> warnings;
  size_t pos = 0;
  std::string_view line;
  std::vector<std::string_view> tok;
  int line_no = 0;
  auto fail = [&](const std::string& why) {
    throw InputError(path, "PLY header line " + std::to_string(line_no) + ": " + why);
  };
  while (next_line(header, pos, line)) {
    ++line_no;
    split_tokens(line, tok);
    if (tok.empty() || line_no == 1) continue;
    if (tok[0] == "format") {
      if (tok.size() < 2) fail("format needs a value");
      if (tok[1] == "ascii") enc = Encoding::kAscii;
      else if (tok[1] == "binary_little_endian") enc = Encoding::kLittle;
      else if (tok[1] == "binary_big_endian") enc = Encoding::kBig;
      else fail("unknown format \"" + printable(tok[1]) + "\"");
      have_format = true;
    } else if (tok[0] == "comment" || tok[0] == "obj_info") {
      if (tok.size() >= 3 && (tok[1] == "TextureFile" || tok[1] == "texturefile")) texture_files.emplace_back(tok[2]);
    } else if (tok[0] == "element") {
      if (tok.size() < 3) fail("element needs a name and a count");
      auto n = parse_int(tok[2]);
      if (!n || *n < 0) fail("bad element count \"" + printable(tok[2]) + "\"");
      elements.push_back({std::string(tok[1]), *n, {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) fail("property before any element");
      Property p;
      if (tok.size() >= 5 && tok[1] == "list") {
        p.list = true;
        p.count_type = parse_type(tok[2]);
        p.type = parse_type(tok[3]);
        p.name = tok[4];
        if (p.count_type == Type::kInvalid || !is_integer(p.count_type)) fail("bad list count type");
      } else if (tok.size() >= 3) {
        p.type = parse_type(tok[1]);
        p.name = tok[2];
      } else {
        fail("property needs a type and a name");
      }
      if (p.type == Type::kInvalid) fail("unknown property type");
      elements.back().properties.push_back(p);
    } else {
      // Some exporters (old Blender) write a bare text line into the header: skip it, but say so.
      warnings.push_back("PLY header line " + std::to_string(line_no) + " ignored: \"" + printable(line) + "\"");
    }
  }
  if (!have_format) throw InputError(path, "PLY header without a format line");

  ReadResult result;
  result.warnings = std::move(warnings);
  Mesh& mesh = result.mesh;
  Body body(bytes, body_start, enc, path);
  // Claimed counts against the file: every element takes at least its fixed-size bytes (binary) or two
  // characters per property (ASCII).
  for (const Element& e : elements) {
    int64_t min_bytes = 0;
    for (const Property& p : e.properties) min_bytes += body.ascii() ? 2 : type_size(p.list ? p.count_type : p.type);
    if (min_bytes > 0 && e.count > static_cast<int64_t>(body.remaining()) / min_bytes)
      throw InputError(path, "PLY header claims " + std::to_string(e.count) + " " + e.name +
                                 " elements, more than the file can hold");
  }
  int uv_mode_vertex = 0;
  std::vector<Vec2> vertex_uv;
  bool face_uv = false;
  std::vector<int> corners;
  std::vector<double> list_values, texcoords;
  int polygon = 0;
  bool seen_vertex = false;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex";
    const bool is_face = e.name == "face";
    int px = -1, py = -1, pz = -1, pu = -1, pv = -1, pidx = -1, ptex = -1;
    for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
      const Property& p = e.properties[i];
      if (is_vertex && !p.list) {
        if (p.name == "x") px = i;
        if (p.name == "y") py = i;
        if (p.name == "z") pz = i;
        if (p.name == "u" || p.name == "s" || p.name == "texture_u" || p.name == "texture_s") pu = i;
        if (p.name == "v" || p.name == "t" || p.name == "texture_v" || p.name == "texture_t") pv = i;
      }
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) pidx = i;
      if (is_face && p.list && p.name == "texcoord") ptex = i;
    }
    if (is_vertex) {
      if (seen_vertex) throw InputError(path, "PLY with two vertex elements");
      seen_vertex = true;
      if (px < 0 || py < 0 || pz < 0) throw InputError(path, "PLY vertex element without x, y and z");
      mesh.positions.reserve(static_cast<size_t>(e.count));
      if (pu >= 0 && pv >= 0) uv_mode_vertex = 1;
    }
    if (is_face && pidx < 0) throw InputError(path, "PLY face element without vertex_indices");
    // An element without properties holds no bytes, so its count is unchecked by the file size: never loop on it.
    if (e.properties.empty()) continue;
    if (e.name == "edge") result.line_segments += e.count;
    for (int64_t i = 0; i < e.count; ++i) {
      Vec3 p = Vec3::Zero();
      Vec2 uv = Vec2::Zero();
      corners.clear();
      texcoords.clear();
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& prop = e.properties[k];
        if (body.ascii()) body.at(e.name, i, prop.name, prop.list);
        if (prop.list) {
          double n = body.value(prop.count_type);
          if (body.ascii()) body.at(e.name, i, prop.name, false);
          // !(n >= 0) also refuses NaN, which no comparison below would catch (a fuzz find: 1e308 and nan
          // were converted to an integer, undefined behaviour).
          if (!(n >= 0) || n * (body.ascii() ? 2 : type_size(prop.type)) > static_cast<double>(body.remaining()))
            throw InputError(path, "PLY " + e.name + " " + std::to_string(i) + ": list claims " + number_text(n) +
                                       " items, more than the file holds");
          list_values.clear();
          for (int64_t j = 0; j < static_cast<int64_t>(n); ++j) list_values.push_back(body.value(prop.type));
          if (k == pidx) {
            for (double idx : list_values) {
              if (!(idx >= 0) || idx >= static_cast<double>(mesh.positions.size()))
                throw InputError(path, "PLY face " + std::to_string(i) + ": vertex index " +
                                           number_text(idx) + " out of range (" +
                                           std::to_string(mesh.positions.size()) + " vertices)");
              corners.push_back(static_cast<int>(idx));
            }
          } else if (k == ptex) {
            texcoords = list_values;
          }
        } else {
          double v = body.value(prop.type);
          if (k == px) p.x() = v;
          if (k == py) p.y() = v;
          if (k == pz) p.z() = v;
          if (k == pu) uv.x() = v;
          if (k == pv) uv.y() = v;
        }
      }
      if (is_vertex) {
        mesh.positions.push_back(p);
        if (uv_mode_vertex) vertex_uv.push_back(uv);
      } else if (is_face) {
        if (corners.size() < 3) {
          result.warnings.push_back("PLY face " + std::to_string(i) + " with fewer than 3 corners skipped");
          continue;
        }
        const bool has_tex = texcoords.size() == 2 * corners.size();
        if (has_tex && !face_uv) {
          face_uv = true;
          mesh.corner_uv.resize(mesh.faces.size(), {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(),
                                                    Eigen::Vector2f::Zero()});
        }
        for (const auto& t : add_polygon_faces(mesh, corners, polygon, texture_files.empty() ? -1 : 0)) {
          if (face_uv || uv_mode_vertex) {
            std::array<Eigen::Vector2f, 3> uv3;
            for (int c = 0; c < 3; ++c) {
              // PLY's v grows up from the image's bottom, as OBJ's; Mesh::corner_uv's grows down.
              if (has_tex) uv3[c] = Eigen::Vector2f(texcoords[2 * t[c]], 1.0f - texcoords[2 * t[c] + 1]);
              else if (uv_mode_vertex) uv3[c] = Eigen::Vector2f(vertex_uv[corners[t[c]]].x(), 1.0 - vertex_uv[corners[t[c]]].y());
              else uv3[c] = Eigen::Vector2f::Zero();
            }
            mesh.corner_uv.push_back(uv3);
          }
        }
        ++polygon;
      }
    }
  }
  if (!seen_vertex) throw InputError(path, "PLY without a vertex element");
  if (result.warnings.size() > 5) {
    size_t n = result.warnings.size();
    result.warnings.resize(1);
    result.warnings.push_back("... " + std::to_string(n) + " short faces in all");
  }
  if (!texture_files.empty()) {
    Material m;
    m.name = "TextureFile";
    std::string tex = resolve_reference(path, context.folder, texture_files[0], false);
    std::error_code ec;
    if (std::filesystem::is_regular_file(tex, ec)) m.texture_path = tex;
    else result.warnings.push_back("texture \"" + texture_files[0] + "\" not found; left out");
    mesh.materials.push_back(m);
  }
  return result;
}

}  // namespace flowfold::io
