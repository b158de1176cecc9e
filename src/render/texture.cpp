#include "render/texture.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <Eigen/SVD>

#include "layout/geometry2d.h"
#include "render/image_decode.h"

namespace flowfold {

namespace {

/// How far a grown triangle's corner may move, in multiples of the bleed (SVG's default miter limit).
constexpr double kBleedMiterLimit = 4;

/// The triangle grown outward by `d`: every side moved out by exactly d, corners mitred, but a corner whose
/// mitre would reach farther than kBleedMiterLimit × d (sharper than about 29°) bevelled at d instead. An
/// unlimited mitre goes out d / sin(half the corner's angle): kilometres for the needles of assimp's
/// regr01.obj, whose fill then crossed every page.
std::vector<Vec2> grown(const std::array<Vec2, 3>& t, double d) {
  const double area2 = cross2(t[0], t[1], t[2]);
  if (!(std::abs(area2) > 0) || d <= 0) return {t[0], t[1], t[2]};
  // Outward unit normal of side k, from t[k] to t[k + 1]: the interior is on its left when area2 > 0.
  auto normal = [&](int k) {
    const Vec2 e = (t[(k + 1) % 3] - t[k]).normalized();
    return area2 > 0 ? Vec2(e.y(), -e.x()) : Vec2(-e.y(), e.x());
  };
  std::vector<Vec2> out;
  for (int k = 0; k < 3; ++k) {
    const Vec2 n1 = normal((k + 2) % 3), n2 = normal(k);  // the sides into and out of corner k
    const double c = 1 + n1.dot(n2);                     // 2 cos² of half the angle between the normals
    if (c * kBleedMiterLimit * kBleedMiterLimit >= 2) {  // mitre length d·√(2 / c) within the limit
      out.push_back(t[k] + d * (n1 + n2) / c);
    } else {
      out.push_back(t[k] + d * n1);
      out.push_back(t[k] + d * n2);
    }
  }
  return out;
}

/// Largest page extent (mm) of one image tile: beyond, the face's UVs are all but degenerate.
constexpr double kMaxTileMm = 1e5;

constexpr uintmax_t kMaxTextureFileBytes = uintmax_t{256} << 20;

/// The file's bytes, or an empty vector with `error` set.
std::vector<unsigned char> read_texture_file(const std::string& path, std::string& error) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    error = "cannot read the file (" + ec.message() + ")";
    return {};
  }
  if (size > kMaxTextureFileBytes) {
    error = "file larger than " + std::to_string(kMaxTextureFileBytes >> 20) + " MiB";
    return {};
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()))) {
    error = "cannot read the file";
    return {};
  }
  return bytes;
}

bool is_white(const std::array<double, 3>& f) { return f[0] == 1.0 && f[1] == 1.0 && f[2] == 1.0; }

