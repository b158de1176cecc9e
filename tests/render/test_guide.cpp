// The assembly guide (render/guide.h): hidden faces are not drawn over visible ones, every piece's colour is
// in the guide and on the sheets, the page counts and names agree with the sheets.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "layout/layout.h"
#include "layout/layout_test_nets.h"
#include "mesh/generators.h"
#include "render/cutter_test_util.h"
#include "render/guide.h"
#include "render/render.h"
#include "support/svg_scan.h"

using namespace flowfold;
using namespace flowfold::testing;
namespace fs = std::filesystem;

namespace {

// A net of a cube-like mesh (quads as consecutive triangle pairs, the second sharing the first's diagonal)
// with one piece per quad: the views' pieces name the quads.
Net quad_pieces_net(const Mesh& mesh) {
  std::vector<int> parent(mesh.num_faces(), -1);
  for (int f = 1; f < mesh.num_faces(); f += 2) parent[f] = f - 1;
  return make_net(mesh, build_topology(mesh.num_vertices(), mesh.faces), parent);
}

// Two cubes one behind the other along -Z: a unit cube at the origin and a cube of side 3 behind it.
Mesh cube_behind_cube() {
  Mesh m = make_cube(1.0);
  const Mesh big = make_cube(3.0);
  const int base = m.num_vertices();
  for (const Vec3& p : big.positions) m.positions.push_back(p + Vec3(0, 0, -5));
  for (const Triangle& t : big.faces) m.add_face(t[0] + base, t[1] + base, t[2] + base);
  return m;
}

Sheets sheets_of(const Mesh& mesh, const Net& net) {
  LayoutOptions o;
  o.paper = parse_paper("a4");
  o.title = "cubes";
  return layout_sheets(mesh, net, o);
}

// The sheet piece of mesh face f, from the pages.
int sheet_piece_of(const Sheets& s, int f) {
  for (const Page& p : s.pages)
    for (size_t i = 0; i < p.face_mesh.size(); ++i)
      if (p.face_mesh[i] == f) return p.face_piece[i];
  return -1;
}

Vec3 normal_of(const Mesh& m, int f) { return face_area_vector(m.positions, m.faces[f]).normalized(); }

using Rgb8 = std::array<int, 3>;
Rgb8 rgb8(const Rgba& c) {
  return {static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
          static_cast<int>(std::lround(c.b * 255))};
}

// Every fill colour of an SVG written by Cairo ("fill:rgb(80%,50.196078%,10%)" or "fill:#rrggbb"), 8-bit.
std::set<Rgb8> svg_fills(const std::string& svg) {
  std::set<Rgb8> out;
  for (size_t pos = svg.find("fill:rgb("); pos != std::string::npos; pos = svg.find("fill:rgb(", pos + 1)) {
    double v[3];
    if (std::sscanf(svg.c_str() + pos, "fill:rgb(%lf%%,%lf%%,%lf%%)", &v[0], &v[1], &v[2]) == 3)
      out.insert({static_cast<int>(std::lround(v[0] * 2.55)), static_cast<int>(std::lround(v[1] * 2.55)),
                  static_cast<int>(std::lround(v[2] * 2.55))});
  }
  return out;
}

}  // namespace

TEST_CASE("guide: a cube seen along each axis shows exactly the one face turned to that view") {
  const Mesh cube = make_cube(1.0);
  const Net net = quad_pieces_net(cube);
  const Sheets sheets = sheets_of(cube, net);
  REQUIRE(sheets.pieces.size() == 6);
  const AssemblyGuide g = build_guide(cube, sheets, GuideMode::Page, 2, 2);
  REQUIRE(g.pages.size() == 1);
  const auto& views = g.pages[0].views;
  REQUIRE(views.size() == 4);
  const Vec3 toward[3] = {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()};  // front, side (right), top
  for (int v = 0; v < 3; ++v) {
    CAPTURE(views[v].caption);
    std::set<int> pieces;
    for (const GuideTriangle& t : views[v].triangles) pieces.insert(t.piece);
    REQUIRE(pieces.size() == 1);
    CHECK(views[v].triangles.size() == 2);
    // The piece is the quad facing the viewer.
    int facing_piece = -1;
    for (int f = 0; f < cube.num_faces(); ++f)
      if (normal_of(cube, f).dot(toward[v]) > 0.99) facing_piece = sheet_piece_of(sheets, f);
    CHECK(*pieces.begin() == facing_piece);
    // Its name is printed on it, inside the view.
    REQUIRE(views[v].names.size() == 1);
    CHECK(views[v].names[0].text == sheets.pieces[facing_piece].name);
    CHECK(views[v].box.contains(views[v].names[0].center));
  }
  // At an angle three faces show, the nearer drawn after the farther.
  std::set<int> oblique;
  for (const GuideTriangle& t : views[3].triangles) oblique.insert(t.piece);
  CHECK(oblique.size() == 3);
  // Neighbours: every quad of a cube borders four others.
  for (const GuidePiece& p : g.pieces) CHECK(p.neighbours.size() == 4);
}

