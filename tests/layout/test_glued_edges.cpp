#include <doctest/doctest.h>

#include <cmath>
#include <map>

#include "layout/glued_edges.h"
#include "layout/labels.h"
#include "layout/layout.h"
#include "layout/layout_test_nets.h"

using namespace flowfold;
using namespace flowfold::testing;

namespace {

/// Faces 0..n-1 in one chain: each hinges on the one before it.
std::vector<int> chain_parents(int n) {
  std::vector<int> parent(n);
  for (int f = 0; f < n; ++f) parent[f] = f - 1;
  return parent;
}

/// Two 2 × 1 rectangles meeting at a right angle along y = 0, that side split at M = (1, 0, 0) in both, so it
/// is two collinear mesh edges a0–M and M–a1. Faces 0-2 are the rectangle in z = 0, faces 3-5 the one in y = 0.
Mesh make_split_side_pair() {
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0), Vec3(2, 0, 1), Vec3(0, 0, 1)};
  enum { a0, M, a1, a2, a3, b2, b3 };
  m.add_face(a0, M, a3);
  m.add_face(M, a2, a3);
  m.add_face(M, a1, a2);
  m.add_face(M, a0, b3);
  m.add_face(M, b3, b2);
  m.add_face(M, b2, a1);
  return m;
}

struct Counts {
  int ids = 0, tabs = 0, folds = 0, tab_folds = 0;
  double cut_length = 0;
  std::map<std::string, int> id_count;
};

Counts count(const Sheets& s) {
  Counts c;
  for (const Page& page : s.pages) {
    for (const Label& l : page.labels)
      if (l.kind == LabelKind::EdgeId) ++c.ids, ++c.id_count[l.text];
    c.tabs += static_cast<int>(page.tabs.size());
    for (const FoldLine& f : page.folds) (f.kind == FoldKind::Tab ? c.tab_folds : c.folds) += 1;
    for (const Segment& seg : page.cuts) c.cut_length += (seg.b - seg.a).norm();
  }
  return c;
}

GluedEdges glued_of(const Mesh& m, const Net& net) {
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  const NetEdges edges = classify_net_edges(m, m.positions, topo, net);
  std::vector<int> piece_of(net.num_faces(), -1);
  for (size_t p = 0; p < net.pieces.size(); ++p)
    for (int f : net.pieces[p].faces) piece_of[f] = static_cast<int>(p);
  return find_glued_edges(net, topo, edges, piece_of);
}

}  // namespace

TEST_CASE("closed cut: a flat fan of six triangles is one face, its one cut edge closed: no line, no tab, no id") {
  const Mesh fan = make_fan(6, 0);
  const Topology topo = build_topology(fan.num_vertices(), fan.faces);
  const Net net = make_net(fan, topo, chain_parents(6));
  REQUIRE(net.pieces.size() == 1);
  const GluedEdges g = glued_of(fan, net);
  CHECK(g.closed_cuts == 1);
  CHECK(g.glued.empty());
  const int spoke = find_edge(topo, 0, 1);  // between the chain's last face and its first
  CHECK(g.closed[spoke] == 1);
  CHECK(g.glued_of[spoke] == -1);

  for (TabMode tabs : {TabMode::One, TabMode::Both}) {
    LayoutOptions o;
    o.tabs = tabs;
    const Sheets s = layout_sheets(fan, net, o);
    CHECK(s.cut_pairs == 0);
    CHECK(s.closed_cuts == 1);
    const Counts c = count(s);
    CHECK(c.ids == 0);
    CHECK(c.tabs == 0);
    CHECK(c.folds == 0);  // every hinge and the closed cut lie in one plane
    // The cut lines are the hexagon's outline and nothing else: six sides of length 1 (radius 1).
    CHECK(c.cut_length == doctest::Approx(6 * s.scale));
    int segments = 0;
    for (const Page& page : s.pages) segments += static_cast<int>(page.cuts.size());
    CHECK(segments == 6);
  }
}

TEST_CASE("a raised fan (a cone) keeps its cut: both sides differ on the sheet, one glued edge with a tab and two ids") {
  const Mesh cone = make_fan(6, 0.4);
  const Topology topo = build_topology(cone.num_vertices(), cone.faces);
  const Net net = make_net(cone, topo, chain_parents(6));
  const GluedEdges g = glued_of(cone, net);
  CHECK(g.closed_cuts == 0);
  REQUIRE(g.glued.size() == 1);
  const Sheets s = layout_sheets(cone, net, LayoutOptions{});
  CHECK(s.cut_pairs == 1);
  const Counts c = count(s);
  CHECK(c.ids == 2);
  CHECK(c.id_count.at("1") == 2);
  CHECK(c.tabs + s.tabs_dropped == 1);
  CHECK(c.folds == 5);  // five bent hinges between the six faces of the chain
}