/// A copy of `s` with every texel multiplied by `factor` in linear light (decode sRGB, multiply, encode), as
/// glTF's texture × baseColorFactor is meant; alpha is kept.
cairo_surface_t* tinted(cairo_surface_t* s, const std::array<double, 3>& factor) {
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const cairo_format_t fmt = cairo_image_surface_get_format(s);
  cairo_surface_t* t = cairo_image_surface_create(fmt, w, h);
  if (cairo_surface_status(t) != CAIRO_STATUS_SUCCESS) return t;
  std::array<std::array<uint8_t, 256>, 3> lut;
  for (int c = 0; c < 3; ++c)
    for (int v = 0; v < 256; ++v)
      lut[c][v] = static_cast<uint8_t>(std::lround(255 * linear_to_srgb(srgb_to_linear(v / 255.0) * std::clamp(factor[c], 0.0, 1.0))));
  // `s` is not flushed: decode_image did, and a flush would drop the JPEG mime data its other users need.
  cairo_surface_flush(t);
  const unsigned char* src = cairo_image_surface_get_data(s);
  unsigned char* dst = cairo_image_surface_get_data(t);
  const int ss = cairo_image_surface_get_stride(s), ds = cairo_image_surface_get_stride(t);
  for (int y = 0; y < h; ++y) {
    const auto* in = reinterpret_cast<const uint32_t*>(src + static_cast<size_t>(y) * ss);
    auto* out = reinterpret_cast<uint32_t*>(dst + static_cast<size_t>(y) * ds);
    for (int x = 0; x < w; ++x) {
      const uint32_t p = in[x];
      const uint32_t a = fmt == CAIRO_FORMAT_ARGB32 ? p >> 24 : 255;
      uint32_t q = a << 24;
      if (a == 0) {
        out[x] = 0;
        continue;
      }
      for (int c = 0; c < 3; ++c) {
        const int shift = 16 - 8 * c;
        uint32_t v = (p >> shift) & 0xFF;
        if (a < 255) v = std::min<uint32_t>(255, (v * 255 + a / 2) / a);  // ARGB32 is premultiplied
        v = lut[c][v];
        if (a < 255) v = (v * a + 127) / 255;
        q |= v << shift;
      }
      out[x] = q;
    }
  }
  cairo_surface_mark_dirty(t);
  return t;
}

cairo_extend_t extend_of(TextureWrap w) {
  switch (w) {
    case TextureWrap::mirrored_repeat: return CAIRO_EXTEND_REFLECT;
    case TextureWrap::clamp_to_edge: return CAIRO_EXTEND_PAD;
    case TextureWrap::repeat: break;
  }
  return CAIRO_EXTEND_REPEAT;
}

/// Whether Cairo's PDF backend would paint a PAD pattern of the w × h image as the bare image: the clip's
/// box, mapped to texels by A·x + b, within the image give or take a texel (the test of Cairo's
/// _cairo_pdf_surface_add_padded_image_surface, on a box at least as large as ours). Cairo 1.16 then lists the
/// image once more in the page's /XObject dictionary for every such face: duplicate keys, which
/// `qpdf --check` reports (seen on the glTF sample TextureTransformTest, whose sampler clamps). Such a face is
/// drawn with REPEAT instead: the same texels inside the image; in the hair of bleed beyond it, the wrapped
/// edge instead of the clamped one (Cairo's bare image would leave it blank).
bool pad_painted_bare(cairo_t* cr, const Eigen::Matrix2d& A, const Vec2& b, double w, double h) {
  if (cairo_surface_get_type(cairo_get_target(cr)) != CAIRO_SURFACE_TYPE_PDF) return false;
  double x1, y1, x2, y2;
  cairo_clip_extents(cr, &x1, &y1, &x2, &y2);
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec2& q : {Vec2(x1, y1), Vec2(x2, y1), Vec2(x1, y2), Vec2(x2, y2)}) {
    const Vec2 t = A * q + b;
    lo = lo.cwiseMin(t), hi = hi.cwiseMax(t);
  }
  return std::ceil(lo.x()) >= 0 && std::ceil(lo.y()) >= 0 && std::floor(hi.x()) <= w && std::floor(hi.y()) <= h;
}

/// Texel index along an axis of `n` texels for texel coordinate `x`, continued past the image as `e` says.
int wrap_index(double x, int n, cairo_extend_t e) {
  if (!std::isfinite(x)) return 0;
  long long i = static_cast<long long>(std::floor(x));
  if (e == CAIRO_EXTEND_PAD) return static_cast<int>(std::clamp<long long>(i, 0, n - 1));
  if (e == CAIRO_EXTEND_REFLECT) {
    i = ((i % (2LL * n)) + 2LL * n) % (2LL * n);
    return static_cast<int>(i < n ? i : 2LL * n - 1 - i);
  }
  return static_cast<int>(((i % n) + n) % n);
}

