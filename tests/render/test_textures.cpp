#include <doctest/doctest.h>

#include <cairo.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "layout/layout.h"
#include "mesh/load.h"
#include "render/render.h"
#include "render/cutter_test_util.h"
#include "render/pixel_test_util.h"
#include "render/texture.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {


cairo_surface_t* decode_png(const std::vector<unsigned char>& bytes) {
  struct Reader {
    const std::vector<unsigned char>* b;
    size_t pos;
  } r{&bytes, 0};
  return cairo_image_surface_create_from_png_stream(
      [](void* c, unsigned char* data, unsigned int n) {
        auto* rd = static_cast<Reader*>(c);
        if (rd->pos + n > rd->b->size()) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(data, rd->b->data() + rd->pos, n);
        rd->pos += n;
        return CAIRO_STATUS_SUCCESS;
      },
      &r);
}

/// Paints every face of a net at `px_per_mm` pixels per net unit × `mm` and returns the image and where
/// each face went (page mm).
struct Painted {
  cairo_surface_t* image = nullptr;
  std::vector<std::array<Vec2, 3>> corners;
  double px_per_mm = 4;
  ~Painted() {
    if (image) cairo_surface_destroy(image);
  }
};

void paint_net(const Mesh& mesh, const Net& net, const TexturePainter& painter, Painted& out, double mm_per_unit) {
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const auto& c : net.corners)
    for (const Vec2& p : c) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double margin = 5;
  const Vec2 size = (hi - lo) * mm_per_unit + Vec2(2 * margin, 2 * margin);
  out.image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(size.x() * out.px_per_mm) + 1,
                                         static_cast<int>(size.y() * out.px_per_mm) + 1);
  cairo_t* cr = cairo_create(out.image);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_scale(cr, out.px_per_mm, out.px_per_mm);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    std::array<Vec2, 3> c;
    for (int k = 0; k < 3; ++k) {
      const Vec2 q = (net.corners[f][k] - lo) * mm_per_unit;
      c[k] = Vec2(margin + q.x(), margin + (hi - lo).y() * mm_per_unit - q.y());  // y down, as pages are
    }
    out.corners.push_back(c);
    painter.paint_face(cr, f, c);
  }
  cairo_destroy(cr);
}

}  // namespace

TEST_CASE("textures: the textured box's faces show the texture at their UVs") {
  const Mesh mesh = load_mesh(FLOWFOLD_SOURCE_DIR "/examples/box_textured.gltf");
  REQUIRE(mesh.has_uv());
  REQUIRE(mesh.materials.size() == 1);
  REQUIRE_FALSE(mesh.materials[0].texture_bytes.empty());
  const TexturePainter painter(mesh);
  CHECK(painter.warnings().empty());
  CHECK(painter.any());
  const Net net = tabu_net(mesh);
  Painted img;
  paint_net(mesh, net, painter, img, 2.0);
  cairo_surface_t* tex = decode_png(mesh.materials[0].texture_bytes);
  REQUIRE(cairo_surface_status(tex) == CAIRO_STATUS_SUCCESS);
  const int tw = cairo_image_surface_get_width(tex), th = cairo_image_surface_get_height(tex);
  int compared = 0, matched = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    int face_samples = 0;
    const auto& uv = mesh.corner_uv[f];
    const Eigen::Vector2d u0 = uv[0].cast<double>(), u1 = uv[1].cast<double>(), u2 = uv[2].cast<double>();
    Eigen::Matrix2d U;
    U << (u1 - u0), (u2 - u0);
    REQUIRE(std::abs(U.determinant()) > 1e-9);
    // Texel centres inside the face's UV triangle (well inside: bilinear filtering is exact at a centre).
    for (int j = 0; j < th; ++j)
      for (int i = 0; i < tw; ++i) {
        const Eigen::Vector2d t((i + 0.5) / tw, (j + 0.5) / th);
        const Eigen::Vector2d ab = U.inverse() * (t - u0);
        const double b1 = ab.x(), b2 = ab.y(), b0 = 1 - b1 - b2;
        if (std::min({b0, b1, b2}) < 0.08) continue;
        const Vec2 p = img.corners[f][0] * b0 + img.corners[f][1] * b1 + img.corners[f][2] * b2;
        const Rgb got = pixel(img.image, static_cast<int>(p.x() * img.px_per_mm), static_cast<int>(p.y() * img.px_per_mm));
        const Rgb want = pixel(tex, i, j);
        ++compared, ++face_samples;
        if (close(got, want, 10)) ++matched;
      }
    CHECK(face_samples > 0);
  }
  cairo_surface_destroy(tex);
  CHECK(compared > 12);
  CHECK(matched == compared);
}