TEST_CASE("a square of two triangles: the diagonal is a flat hinge (not drawn); as two pieces it is one glued edge") {
  Mesh sq;
  sq.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  sq.add_face(0, 1, 2);
  sq.add_face(0, 2, 3);
  const Topology topo = build_topology(sq.num_vertices(), sq.faces);
  {
    const Net net = make_net(sq, topo, {-1, 0});
    const Sheets s = layout_sheets(sq, net, LayoutOptions{});
    const Counts c = count(s);
    CHECK(s.cut_pairs == 0);
    CHECK(c.folds == 0);
    CHECK(c.ids == 0);
    CHECK(c.cut_length == doctest::Approx(4 * s.scale));
  }
  {
    const Net net = make_net(sq, topo, {-1, -1});
    REQUIRE(net.pieces.size() == 2);
    const Sheets s = layout_sheets(sq, net, LayoutOptions{});
    CHECK(s.cut_pairs == 1);
    CHECK(s.closed_cuts == 0);
    const Counts c = count(s);
    CHECK(c.ids == 2);
    CHECK(c.tabs == 1);
  }
}

TEST_CASE("collinear cut edges along one side glued to one neighbouring side are one glued edge: one id, one tab") {
  const Mesh m = make_split_side_pair();
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  // Each rectangle its own piece: the split side's two mesh edges are cut, both sides collinear.
  const Net net = make_net(m, topo, {-1, 0, 1, -1, 3, 4});
  REQUIRE(net.pieces.size() == 2);
  const GluedEdges g = glued_of(m, net);
  REQUIRE(g.glued.size() == 1);
  CHECK(g.merged == 1);
  CHECK(g.glued[0].edges.size() == 2);
  for (int side = 0; side < 2; ++side) {
    CHECK(g.glued[0].sides[side].size() == 2);
    CHECK((g.glued[0].base[side][1] - g.glued[0].base[side][0]).norm() == doctest::Approx(2.0));
  }
  for (TabMode tabs : {TabMode::One, TabMode::Both}) {
    LayoutOptions o;
    o.tabs = tabs;
    const Sheets s = layout_sheets(m, net, o);
    CHECK(s.cut_pairs == 1);
    CHECK(s.merged_cuts == 1);
    const Counts c = count(s);
    CHECK(c.ids == 2);
    CHECK(c.id_count.at("1") == 2);
    CHECK(c.tabs == (tabs == TabMode::Both ? 2 : 1));
    CHECK(c.tab_folds == c.tabs);
    for (const Page& page : s.pages)
      for (const Tab& t : page.tabs) CHECK((t.polygon[1] - t.polygon[0]).norm() == doctest::Approx(2 * s.scale));
    // Outline: the two rectangles' 6 + 6 units, each tab adding its two sides and top instead of its base.
    CHECK(c.cut_length > 12 * s.scale - 1e-9);
  }
}

TEST_CASE("a cut collinear with a hinge closes when unfolded, and is drawn as the fold it is") {
  const Mesh m = make_split_side_pair();
  const Topology topo = build_topology(m.num_vertices(), m.faces);
  // One piece: face 3 hinges on face 0 across a0–M, so M–a1 (cut) lies on the same line on both sides.
  const Net net = make_net(m, topo, {-1, 0, 1, 0, 3, 4});
  REQUIRE(net.pieces.size() == 1);
  const GluedEdges g = glued_of(m, net);
  CHECK(g.closed_cuts == 1);
  CHECK(g.glued.empty());
  LayoutOptions o;
  o.tabs = TabMode::None;
  const Sheets s = layout_sheets(m, net, o);
  CHECK(s.cut_pairs == 0);
  int folds = 0;
  double fold_length = 0;
  for (const Page& page : s.pages)
    for (const FoldLine& f : page.folds) {
      ++folds;
      fold_length += (f.line.b - f.line.a).norm();
      CHECK(f.angle_deg == doctest::Approx(90));
    }
  CHECK(folds == 2);  // the hinge a0–M and the closed cut M–a1, one straight fold of 2 units
  CHECK(fold_length == doctest::Approx(2 * s.scale));
}