TEST_CASE("guide: a face hidden behind a nearer one is drawn before it (rendered pixels show the near cube)") {
  const Mesh mesh = cube_behind_cube();
  const Net net = quad_pieces_net(mesh);
  const Sheets sheets = sheets_of(mesh, net);
  const AssemblyGuide g = build_guide(mesh, sheets, GuideMode::Page, 1, 1);
  const GuideView& front = g.pages[0].views[0];
  int near_piece = -1, far_piece = -1;
  for (int f = 0; f < mesh.num_faces(); ++f)
    if (normal_of(mesh, f).z() > 0.99) (f < 12 ? near_piece : far_piece) = sheet_piece_of(sheets, f);
  REQUIRE(near_piece >= 0);
  REQUIRE(far_piece >= 0);
  // Both front faces are drawn (the far one shows around the near one), the far one first.
  int near_at = -1, far_at = -1;
  Rect near_box{1e9, 1e9, -1e9, -1e9}, far_box = near_box;
  for (size_t i = 0; i < front.triangles.size(); ++i) {
    const GuideTriangle& t = front.triangles[i];
    if (t.piece != near_piece && t.piece != far_piece) continue;
    (t.piece == near_piece ? near_at : far_at) = static_cast<int>(i);
    Rect& b = t.piece == near_piece ? near_box : far_box;
    for (const Vec2& p : t.p)
      b = {std::min(b.x0, p.x()), std::min(b.y0, p.y()), std::max(b.x1, p.x()), std::max(b.y1, p.y())};
  }
  REQUIRE(near_at >= 0);
  REQUIRE(far_at >= 0);
  CHECK(far_at < near_at);
  CHECK(near_box.width() == doctest::Approx(far_box.width() / 3).epsilon(1e-6));
  // Drawn to pixels: inside the near face (off its diagonals) the colour is the near piece's, lit; beside
  // it, within the far face, the far piece's.
  CutterTempDir dir("guide-test");
  RenderOptions ro;
  ro.dpi = 200;
  ro.png_all_pages = true;
  ro.guide = &g;
  const RenderResult r = render_sheets(sheets, load_profile("print"), dir.file("cubes.png"), ro);
  REQUIRE(r.files.size() == sheets.pages.size() + 1);
  cairo_surface_t* png = cairo_image_surface_create_from_png(r.files.back().c_str());
  REQUIRE(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
  const int stride = cairo_image_surface_get_stride(png);
  const unsigned char* data = cairo_image_surface_get_data(png);
  auto pixel = [&](double x_mm, double y_mm) -> Vec3 {
    const int x = static_cast<int>(x_mm * 200 / 25.4), y = static_cast<int>(y_mm * 200 / 25.4);
    const uint32_t v = *reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x);
    return Vec3((v >> 16) & 255, (v >> 8) & 255, v & 255) / 255.0;
  };
  // The same hue, darker by the lighting: the pixel is a multiple (0.6 to 1) of the piece's colour.
  auto is_lit = [](const Vec3& px, const Rgba& c) {
    const Vec3 col(c.r, c.g, c.b);
    const double k = px.dot(col) / col.dot(col);
    return k > 0.6 && k <= 1.01 && (px - k * col).norm() < 0.02;
  };
  const Vec3 near_px = pixel(near_box.x0 + 0.3 * near_box.width(), near_box.y0 + 0.6 * near_box.height());
  const Vec3 far_px = pixel(far_box.x0 + 0.12 * far_box.width(), far_box.y0 + 0.55 * far_box.height());
  CAPTURE(near_px.transpose());
  CAPTURE(far_px.transpose());
  CAPTURE(near_box.x0);
  CAPTURE(near_box.y0);
  CAPTURE(near_box.x1);
  CAPTURE(cairo_image_surface_get_width(png));
  CAPTURE(r.files.back());
  CHECK(is_lit(near_px, g.pieces[near_piece].color));
  CHECK_FALSE(is_lit(near_px, g.pieces[far_piece].color));
  CHECK(is_lit(far_px, g.pieces[far_piece].color));
  cairo_surface_destroy(png);
}

