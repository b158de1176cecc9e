// OFF (Object File Format): "OFF" (optionally C/N/ST prefixes), counts "V F E", V vertex lines, F polygon
// lines "n i0 .. i(n-1) [colour]". Comments (#) anywhere. The 4D and n-dimensional variants are refused.
#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "mesh/polygon.h"
#include "mesh/readers.h"
#include "mesh/text_scan.h"

namespace flowfold::io {

namespace {

// A token stream over the whole file that skips comments, so counts and data may be split over lines freely.
class Tokens {
 public:
  explicit Tokens(std::string_view text) : text_(text) {}
  bool next(std::string_view& token) {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ >= text_.size()) return false;
      if (text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      size_t start = pos_;
      while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '#')
        ++pos_;
      token = text_.substr(start, pos_ - start);
      return true;
    }
  }
  // Skips to the end of the current line (OFF faces may carry colours after their indices).
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  int line() const { return line_; }
  size_t remaining() const { return text_.size() - pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

ReadResult read_off(std::string_view text, const ReadContext& context) {
  Tokens tokens(text);
  std::string_view tok;
  auto fail = [&](const std::string& why) {
    throw InputError(context.path, "line " + std::to_string(tokens.line()) + ": " + why);
  };
  auto next_int = [&](const char* what) -> int64_t {
    if (!tokens.next(tok)) fail(std::string("truncated OFF: missing ") + what);
    auto v = parse_int(tok);
    if (!v) fail(std::string("bad ") + what + " \"" + printable(tok) + "\"");
    return *v;
  };
  if (!tokens.next(tok)) throw InputError(context.path, "empty OFF file");
  std::string_view header = tok;
  if (header.size() > 3 && header.substr(header.size() - 3) == "OFF" && header.find('4') != std::string_view::npos)
    fail("4D OFF is not supported");
  if (header.size() < 3 || header.substr(header.size() - 3) != "OFF") fail("not an OFF header");
  const bool has_normals = header.find('N') != std::string_view::npos;
  const bool has_colors = header.find('C') != std::string_view::npos;
  const bool has_uv = header.find("ST") != std::string_view::npos;
  const int64_t nv = next_int("vertex count");
  const int64_t nf = next_int("face count");
  next_int("edge count");
  // Each vertex needs at least 6 bytes of text ("0 0 0\n"), each face 8: check before allocating.
  if (nv < 0 || nf < 0) fail("negative counts");
  // Divided, not multiplied: a count near 2^63 must not overflow into a small product.
  const int64_t room = static_cast<int64_t>(tokens.remaining());
  if (nv > room / 6 || nf > room / 8)
    fail("counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
         " faces) larger than the file can hold");
  ReadResult result;
  Mesh& mesh = result.mesh;
  mesh.positions.reserve(static_cast<size_t>(nv));
  const int extra = (has_normals ? 3 : 0) + (has_uv ? 2 : 0);
  for (int64_t i = 0; i < nv; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      if (!tokens.next(tok)) fail("truncated OFF: vertex " + std::to_string(i) + " incomplete");
      auto x = parse_double(tok);
      if (!x) fail("bad coordinate \"" + printable(tok) + "\"");
      p[k] = *x;
    }
    mesh.positions.push_back(p);
    // Normals, colours (3 or 4 numbers) and UVs after the coordinates are not needed.
    if (extra > 0 || has_colors) tokens.skip_line();
  }
  std::vector<int> corners;
  for (int64_t f = 0; f < nf; ++f) {
    int64_t n = next_int("polygon size");
    // n > remaining / 2 rather than n * 2 > remaining: a count near 2^63 overflowed (found by fuzz_off).
    if (n < 0 || n > static_cast<int64_t>(tokens.remaining() / 2))
      fail("polygon " + std::to_string(f) + " claims " + std::to_string(n) + " corners");
    corners.clear();
    for (int64_t k = 0; k < n; ++k) {
      int64_t idx = next_int("vertex index");
      if (idx < 0 || idx >= nv)
        fail("polygon " + std::to_string(f) + ": vertex index " + std::to_string(idx) + " out of range (" +
             std::to_string(nv) + " vertices)");
      corners.push_back(static_cast<int>(idx));
    }
    tokens.skip_line();  // optional face colour
    if (n < 3) {
      result.warnings.push_back("OFF polygon " + std::to_string(f) + " with fewer than 3 corners skipped");
      continue;
    }
    add_polygon_faces(mesh, corners, static_cast<int>(f), -1);
  }
  if (result.warnings.size() > 5) {
    size_t n = result.warnings.size();
    result.warnings.resize(1);
    result.warnings.push_back("... " + std::to_string(n) + " short polygons in all");
  }
  return result;
}

}  // namespace flowfold::io