namespace {
/// Distance from p to the closed triangle t.
double distance_to_triangle(const Vec2& p, const std::array<Vec2, 3>& t) {
  auto side = [](const Vec2& a, const Vec2& b, const Vec2& q) { return (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x(); };
  const double s0 = side(t[0], t[1], p), s1 = side(t[1], t[2], p), s2 = side(t[2], t[0], p);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0;
  double best = 1e300;
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = t[k], b = t[(k + 1) % 3];
    const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + u * (b - a) - p).norm());
  }
  return best;
}
}  // namespace

TEST_CASE("textures: the bleed grows a face by its width, and a sliver's corners by at most four widths") {
  Mesh mesh = make_cube(1.0);
  Material m;
  m.base_color = {0, 0, 0, 1};
  mesh.materials = {m};
  mesh.face_material.assign(mesh.num_faces(), 0);
  const TexturePainter painter(mesh);
  const double px = 4, bleed = 2;  // pixels per mm; a wide bleed so it spans pixels
  // A plain triangle, and a needle 60 mm long and 0.01 mm wide (assimp's regr01.obj has such faces: grown about
  // its incentre by the full bleed, its corners went kilometres out and its fill crossed the page).
  for (const std::array<Vec2, 3>& t : {std::array<Vec2, 3>{Vec2(20, 20), Vec2(60, 20), Vec2(20, 60)},
                                       std::array<Vec2, 3>{Vec2(10, 40), Vec2(70, 40), Vec2(70, 40.01)}}) {
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(80 * px), static_cast<int>(80 * px));
    cairo_t* cr = cairo_create(img);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, px, px);
    painter.paint_face(cr, 0, t, bleed);
    cairo_destroy(cr);
    double farthest = 0;
    int inked = 0;
    for (int y = 0; y < 80 * px; ++y)
      for (int x = 0; x < 80 * px; ++x)
        if (pixel(img, x, y).r < 128) {
          ++inked;
          farthest = std::max(farthest, distance_to_triangle(Vec2((x + 0.5) / px, (y + 0.5) / px), t));
        }
    const bool needle = t[2].y() - t[1].y() < 1;
    CAPTURE(needle);
    CHECK(inked > 0);
    CHECK(farthest <= 4 * bleed + 1 / px);
    if (!needle) {
      CHECK(farthest >= bleed - 1 / px);  // the sides move out by the whole bleed
      CHECK(pixel(img, static_cast<int>(40 * px), static_cast<int>((20 - bleed / 2) * px)).r < 128);
    }
    cairo_surface_destroy(img);
  }
}

TEST_CASE("textures: without a texture a face gets its material's base colour, sRGB") {
  Mesh mesh = make_cube(1.0);
  Material m;
  m.name = "rust";
  m.base_color = {0.5, 0.2, 0.05, 1.0};
  mesh.materials = {m};
  mesh.face_material.assign(mesh.num_faces(), 0);
  const TexturePainter painter(mesh);
  CHECK(painter.warnings().empty());
  const Net net = tabu_net(mesh);
  Painted img;
  paint_net(mesh, net, painter, img, 30.0);
  const Rgb want{static_cast<int>(std::lround(255 * linear_to_srgb(0.5))),
                 static_cast<int>(std::lround(255 * linear_to_srgb(0.2))),
                 static_cast<int>(std::lround(255 * linear_to_srgb(0.05)))};
  for (const auto& c : img.corners) {
    const Vec2 centre = (c[0] + c[1] + c[2]) / 3.0;
    CHECK(close(pixel(img.image, static_cast<int>(centre.x() * img.px_per_mm), static_cast<int>(centre.y() * img.px_per_mm)),
                want, 2));
  }
  CHECK(linear_to_srgb(0) == 0);
  CHECK(linear_to_srgb(1) == doctest::Approx(1));
  // A texture that is not a PNG falls back to the base colour, with a warning.
  mesh.materials[0].texture_bytes = {0xFF, 0xD8, 0xFF, 0xE0};
  mesh.materials[0].texture_mime = "image/jpeg";
  const TexturePainter jpeg(mesh);
  CHECK(jpeg.warnings().size() == 1);
  CHECK(jpeg.paints(0));
}

