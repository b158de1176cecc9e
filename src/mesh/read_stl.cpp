// STL, binary (80-byte header, uint32 count, 50 bytes per triangle) and ASCII (solid/facet/outer loop/vertex).
// Every triangle brings its own three vertices; welding joins them.
#include <cstring>

#include "core/error.h"
#include "mesh/readers.h"
#include "mesh/text_scan.h"

namespace flowfold::io {

namespace {

float read_float_le(const char* p) {
  uint32_t bits = static_cast<uint32_t>(static_cast<unsigned char>(p[0])) |
                  static_cast<uint32_t>(static_cast<unsigned char>(p[1])) << 8 |
                  static_cast<uint32_t>(static_cast<unsigned char>(p[2])) << 16 |
                  static_cast<uint32_t>(static_cast<unsigned char>(p[3])) << 24;
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

void add_triangle(Mesh& mesh, const Vec3& a, const Vec3& b, const Vec3& c) {
  int base = mesh.num_vertices();
  mesh.positions.push_back(a);
  mesh.positions.push_back(b);
  mesh.positions.push_back(c);
  mesh.face_id.push_back(mesh.num_faces());
  mesh.face_polygon.push_back(mesh.num_faces());
  mesh.face_material.push_back(-1);
  mesh.faces.push_back({base, base + 1, base + 2});
}

ReadResult read_binary(std::string_view bytes, const ReadContext& context) {
  if (bytes.size() < 84)
    throw InputError(context.path, "not an STL file: no \"solid\" text and shorter than a binary STL header");
  uint32_t count = static_cast<uint32_t>(static_cast<unsigned char>(bytes[80])) |
                   static_cast<uint32_t>(static_cast<unsigned char>(bytes[81])) << 8 |
                   static_cast<uint32_t>(static_cast<unsigned char>(bytes[82])) << 16 |
                   static_cast<uint32_t>(static_cast<unsigned char>(bytes[83])) << 24;
  const uint64_t need = 84 + 50 * uint64_t{count};
  // The count is checked against the file before anything is allocated.
  if (need > bytes.size())
    throw InputError(context.path, "truncated binary STL: header claims " + std::to_string(count) +
                                       " triangles (" + std::to_string(need) + " bytes) but the file has " +
                                       std::to_string(bytes.size()) + " bytes");
  ReadResult result;
  if (need < bytes.size())
    result.warnings.push_back(std::to_string(bytes.size() - need) + " bytes after the last STL triangle ignored");
  Mesh& mesh = result.mesh;
  mesh.positions.reserve(3 * size_t{count});
  mesh.faces.reserve(count);
  for (uint32_t i = 0; i < count; ++i) {
    const char* p = bytes.data() + 84 + 50 * size_t{i} + 12;  // skip the normal
    Vec3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = Vec3(read_float_le(p + 12 * k), read_float_le(p + 12 * k + 4), read_float_le(p + 12 * k + 8));
    add_triangle(mesh, v[0], v[1], v[2]);
  }
  return result;
}

ReadResult read_ascii(std::string_view text, const ReadContext& context) {
  ReadResult result;
  Mesh& mesh = result.mesh;
  size_t pos = 0;
  std::string_view line;
  std::vector<std::string_view> tok;
  std::vector<Vec3> loop;
  int line_no = 0;
  bool in_facet = false;
  auto fail = [&](const std::string& why) {
    throw InputError(context.path, "line " + std::to_string(line_no) + ": " + why);
  };
  while (next_line(text, pos, line)) {
    ++line_no;
    split_tokens(line, tok);
    if (tok.empty()) continue;
    if (tok[0] == "solid" || tok[0] == "endsolid" || tok[0] == "outer" || tok[0] == "endloop") continue;
    if (tok[0] == "facet") {
      if (in_facet) fail("facet inside a facet");
      in_facet = true;
      loop.clear();
    } else if (tok[0] == "vertex") {
      if (!in_facet) fail("vertex outside a facet");
      if (tok.size() < 4) fail("vertex needs three coordinates");
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        auto x = parse_double(tok[k + 1]);
        if (!x) fail("bad coordinate \"" + printable(tok[k + 1]) + "\"");
        p[k] = *x;
      }
      loop.push_back(p);
      if (loop.size() > 3) fail("facet with more than three vertices");
    } else if (tok[0] == "endfacet") {
      if (!in_facet) fail("endfacet without facet");
      if (loop.size() != 3) fail("facet with " + std::to_string(loop.size()) + " vertices, expected 3");
      add_triangle(mesh, loop[0], loop[1], loop[2]);
      in_facet = false;
    } else {
      fail("not an ASCII STL statement: \"" + printable(tok[0]) + "\"");
    }
  }
  if (in_facet) throw InputError(context.path, "truncated ASCII STL: last facet not closed");
  return result;
}

}  // namespace

ReadResult read_stl(std::string_view bytes, const ReadContext& context) {
  // "solid" starts ASCII files, but also the headers of some binary ones: a NUL byte or an exact binary size
  // says binary.
  bool ascii = bytes.size() >= 5 && bytes.substr(0, 5) == "solid" &&
               bytes.substr(0, 84).find('\0') == std::string_view::npos;
  if (ascii && bytes.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50 * uint64_t{count} == bytes.size()) ascii = false;
  }
  return ascii ? read_ascii(bytes, context) : read_binary(bytes, context);
}

}  // namespace flowfold::io