/// The colour (sRGB, [0, 1]) of the texel at texel coordinates (x, y) of an RGB24/ARGB32 image.
std::array<double, 3> texel(cairo_surface_t* s, double x, double y, cairo_extend_t e) {
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const unsigned char* row = cairo_image_surface_get_data(s) +
                             static_cast<size_t>(wrap_index(y, h, e)) * cairo_image_surface_get_stride(s);
  const uint32_t p = reinterpret_cast<const uint32_t*>(row)[wrap_index(x, w, e)];
  const double a = cairo_image_surface_get_format(s) == CAIRO_FORMAT_ARGB32 ? (p >> 24) / 255.0 : 1.0;
  std::array<double, 3> c;
  for (int k = 0; k < 3; ++k) {
    const double v = ((p >> (16 - 8 * k)) & 0xFF) / 255.0;
    c[k] = a > 0 ? std::min(1.0, v / a) : 1.0;  // premultiplied; transparent shows the paper
  }
  return c;
}

}  // namespace

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

double srgb_to_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

TexturePainter::TexturePainter(const Mesh& mesh, const ResourceLimits& resource_limits) : mesh_(mesh) {
  // Only materials some face uses are decoded; each distinct image is decoded once, and tinted once per
  // distinct factor of the materials using it (materials sharing image and factor share the surface, and
  // so the PDF object). All surfaces held together stay within the texture-mpixel ceiling.
  std::vector<char> used(mesh.materials.size(), 0);
  for (int m : mesh.face_material)
    if (m >= 0 && m < static_cast<int>(used.size())) used[m] = 1;
  struct Source {
    const Material* first;          // the first material showing this image (its bytes or path)
    cairo_surface_t* plain = nullptr;  // decoded, untinted; owned here until handed to images_
    std::string error;
    bool decoded = false;
    int over_budget = 0;  // materials whose tinted copy did not fit in the texture-mpixel ceiling
    std::string what;     // the image, for the warning
  };
  struct Tint {
    size_t source;
    std::array<double, 3> factor;
    cairo_surface_t* surface;
  };
  std::vector<Source> sources;
  std::vector<Tint> tints;
  size_t pixels_left = resource_limits.texture_pixels();
  auto pixels_of = [](cairo_surface_t* s) {
    return static_cast<size_t>(cairo_image_surface_get_width(s)) * static_cast<size_t>(cairo_image_surface_get_height(s));
  };
  for (size_t mi = 0; mi < mesh.materials.size(); ++mi) {
    const Material& m = mesh.materials[mi];
    const bool embedded = !m.texture_bytes.empty();
    if (!used[mi] || !m.has_texture()) {
      surfaces_.push_back(nullptr);
      continue;
    }
    const std::string what = embedded ? "material '" + m.name + "': embedded " +
                                            (m.texture_mime.empty() ? std::string("image") : m.texture_mime)
                                      : "texture " + m.texture_path;
    size_t src = 0;
    while (src < sources.size() && !(embedded ? !sources[src].first->texture_bytes.empty() &&
                                                    sources[src].first->texture_bytes == m.texture_bytes
                                              : sources[src].first->texture_bytes.empty() &&
                                                    sources[src].first->texture_path == m.texture_path))
      ++src;
    if (src == sources.size()) sources.push_back({&m, nullptr, {}, false, 0, what});
    Source& source = sources[src];
    const bool first_use = !source.decoded;
    if (!source.decoded) {
      source.decoded = true;
      std::string error;
      std::vector<unsigned char> file;
      if (!embedded) file = read_texture_file(m.texture_path, error);
      if (error.empty()) {
        ImageDecodeOptions limits;
        limits.max_pixels = std::min(resource_limits.image_pixels(), pixels_left);
        // The JPEG itself can go into a PDF only untinted.
        DecodedImage img = decode_image(embedded ? m.texture_bytes : file, is_white(m.texture_factor), limits);
        if (!img.warning.empty()) warnings_.push_back(what + ": " + img.warning);
        error = img.error;
        // Which ceiling refused it: the one image's, or what the earlier images left of the total.
        if (img.too_large)
          error += " " + raise_hint(resource_limits.image_pixels() <= pixels_left ? "image-mpixel" : "texture-mpixel");
        source.plain = img.surface;
        if (source.plain) pixels_left -= pixels_of(source.plain);
      }
      source.error = error;
    }
    cairo_surface_t* s = nullptr;
    // A file that cannot be decoded is warned about once, however many materials show it.
    std::string error = first_use ? source.error : std::string();
    if (source.plain) {
      if (is_white(m.texture_factor)) {
        s = source.plain;
      } else {
        for (const Tint& t : tints)
          if (t.source == src && t.factor == m.texture_factor) s = t.surface;
        if (!s && pixels_of(source.plain) > pixels_left) {
          ++source.over_budget;  // one warning per image, after the loop
          surfaces_.push_back(nullptr);
          continue;
        } else if (!s) {
          s = tinted(source.plain, m.texture_factor);
          if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
            cairo_surface_destroy(s);
            s = nullptr;
            error = "no memory for the tinted image";
          } else {
            pixels_left -= pixels_of(s);
            images_.push_back(s);
            tints.push_back({src, m.texture_factor, s});
          }
        }
      }
    }
    if (!s && !error.empty()) warnings_.push_back(what + ": " + error + "; its base colour is used instead");
    surfaces_.push_back(s);
  }
  // An untinted decode is kept when a material shows it as it is; else it was only the tints' source.
  // No cairo_surface_flush on kept surfaces from here on: it drops the JPEG mime data, and flushing while a
  // PDF holds a snapshot makes the PDF embed a fresh copy (texel() reads the pixels without it).
  for (const Source& source : sources) {
    if (source.over_budget > 0)
      warnings_.push_back(source.what + ": " + std::to_string(source.over_budget) + " material" +
                          (source.over_budget == 1 ? "" : "s") + " showing it in other tints would take the textures "
                          "past " + std::to_string(resource_limits.texture_mpixel) + " megapixels; their base colour is used " +
                          raise_hint("texture-mpixel"));
    if (!source.plain) continue;
    if (std::find(surfaces_.begin(), surfaces_.end(), source.plain) != surfaces_.end()) images_.push_back(source.plain);
    else cairo_surface_destroy(source.plain);
  }
  // Cairo has one extend mode for both axes: a face only needs the mode of an axis its UVs leave [0, 1] on.
  face_extend_.assign(mesh.num_faces(), CAIRO_EXTEND_REPEAT);
  std::vector<char> warned(mesh.materials.size(), 0);
  for (int f = 0; f < mesh.num_faces() && mesh.has_uv(); ++f) {
    if (!paints(f) || !surfaces_[mesh.face_material[f]]) continue;
    const Material& m = mesh.materials[mesh.face_material[f]];
    bool out_u = false, out_v = false;
    for (const auto& uv : mesh.corner_uv[f]) {
      out_u = out_u || uv.x() < -1e-6f || uv.x() > 1 + 1e-6f;
      out_v = out_v || uv.y() < -1e-6f || uv.y() > 1 + 1e-6f;
    }
    TextureWrap w = out_u || !out_v ? m.wrap_u : m.wrap_v;
    if (out_u && out_v && m.wrap_u != m.wrap_v && !warned[mesh.face_material[f]]) {
      warned[mesh.face_material[f]] = 1;
      warnings_.push_back("material '" + m.name + "': different wrap modes in u and v on faces whose UVs leave [0, 1] "
                          "both ways; those faces use the u mode in both");
    }
    face_extend_[f] = extend_of(w);
  }
}

