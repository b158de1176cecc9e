#pragma once
// Sheets and independent measurements shared by the cutter output tests.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include "layout/layout.h"
#include "layout/layout_test_nets.h"
#include "mesh/topology.h"

namespace flowfold::testing {

struct CutterTempDir {
  std::filesystem::path path;
  explicit CutterTempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() / ("flowfold-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~CutterTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A laid-out net with the mesh it came from.
struct LaidOut {
  Mesh mesh;
  Net net;
  Sheets sheets;
};

/// The cube as one Tabu piece on A4 (one page), or the icosphere as one piece per face at 80 mm per unit
/// (many pieces, several pages).
inline const LaidOut& cube_layout() {
  static const LaidOut l = [] {
    LaidOut x{make_cube(1.0), {}, {}};
    x.net = tabu_net(x.mesh);
    LayoutOptions o;
    o.title = "cube";
    x.sheets = layout_sheets(x.mesh, x.net, o);
    return x;
  }();
  return l;
}
inline const LaidOut& ico_pieces_layout() {
  static const LaidOut l = [] {
    LaidOut x{make_icosphere(1), {}, {}};
    x.net = face_pieces_net(x.mesh);
    LayoutOptions o;
    o.size_mode = SizeMode::Scale;
    o.size = 80;
    o.title = "ico";
    x.sheets = layout_sheets(x.mesh, x.net, o);
    return x;
  }();
  return l;
}
/// An icosphere (80 faces) as one Tabu piece: a long, ragged outline.
inline const LaidOut& ico_one_piece_layout() {
  static const LaidOut l = [] {
    LaidOut x{make_icosphere(1), {}, {}};
    x.net = tabu_net(x.mesh);
    LayoutOptions o;
    o.title = "ico1";
    x.sheets = layout_sheets(x.mesh, x.net, o);
    return x;
  }();
  return l;
}

/// The cut perimeter of a net piece in mm, from the 3D mesh: every face edge whose neighbour across is not
/// its tree parent or child (so the edge is cut or a boundary), at the sheets' scale. Independent of the
/// layout's drawing.
inline double piece_cut_perimeter(const LaidOut& l, int net_piece) {
  const Topology topo = build_topology(l.mesh.num_vertices(), l.mesh.faces);
  const std::vector<int>& faces = l.net.pieces[net_piece].faces;
  const std::set<int> in(faces.begin(), faces.end());
  double per = 0;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int g = topo.neighbor[f][k];
      const bool hinge = g >= 0 && in.count(g) && (l.net.parent[f] == g || l.net.parent[g] == f);
      if (!hinge) per += (l.mesh.corner(f, (k + 1) % 3) - l.mesh.corner(f, k)).norm() * l.sheets.scale;
    }
  return per;
}

/// Glue tabs' free sides (their perimeter less the base on the edge), and their bases, in mm.
inline std::pair<double, double> tab_sides_and_bases(const Tab& t) {
  double per = 0;
  for (size_t i = 0; i < t.polygon.size(); ++i) per += (t.polygon[(i + 1) % t.polygon.size()] - t.polygon[i]).norm();
  const double base = (t.polygon[1] - t.polygon[0]).norm();
  return {per - base, base};
}

/// The points of a path's d (M/L/Z with absolute coordinates, as our writer makes them) and whether it closes.
inline std::pair<std::vector<Vec2>, bool> parse_d(const std::string& d) {
  std::vector<Vec2> pts;
  std::istringstream in(d);
  std::string tok;
  bool closed = false;
  while (in >> tok) {
    if (tok == "Z") {
      closed = true;
      continue;
    }
    REQUIRE((tok[0] == 'M' || tok[0] == 'L'));
    const double x = std::stod(tok.substr(1));
    double y = 0;
    in >> y;
    pts.emplace_back(x, y);
  }
  return {pts, closed};
}

inline bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

}  // namespace flowfold::testing