TEST_CASE("textures: the textured box unfolded and rendered to PNG shows the texture at each face's UVs") {
  const Mesh mesh = load_mesh(FLOWFOLD_SOURCE_DIR "/examples/box_textured.gltf");
  const Net net = tabu_net(mesh);
  LayoutOptions lo;
  lo.title = "box";
  const Sheets sheets = layout_sheets(mesh, net, lo);
  REQUIRE(sheets.pages.size() == 1);
  const Page& page = sheets.pages[0];
  REQUIRE(page.face_mesh.size() == page.faces.size());
  CutterTempDir dir("textures");
  RenderOptions ro;
  ro.dpi = 100;
  ro.mesh = &mesh;
  const RenderResult r = render_sheets(sheets, load_profile("print"), dir.file("box.png"), ro);
  CHECK(r.warnings.empty());
  cairo_surface_t* png = cairo_image_surface_create_from_png(dir.file("box.png").c_str());
  REQUIRE(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
  cairo_surface_t* tex = decode_png(mesh.materials[0].texture_bytes);
  const int tw = cairo_image_surface_get_width(tex), th = cairo_image_surface_get_height(tex);
  const double px = 100 / 25.4;
  int compared = 0, matched = 0;
  std::set<int> faces_seen;
  for (size_t i = 0; i < page.faces.size(); ++i) {
    const int f = page.face_mesh[i];
    const auto& uv = mesh.corner_uv[f];
    const Eigen::Vector2d u0 = uv[0].cast<double>(), u1 = uv[1].cast<double>(), u2 = uv[2].cast<double>();
    Eigen::Matrix2d U;
    U << (u1 - u0), (u2 - u0);
    for (int j = 0; j < th; ++j)
      for (int k = 0; k < tw; ++k) {
        const Eigen::Vector2d t((k + 0.5) / tw, (j + 0.5) / th);
        const Eigen::Vector2d ab = U.inverse() * (t - u0);
        const double b1 = ab.x(), b2 = ab.y(), b0 = 1 - b1 - b2;
        if (std::min({b0, b1, b2}) < 0.1) continue;
        const Vec2 p = page.faces[i][0] * b0 + page.faces[i][1] * b1 + page.faces[i][2] * b2;
        // Skip texels under a printed label or line (dark, far from both texture colours): the 3×3 pixels
        // around must agree within the texture's own bilinear gradient (about 8 levels per pixel here).
        const Rgb want = pixel(tex, k, j);
        const int x = static_cast<int>(p.x() * px), y = static_cast<int>(p.y() * px);
        bool uniform = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) uniform = uniform && close(pixel(png, x + dx, y + dy), pixel(png, x, y), 24);
        if (!uniform) continue;
        ++compared;
        faces_seen.insert(f);
        if (close(pixel(png, x, y), want, 12)) ++matched;
      }
  }
  cairo_surface_destroy(tex);
  cairo_surface_destroy(png);
  CHECK(faces_seen.size() == static_cast<size_t>(mesh.num_faces()));
  CHECK(compared > 24);
  CHECK(matched == compared);
}