TexturePainter::~TexturePainter() {
  for (cairo_surface_t* s : images_) cairo_surface_destroy(s);
}

bool TexturePainter::paints(int f) const {
  if (f < 0 || f >= mesh_.num_faces() || f >= static_cast<int>(mesh_.face_material.size())) return false;
  const int m = mesh_.face_material[f];
  return m >= 0 && m < static_cast<int>(mesh_.materials.size());
}

bool TexturePainter::any() const {
  for (int f = 0; f < mesh_.num_faces(); ++f)
    if (paints(f)) return true;
  return false;
}

void TexturePainter::set_source(cairo_t* cr, int f, const std::array<Vec2, 3>& p) const {
  const int m = mesh_.face_material[f];
  cairo_surface_t* s = surfaces_[m];
  if (!s || !mesh_.has_uv()) {
    const auto& c = mesh_.materials[m].base_color;
    cairo_set_source_rgba(cr, linear_to_srgb(c[0]), linear_to_srgb(c[1]), linear_to_srgb(c[2]), c[3]);
    return;
  }
  const double w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  std::array<Vec2, 3> t;
  for (int k = 0; k < 3; ++k) {
    const auto& uv = mesh_.corner_uv[f][k];
    t[k] = Vec2(uv.x() * w, uv.y() * h);
  }
  // The pattern matrix maps page mm to texels: solve A·(p_k − p_0) = t_k − t_0 for the 2×2 part A.
  Eigen::Matrix2d P, T;
  P << (p[1] - p[0]), (p[2] - p[0]);
  T << (t[1] - t[0]), (t[2] - t[0]);
  if (std::abs(P.determinant()) < 1e-18) {
    cairo_set_source_rgba(cr, 1, 1, 1, 1);
    return;
  }
  const Eigen::Matrix2d A = T * P.inverse();
  // UVs squashed to a point or a line (exporters write them) leave A singular, which Cairo refuses; nearly
  // so, one image tile would span a hundred metres of page, which PDF viewers fail to allocate. Such a face shows the
  // texel at its UVs' centre, flat.
  const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(A).singularValues();
  if (!A.allFinite() || !(sigma(1) * kMaxTileMm > std::max(w, h))) {
    const Vec2 c = (t[0] + t[1] + t[2]) / 3.0;
    const std::array<double, 3> rgb = texel(s, c.x(), c.y(), face_extend_[f]);
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
    return;
  }
  const Vec2 b = t[0] - A * p[0];
  cairo_matrix_t mat;
  cairo_matrix_init(&mat, A(0, 0), A(1, 0), A(0, 1), A(1, 1), b.x(), b.y());
  cairo_pattern_t* pat = cairo_pattern_create_for_surface(s);
  cairo_pattern_set_matrix(pat, &mat);
  cairo_pattern_set_extend(pat, face_extend_[f] == CAIRO_EXTEND_PAD && pad_painted_bare(cr, A, b, w, h)
                                    ? CAIRO_EXTEND_REPEAT
                                    : face_extend_[f]);
  cairo_pattern_set_filter(pat, mesh_.materials[m].nearest ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  cairo_set_source(cr, pat);
  cairo_pattern_destroy(pat);
}

void TexturePainter::paint_face(cairo_t* cr, int f, const std::array<Vec2, 3>& corners, double bleed) const {
  if (!paints(f)) return;
  const std::vector<Vec2> g = grown(corners, bleed);
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, g[0].x(), g[0].y());
  for (size_t i = 1; i < g.size(); ++i) cairo_line_to(cr, g[i].x(), g[i].y());
  cairo_close_path(cr);
  cairo_clip(cr);
  set_source(cr, f, corners);
  cairo_paint(cr);
  cairo_restore(cr);
}

void TexturePainter::paint_polygon(cairo_t* cr, int f, const std::array<Vec2, 3>& corners,
                                   const std::vector<Vec2>& polygon) const {
  if (!paints(f) || polygon.size() < 3) return;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, polygon[0].x(), polygon[0].y());
  for (size_t i = 1; i < polygon.size(); ++i) cairo_line_to(cr, polygon[i].x(), polygon[i].y());
  cairo_close_path(cr);
  cairo_clip(cr);
  set_source(cr, f, corners);
  cairo_paint(cr);
  cairo_restore(cr);
}

}  // namespace flowfold
