// `flowfold MODEL -o OUT.pdf --simplify-to-unfold` as a user runs it, on a small textured, ruffled open disk that
// Tabu and the segmentation leave in several pieces: one piece of a simplified shape, its distance stated in the
// summary, the net JSON and the PDF's title block, the net overlap-free (checked here from the JSON's own corners),
// still textured, and the same bytes from a second run.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/cli_support.h"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using flowfold::test::read_file;
using flowfold::test::run_command;
using flowfold::test::run_flowfold;
using flowfold::test::scratch_dir;

namespace {

using Point = std::array<double, 2>;
using Corners = std::array<Point, 3>;

// The 8 × 8 PNG of examples/box_textured.gltf.
constexpr unsigned char kTexturePng[] = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
    0x00, 0x08, 0x00, 0x00, 0x00, 0x08, 0x08, 0x02, 0x00, 0x00, 0x00, 0x4b, 0x6d, 0x29, 0xdc, 0x00, 0x00, 0x00,
    0x19, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0x50, 0x48, 0xf8, 0xff, 0xbf, 0x41, 0x01, 0x93, 0x64, 0xc0,
    0x2a, 0x0a, 0x24, 0x19, 0x06, 0xa5, 0x0e, 0x00, 0xfa, 0x02, 0x63, 0xc1, 0x53, 0x5b, 0xe4, 0x0f, 0x00, 0x00,
    0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// An open disk of `rings` × `sectors` quads, height a r² sin(2θ) (as tests/approx's ruffled disk): 60 faces at
// 3 × 12, with a UV per vertex (its x, y) into a texture (disk.mtl, skin.png beside `path`).
void write_ruffled_disk(const fs::path& path, int rings, int sectors, double amplitude) {
  std::ofstream(path.parent_path() / "disk.mtl") << "newmtl skin\nKd 1 1 1\nmap_Kd skin.png\n";
  std::ofstream(path.parent_path() / "skin.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(kTexturePng), sizeof kTexturePng);
  std::ofstream obj(path);
  obj.precision(17);
  obj << "mtllib disk.mtl\nusemtl skin\n";
  auto vertex = [&](double x, double y, double z) {
    obj << "v " << x << ' ' << y << ' ' << z << '\n';
    obj << "vt " << 0.5 + 0.5 * x << ' ' << 0.5 + 0.5 * y << '\n';
  };
  vertex(0, 0, 0);
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double r = double(i) / rings, t = 2.0 * M_PI * j / sectors;
      vertex(r * std::cos(t), r * std::sin(t), amplitude * r * r * std::sin(2.0 * t));
    }
  auto at = [&](int i, int j) { return i == 0 ? 1 : 2 + (i - 1) * sectors + (j % sectors); };
  auto face = [&](int a, int b, int c) { obj << "f " << a << '/' << a << ' ' << b << '/' << b << ' ' << c << '/' << c << '\n'; };
  for (int j = 0; j < sectors; ++j) face(at(0, 0), at(1, j), at(1, j + 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
}

// Whether two triangles of the plane share interior points (separating axes, touching within `eps` allowed).
bool interiors_meet(const Corners& a, const Corners& b, double eps) {
  for (const Corners* t : {&a, &b})
    for (int k = 0; k < 3; ++k) {
      const Point& p = (*t)[k];
      const Point& q = (*t)[(k + 1) % 3];
      const double nx = q[1] - p[1], ny = p[0] - q[0];
      const double len = std::hypot(nx, ny);
      if (len == 0.0) continue;
      double lo_a = INFINITY, hi_a = -INFINITY, lo_b = INFINITY, hi_b = -INFINITY;
      for (const Point& c : a) lo_a = std::min(lo_a, (c[0] * nx + c[1] * ny) / len), hi_a = std::max(hi_a, (c[0] * nx + c[1] * ny) / len);
      for (const Point& c : b) lo_b = std::min(lo_b, (c[0] * nx + c[1] * ny) / len), hi_b = std::max(hi_b, (c[0] * nx + c[1] * ny) / len);
      if (std::min(hi_a, hi_b) - std::max(lo_a, lo_b) <= eps) return false;
    }
  return true;
}

// The net JSON read back as another tool would: every face of the unfolded shape once, and no two faces of a
// piece overlapping in the plane (brute force over the JSON's own uv corners). Returns the faces.
int check_net(const Json& j) {
  const int faces = j["source"]["faces"].get<int>();
  std::set<int> seen;
  double extent = 0.0;
  for (const Json& piece : j["pieces"]) {
    std::vector<Corners> placed;
    for (const Json& f : piece["faces"]) {
      CHECK(seen.insert(f["face"].get<int>()).second);
      Corners c;
      for (int k = 0; k < 3; ++k) {
        c[k] = {f["uv"][k][0].get<double>(), f["uv"][k][1].get<double>()};
        extent = std::max({extent, std::abs(c[k][0]), std::abs(c[k][1])});
      }
      placed.push_back(c);
    }
    int overlapping = 0;
    for (size_t a = 0; a < placed.size(); ++a)
      for (size_t b = a + 1; b < placed.size(); ++b) overlapping += interiors_meet(placed[a], placed[b], 1e-9 * extent);
    CHECK(overlapping == 0);
  }
  CHECK(static_cast<int>(seen.size()) == faces);
  return faces;
}

// Appended rather than "'" + s + "'": g++ 12 warns falsely (-Wrestrict) on that operator+ chain at -O2.
std::string quoted(const fs::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

double diagonal_of(const Json& vertices) {
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Json& v : vertices)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k].get<double>()), hi[k] = std::max(hi[k], v[k].get<double>());
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

double number_after(const std::string& text, const std::string& pattern) {
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(pattern)));
  return std::atof(m[1].str().c_str());
}