TEST_CASE("textures: --tab-fill texture paints tabs in the glued face's texture instead of grey") {
  const Mesh mesh = load_mesh(FLOWFOLD_SOURCE_DIR "/examples/box_textured.gltf");
  const Net net = tabu_net(mesh);
  const Sheets sheets = layout_sheets(mesh, net, LayoutOptions{});
  const Page& page = sheets.pages.at(0);
  REQUIRE_FALSE(page.tabs.empty());
  CutterTempDir dir("tab-textures");
  RenderOptions ro;
  ro.dpi = 100;
  ro.mesh = &mesh;
  for (bool textured : {false, true}) {
    ro.tab_texture = textured;
    render_sheets(sheets, load_profile("print"), dir.file("tabs.png"), ro);
    cairo_surface_t* png = cairo_image_surface_create_from_png(dir.file("tabs.png").c_str());
    int grey = 0, from_texture = 0, samples = 0;
    for (const Tab& t : page.tabs) {
      REQUIRE(t.glued_to >= 0);
      // Points spread over the tab (convex combinations of its corners, pulled towards its centroid).
      Vec2 centroid(0, 0);
      for (const Vec2& q : t.polygon) centroid += q / static_cast<double>(t.polygon.size());
      for (const Vec2& corner : t.polygon)
        for (double w : {0.3, 0.6}) {
          const Vec2 p = centroid + w * (corner - centroid);
          const Rgb c = pixel(png, static_cast<int>(p.x() * 100 / 25.4), static_cast<int>(p.y() * 100 / 25.4));
          ++samples;
          if (close(c, Rgb{0xE0, 0xE0, 0xE0}, 4)) ++grey;
          // The checker's orange and blue and their bilinear blends are all far from the light grey.
          if (!close(c, Rgb{0xE0, 0xE0, 0xE0}, 40) && !close(c, Rgb{0xFF, 0xFF, 0xFF}, 40)) ++from_texture;
        }
    }
    cairo_surface_destroy(png);
    CAPTURE(textured);
    if (textured) {
      CHECK(grey == 0);
      CHECK(from_texture >= samples * 3 / 4);  // the rest: edge ids, lines, texel borders
    } else {
      CHECK(from_texture == 0);
      CHECK(grey >= samples * 3 / 4);
    }
  }
}

TEST_CASE("textures: edge ids on a textured sheet get a light halo, and nothing else on the sheet changes") {
  const Mesh mesh = load_mesh(FLOWFOLD_SOURCE_DIR "/examples/box_textured.gltf");
  const Net net = tabu_net(mesh);
  const Sheets sheets = layout_sheets(mesh, net, LayoutOptions{});
  const Page& page = sheets.pages.at(0);
  const Profile with = load_profile("print");
  REQUIRE(with.edge_id.halo.a > 0);
  Profile without = with;
  without.edge_id.halo.a = 0;
  CutterTempDir dir("halo");
  const double dpi = 150, px = dpi / 25.4;
  RenderOptions ro;
  ro.dpi = dpi;
  auto read = [&](const std::string& name) { return slurp(dir.file(name)); };
  // Without a texture the halo is not drawn at all: the same bytes.
  render_sheets(sheets, with, dir.file("plain_with.png"), ro);
  render_sheets(sheets, without, dir.file("plain_without.png"), ro);
  CHECK(read("plain_with.png") == read("plain_without.png"));

  ro.mesh = &mesh;
  render_sheets(sheets, with, dir.file("with.png"), ro);
  render_sheets(sheets, without, dir.file("without.png"), ro);
  cairo_surface_t* a = cairo_image_surface_create_from_png(dir.file("with.png").c_str());
  cairo_surface_t* b = cairo_image_surface_create_from_png(dir.file("without.png").c_str());
  REQUIRE(cairo_surface_status(a) == CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(a), h = cairo_image_surface_get_height(a);
  int ids = 0;
  for (const Label& l : page.labels) ids += l.kind == LabelKind::EdgeId;
  REQUIRE(ids > 0);
  std::vector<char> near_id(static_cast<size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) near_id[static_cast<size_t>(y) * w + x] = under_edge_id(page, Vec2(x + 0.5, y + 0.5) / px, 2 / px);
  auto white = [](const Rgb& c) { return c.r >= 235 && c.g >= 235 && c.b >= 235; };
  int changed_elsewhere = 0, white_with = 0, white_without = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Rgb pa = pixel(a, x, y), pb = pixel(b, x, y);
      if (!near_id[static_cast<size_t>(y) * w + x]) {
        changed_elsewhere += !close(pa, pb, 0);
        continue;
      }
      white_with += white(pa);
      white_without += white(pb);
    }
  cairo_surface_destroy(a);
  cairo_surface_destroy(b);
  CHECK(changed_elsewhere == 0);
  CAPTURE(white_without);
  CHECK(white_with > white_without + 20 * ids);  // a ring of light round every id's digits
}
