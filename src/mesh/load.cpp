#include "mesh/load.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <new>
#include <set>
#include <stdexcept>

#include "core/error.h"
#include "core/file_extension.h"
#include "core/read_file.h"
#include "mesh/readers.h"
#include "mesh/text_scan.h"
#include "mesh/validate.h"

namespace flowfold {

namespace io {

namespace {


bool starts_with_word(std::string_view bytes, std::string_view word) {
  if (bytes.size() < word.size() || bytes.substr(0, word.size()) != word) return false;
  if (bytes.size() == word.size()) return true;
  unsigned char c = bytes[word.size()];
  return std::isspace(c) || c == '\0';
}

std::string_view skip_space(std::string_view s) {
  size_t i = 0;
  // A UTF-8 byte order mark is common in hand-made text files.
  if (s.size() >= 3 && s.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

bool is_binary_stl_size(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  return 84 + 50 * uint64_t{count} == bytes.size();
}

}  // namespace

const char* format_name(Format format) {
  switch (format) {
    case Format::kGltf: return "glTF";
    case Format::kGlb: return "GLB";
    case Format::kObj: return "OBJ";
    case Format::kStl: return "STL";
    case Format::kPly: return "PLY";
    case Format::kOff: return "OFF";
    default: return "unknown";
  }
}

Format detect_format(std::string_view bytes, const std::string& path) {
  if (bytes.size() >= 4 && bytes.substr(0, 4) == "glTF") return Format::kGlb;
  if (starts_with_word(bytes, "ply")) return Format::kPly;
  // A binary STL's header is free text (it may even start with "solid"), but its size is exact.
  if (is_binary_stl_size(bytes)) return Format::kStl;
  std::string_view text = skip_space(bytes);
  if (starts_with_word(text, "OFF") || starts_with_word(text, "COFF") || starts_with_word(text, "NOFF") ||
      starts_with_word(text, "CNOFF") || starts_with_word(text, "STOFF") || starts_with_word(text, "4OFF"))
    return Format::kOff;
  if (starts_with_word(text, "solid") && text.substr(0, 4096).find("facet") != std::string_view::npos)
    return Format::kStl;
  if (!text.empty() && text[0] == '{') return Format::kGltf;
  // OBJ has no magic: its first statement (after comments) is an OBJ keyword. This wins over a wrong extension.
  {
    size_t pos = 0;
    std::string_view line;
    for (int lines = 0; lines < 200 && next_line(text, pos, line); ++lines) {
      std::vector<std::string_view> tok;
      split_tokens(line, tok);
      if (tok.empty() || tok[0][0] == '#') continue;
      static const std::set<std::string_view> kObj = {"v", "vt", "vn", "vp", "o", "g", "mtllib", "f", "usemtl", "s"};
      if (kObj.count(tok[0]) && (tok[0] != "v" || tok.size() >= 4)) return Format::kObj;
      break;
    }
  }
  const std::string ext = lower_extension(path);
  if (ext == ".gltf") return Format::kGltf;
  if (ext == ".glb") return Format::kGlb;
  if (ext == ".obj") return Format::kObj;
  if (ext == ".stl") return Format::kStl;
  if (ext == ".ply") return Format::kPly;
  if (ext == ".off") return Format::kOff;
  return Format::kUnknown;
}

std::string utf16_to_utf8(std::string bytes) {
  if (bytes.size() < 2) return bytes;
  const unsigned char b0 = bytes[0], b1 = bytes[1];
  const bool be = b0 == 0xFE && b1 == 0xFF, le = b0 == 0xFF && b1 == 0xFE;
  if (!be && !le) return bytes;
  // Text formats only use ASCII where it matters; anything else becomes '?'.
  std::string out;
  out.reserve(bytes.size() / 2);
  for (size_t i = 2; i + 1 < bytes.size(); i += 2) {
    unsigned code = be ? (static_cast<unsigned char>(bytes[i]) << 8 | static_cast<unsigned char>(bytes[i + 1]))
                       : (static_cast<unsigned char>(bytes[i + 1]) << 8 | static_cast<unsigned char>(bytes[i]));
    out += code < 128 ? static_cast<char>(code) : '?';
  }
  return out;
}

std::string read_whole_file(const std::string& path, uintmax_t max_bytes) {
  FileRead r = read_regular_file(path, max_bytes);
  if (r.too_large) throw InputError(path, r.error + " " + raise_hint("file"));
  if (!r.error.empty()) throw InputError(path, r.error);
  return std::move(r.bytes);
}

std::string without_utf8_bom(std::string bytes) {
  // docs/formats.md allows a UTF-8 byte order mark before any text format; no reader need know of it.
  if (bytes.size() >= 3 && bytes.compare(0, 3, "\xEF\xBB\xBF") == 0) bytes.erase(0, 3);
  return bytes;
}

ReadResult read_format(std::string_view bytes, Format format, const ReadContext& context) {
  switch (format) {
    case Format::kObj: return read_obj(bytes, context);
    case Format::kStl: return read_stl(bytes, context);
    case Format::kOff: return read_off(bytes, context);
    case Format::kPly: return read_ply(bytes, context);
    case Format::kGltf: return read_gltf(bytes, false, context);
    case Format::kGlb: return read_gltf(bytes, true, context);
    default:
      throw InputError(context.path,
                       "not a mesh file flowfold can read (expected glTF/GLB, OBJ, STL, PLY or OFF content)");
  }
}

}  // namespace io

Mesh load_mesh(const std::string& path, const LoadOptions& options) {
  LoadInfo info;
  return load_mesh(path, options, info);
}

Mesh load_mesh(const std::string& path, const LoadOptions& options, LoadInfo& info) {
  if (!(options.weld_tolerance >= 0) || !std::isfinite(options.weld_tolerance) || options.weld_tolerance >= 1)
    throw UsageError("weld tolerance must be in [0, 1), relative to the bounding-box diagonal");
  std::string bytes = io::read_whole_file(path, options.limits.file_bytes());
  bytes = io::without_utf8_bom(io::utf16_to_utf8(std::move(bytes)));
  if (bytes.empty()) throw InputError(path, "empty file");
  io::Format format = io::detect_format(bytes, path);
  io::ReadContext context{path, std::filesystem::path(path).parent_path().string(), options.limits};
  if (context.folder.empty()) context.folder = ".";
  io::ReadResult read;
  try {
    read = io::read_format(bytes, format, context);
  } catch (const std::bad_alloc&) {
    // A count no reader check caught (each should): still the file's fault, said with its name, not a bug.
    throw InputError(path, std::string("out of memory reading it as ") + io::format_name(format) +
                               ": it claims more data than fits in memory");
  } catch (const std::length_error&) {
    throw InputError(path, std::string("reading it as ") + io::format_name(format) +
                               " needs a buffer larger than any allowed: it claims absurd counts");
  }
  Mesh mesh = std::move(read.mesh);
  // The glTF reader checks this before instancing; the others' counts were bounded by the file's bytes.
  if (static_cast<size_t>(mesh.num_faces()) > options.limits.triangles)
    throw InputError(path, std::to_string(mesh.num_faces()) + " triangles, more than the ceiling of " +
                               std::to_string(options.limits.triangles) + " " + raise_hint("triangles"));
  mesh.source_path = path;
  info = LoadInfo{};
  info.format = io::format_name(format);
  info.input_vertices = mesh.num_vertices();
  info.input_polygons = static_cast<int>(std::set<int>(mesh.face_polygon.begin(), mesh.face_polygon.end()).size());
  info.input_triangles = mesh.num_faces();
  info.points = read.points;
  info.line_segments = read.line_segments;
  info.warnings = std::move(read.warnings);
  // Far outside the sizes flowfold computes with (validate.h), a relative tolerance's squared distances
  // overflow or underflow: weld exact matches only and let validation refuse the model by its size.
  const BoundingBox box = bounding_box(mesh.positions);
  const double extent = box.extent().maxCoeff();
  const bool sane = !(extent > kMaxModelExtent || (extent > 0 && extent < kMinModelExtent));
  info.weld = weld_vertices(mesh, sane ? options.weld_tolerance : 0.0);
  return mesh;
}

}  // namespace flowfold