// Budgets in iterations: the main job's Tabu and flow steps leave the disk in pieces within a second.
const std::string kBudget = " --time-limit 0 --max-iterations 300 --step-iterations 300 --verbose";

}  // namespace

TEST_CASE("--simplify-to-unfold: a textured ruffled disk the main job segments comes out as one textured piece, its distance stated") {
  const fs::path dir = scratch_dir("simplify-cli");
  write_ruffled_disk(dir / "disk.obj", 3, 12, 0.15);
  auto run = [&](const std::string& name) {
    return run_flowfold(quoted(dir / "disk.obj") + " -o " + quoted(dir / (name + ".pdf")) + " --net-json " +
                        quoted(dir / (name + ".json")) + " --simplify-to-unfold" + kBudget);
  };
  const auto r = run("a");
  INFO(r.out);
  REQUIRE(r.code == 0);
  // Without the route this is the net: several pieces (the main job's own note on the same run).
  CHECK(number_after(r.out, "segmented into ([0-9]+) pieces") > 1);
  CHECK(number_after(r.out, "one piece per part instead of ([0-9]+) pieces") > 1);
  // The summary: one piece, an approximation, its distance.
  CHECK(r.out.find("1 piece, 0 overlaps left, route simplify (approximation: step") != std::string::npos);
  const double summary_distance = number_after(r.out, "Hausdorff ([0-9.e-]+) of the diagonal");
  CHECK(r.out.find("flowfold: warning: simplify") == std::string::npos);  // the wall-clock safety net did not act

  const Json j = Json::parse(read_file(dir / "a.json"));
  CHECK(j["method"] == "simplify");
  CHECK(j["approximated"] == true);
  CHECK(j["overlaps"] == 0);
  CHECK(j["pieces"].size() == 1);
  const double distance = j["approximation"]["hausdorff"].get<double>();
  CHECK(distance > 0.0);
  CHECK(distance <= 0.02 * 1.03);  // the route's limit, 2 % of the input's diagonal (this one is over the shape's)
  CHECK(summary_distance == doctest::Approx(distance).epsilon(1e-3));
  CHECK(check_net(j) <= 60);

  // The title block says it is an approximation and how far from the model, in mm at the printed size.
  const auto title = run_command("pdftotext -l 1 " + quoted(dir / "a.pdf") + " -");
  if (title.code == 127) {
    MESSAGE("pdftotext missing: the title block is not read");
  } else {
    REQUIRE(title.code == 0);
    INFO(title.out);
    const std::string text = std::regex_replace(title.out, std::regex("\\s+"), " ");
    const double mm_per_unit = number_after(text, "scale ([0-9.]+) mm per model unit");
    const double mm = number_after(text, "an approximation of its shape, at most ([0-9.]+) mm from it");
    CHECK(mm == doctest::Approx(distance * diagonal_of(j["mesh"]["vertices"]) * mm_per_unit).epsilon(0.01));
  }

  // Still textured: the PDF paints the image (Cairo writes image dictionaries as plain text).
  CHECK(read_file(dir / "a.pdf").find("/Subtype /Image") != std::string::npos);
  CHECK(r.out.find("warning: texture") == std::string::npos);

  // Reproducible: the same bytes again.
  REQUIRE(run("b").code == 0);
  CHECK(read_file(dir / "a.json") == read_file(dir / "b.json"));
  CHECK(read_file(dir / "a.pdf") == read_file(dir / "b.pdf"));

  // The wall clock is only a safety net, and says so when it acts.
  const auto cut = run_flowfold(quoted(dir / "disk.obj") + " -o " + quoted(dir / "c.pdf") + " --simplify-to-unfold" +
                                kBudget + " --approx-time-limit 0.001");
  INFO(cut.out);
  CHECK(cut.code == 0);
  CHECK(cut.out.find("flowfold: warning: simplify: wall-clock safety limit of 0.001 s reached") != std::string::npos);
  fs::remove_all(dir);
}