TEST_CASE("guide: every piece's colour is in the guide (SVG) and on the sheets (the tag behind its name)") {
  const Mesh cube = make_cube(1.0);
  const Net net = quad_pieces_net(cube);
  const Sheets sheets = sheets_of(cube, net);
  for (GuideMode mode : {GuideMode::Page, GuideMode::Pieces}) {
    const int guide_pages = guide_page_count(sheets, mode);
    const AssemblyGuide g =
        build_guide(cube, sheets, mode, static_cast<int>(sheets.pages.size()) + 1,
                    static_cast<int>(sheets.pages.size()) + guide_pages);
    REQUIRE(static_cast<int>(g.pages.size()) == guide_pages);
    CHECK(guide_pages == (mode == GuideMode::Page ? 1 : 2));
    CutterTempDir dir("guide-test");
    RenderOptions ro;
    ro.guide = &g;
    const RenderResult r = render_sheets(sheets, load_profile("print"), dir.file("cube.svg"), ro);
    REQUIRE(r.files.size() == sheets.pages.size() + g.pages.size());
    std::set<Rgb8> on_sheets, in_guide;
    for (size_t i = 0; i < r.files.size(); ++i)
      for (const Rgb8& c : svg_fills(slurp(r.files[i]))) (i < sheets.pages.size() ? on_sheets : in_guide).insert(c);
    std::set<Rgb8> colours;
    for (size_t p = 0; p < sheets.pieces.size(); ++p) {
      const Rgb8 c = rgb8(g.pieces[p].color);
      colours.insert(c);
      CAPTURE(sheets.pieces[p].name);
      CHECK(on_sheets.count(c) == 1);
      CHECK(in_guide.count(c) == 1);
    }
    CHECK(colours.size() == sheets.pieces.size());  // one colour each
    // The guide's pages say their numbers; the last says "of" the whole count.
    const std::string last = slurp(r.files.back());
    CHECK(g.pages.back().labels.back().text ==
          "page " + std::to_string(r.files.size()) + " of " + std::to_string(r.files.size()) + ", assembly guide");
  }
  // Without a guide the sheets carry no tags: no piece colour on them.
  CutterTempDir dir("guide-test");
  const RenderResult plain = render_sheets(sheets, load_profile("print"), dir.file("plain.svg"));
  const std::set<Rgb8> fills = svg_fills(slurp(plain.files[0]));
  for (size_t p = 0; p < sheets.pieces.size(); ++p) CHECK(fills.count(rgb8(guide_color(static_cast<int>(p)))) == 0);
}

TEST_CASE("guide: colours are light, distinct for the first 64 pieces, and 8-bit exact") {
  std::set<Rgb8> seen;
  for (int i = 0; i < 64; ++i) {
    const Rgba c = guide_color(i);
    CHECK(0.299 * c.r + 0.587 * c.g + 0.114 * c.b > 0.65);  // a dark letter reads on it
    CHECK(c.r * 255 == doctest::Approx(std::round(c.r * 255)));
    seen.insert(rgb8(c));
  }
  CHECK(seen.size() == 64);
}

TEST_CASE("guide: page numbers of the sheets count the guide's pages") {
  const Mesh cube = make_cube(1.0);
  Sheets sheets = sheets_of(cube, quad_pieces_net(cube));
  const int n = static_cast<int>(sheets.pages.size());
  renumber_pages(sheets, n + 1);
  for (int p = 0; p < n; ++p)
    for (const Label& l : sheets.pages[p].labels)
      if (l.kind == LabelKind::PageNumber) CHECK(l.text == "page " + std::to_string(p + 1) + " of " + std::to_string(n + 1));
  CHECK_THROWS_AS(parse_guide_mode("pages"), UsageError);
  CHECK(parse_guide_mode("pieces") == GuideMode::Pieces);
}
