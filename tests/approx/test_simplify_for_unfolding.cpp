#include <doctest/doctest.h>

#include <cmath>

#include "approx/carried_tree.h"
#include "approx/hausdorff.h"
#include "approx/local_edits.h"
#include "approx/simplify_for_unfolding.h"
#include "approx/simplify_outcome.h"
#include "mesh/generators.h"
#include "mesh/operators.h"
#include "mesh/topology.h"
#include "unfold/net_check.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

// An open disk of `rings` × `sectors` quads whose height rises as a r² sin(waves θ): a ruffled border much longer
// than a flat disk's (negative curvature everywhere off the centre), the kind of open patch whose nets overlap
// along the border.
Mesh make_ruffled_disk(int rings, int sectors, double amplitude, int waves) {
  Mesh m;
  m.positions.push_back(Vec3::Zero());
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double r = double(i) / rings, t = 2.0 * M_PI * j / sectors;
      m.positions.push_back(Vec3(r * std::cos(t), r * std::sin(t), amplitude * r * r * std::sin(waves * t)));
    }
  auto at = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) m.add_face(at(0, 0), at(1, j), at(1, j + 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// UVs per corner: the vertex's (x, y), shifted by 10 in u on the faces whose centroid has x < 0, so the line x = 0
// is a UV seam (its vertices have two UVs).
Eigen::Vector2f planar_uv(const Vec3& p, bool shifted) { return Eigen::Vector2f(float(p.x() + (shifted ? 10 : 0)), float(p.y())); }
bool left_side(const Mesh& m, int f) {
  const Triangle& t = m.faces[f];
  return m.positions[t[0]].x() + m.positions[t[1]].x() + m.positions[t[2]].x() < 0.0;
}
// Vertices whose faces give them more than one UV.
int seam_vertices(const Mesh& m) {
  std::vector<std::vector<Eigen::Vector2f>> uvs_at(m.num_vertices());
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) uvs_at[m.faces[f][k]].push_back(m.corner_uv[f][k]);
  int n = 0;
  for (const auto& uvs : uvs_at)
    n += std::any_of(uvs.begin(), uvs.end(), [&](const Eigen::Vector2f& uv) { return uv != uvs.front(); });
  return n;
}
void give_seamed_uvs(Mesh& m) {
  m.corner_uv.clear();
  for (int f = 0; f < m.num_faces(); ++f) {
    std::array<Eigen::Vector2f, 3> uv;
    for (int k = 0; k < 3; ++k) uv[k] = planar_uv(m.positions[m.faces[f][k]], left_side(m, f));
    m.corner_uv.push_back(uv);
  }
}

TabuResult tabu_by_iterations(const Mesh& mesh, long iterations) {
  TabuOptions o = fast_tabu_options();
  o.time_limit = 0;
  o.max_iterations = iterations;
  return tabu_unfold(mesh, build_topology(mesh.num_vertices(), mesh.faces), o);
}

// The default wall-clock safety limit stays: it must not trigger, so the runs stay reproducible.
SimplifyForUnfoldingOptions by_iterations(long per_round) {
  SimplifyForUnfoldingOptions o;
  o.first_max_iterations = per_round;
  o.round_max_iterations = per_round;
  o.max_rounds = 40;
  o.max_hausdorff = 0.05;
  o.hausdorff_samples = 1000;
  return o;
}

// The net is an overlap-free unfolding of the returned shape, with every face in it once.
void check_is_net_of(const Mesh& shape, const Net& net) {
  const Topology topo = build_topology(shape.num_vertices(), shape.faces);
  const NetCheck check = check_net(shape, topo, net);
  for (const std::string& p : check.problems) MESSAGE(p);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  CHECK(check.mirrored == 0);
  CHECK(check.max_length_error < 1e-9);
  std::vector<int> seen(shape.num_faces(), 0);
  for (const NetPiece& p : net.pieces)
    for (int f : p.faces) ++seen[f];
  CHECK(std::count(seen.begin(), seen.end(), 1) == shape.num_faces());
}

}  // namespace

TEST_CASE("simplify for unfolding: a ruffled open disk Tabu leaves overlapping becomes one overlap-free piece") {
  const Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  REQUIRE(tabu_by_iterations(disk, 500).overlaps > 0);

  const SimplifyForUnfoldingResult r = simplify_for_unfolding(disk, by_iterations(200));
  MESSAGE("faces " << r.faces_before << " -> " << r.faces_after << ", hausdorff " << r.hausdorff << ", rounds "
                   << r.rounds << ", " << r.note);
  REQUIRE(r.found);
  CHECK(r.approximated);
  CHECK(r.net.pieces.size() == 1);
  CHECK(r.faces_before == disk.num_faces());
  CHECK(r.faces_after < r.faces_before);
  CHECK(r.faces_after == r.mesh.num_faces());
  CHECK(r.hausdorff > 0.0);
  CHECK(r.hausdorff <= 0.05);
  // The distance is the one the hausdorff module measures between the input and the returned shape.
  HausdorffOptions samples;
  samples.samples = 1000;
  CHECK(r.hausdorff == doctest::Approx(hausdorff_distance(disk.positions, disk.faces, r.mesh.positions, r.mesh.faces,
                                                          samples) / bounding_box(disk.positions).diagonal()));
  CHECK(r.net.method == "simplify");
  CHECK(r.net.approximated);
  CHECK(r.net.approximation.hausdorff == r.hausdorff);
  check_is_net_of(r.mesh, r.net);
  // Still an open disk: one component, Euler characteristic 1, every vertex used.
  const Topology topo = build_topology(r.mesh.num_vertices(), r.mesh.faces);
  std::vector<int> component;
  CHECK(face_components(topo, component) == 1);
  CHECK(r.mesh.num_vertices() - topo.num_edges() + r.mesh.num_faces() == 1);
}

TEST_CASE("simplify for unfolding: an easy mesh comes back untouched") {
  const Mesh sphere = make_icosphere(2);
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(sphere, by_iterations(3000));
  REQUIRE(r.found);
  CHECK_FALSE(r.approximated);
  CHECK(r.rounds == 0);
  CHECK(r.hausdorff == 0.0);
  CHECK(r.faces_after == sphere.num_faces());
  CHECK(r.mesh.positions == sphere.positions);
  CHECK(r.mesh.faces == sphere.faces);
  CHECK(r.net.method != "simplify");
  check_is_net_of(r.mesh, r.net);
}

TEST_CASE("simplify for unfolding: iteration limits make it reproducible") {
  const Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  SimplifyForUnfoldingOptions o = by_iterations(200);
  o.seed = 7;
  o.max_rounds = 3;
  const SimplifyForUnfoldingResult a = simplify_for_unfolding(disk, o), b = simplify_for_unfolding(disk, o);
  CHECK_FALSE(a.clock_stopped);
  CHECK(a.rounds == b.rounds);
  CHECK(a.mesh.faces == b.mesh.faces);
  CHECK(a.mesh.positions == b.mesh.positions);
  CHECK(a.net.parent == b.net.parent);
  REQUIRE(a.net.corners.size() == b.net.corners.size());
  for (size_t f = 0; f < a.net.corners.size(); ++f)
    for (int k = 0; k < 3; ++k) CHECK(a.net.corners[f][k] == b.net.corners[f][k]);
}

TEST_CASE("simplify for unfolding: the wall-clock safety limit, when it stops the route, is reported") {
  const Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  SimplifyForUnfoldingOptions o = by_iterations(200);
  o.time_limit = 1e-9;  // over before the first Tabu iteration
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(disk, o);
  CHECK(r.clock_stopped);
  CHECK_FALSE(r.found);
  CHECK(r.rounds == 0);
  CHECK(r.note.find("wall-clock safety limit") != std::string::npos);
  // Within its budgets the limit is never reached.
  CHECK_FALSE(simplify_for_unfolding(disk, by_iterations(200)).clock_stopped);
}

TEST_CASE("simplify for unfolding: under a tight distance limit it ends without a net, with the fewest-overlap state") {
  const Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  SimplifyForUnfoldingOptions o = by_iterations(150);
  o.max_hausdorff = 1e-6;  // no edge is that short, and no move of that size undoes an overlap
  o.max_rounds = 2;
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(disk, o);
  CHECK_FALSE(r.found);
  CHECK(r.overlaps > 0);
  CHECK(r.net.overlaps == r.overlaps);
  CHECK(r.hausdorff <= 1e-6);
  CHECK(r.mesh.num_faces() == disk.num_faces());  // no collapse
  CHECK_FALSE(r.note.empty());
  MESSAGE(r.note);
}

TEST_CASE("simplify for unfolding: the face floor stops it") {
  const Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  SimplifyForUnfoldingOptions o = by_iterations(100);
  o.min_faces = disk.num_faces() - 4;  // two collapses at most
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(disk, o);
  CHECK(r.faces_after >= o.min_faces);
  CHECK_FALSE(r.found);  // one round of two collapses and small moves does not untangle it
  CHECK(r.rounds == 1);
  CHECK(r.note.find("face floor") != std::string::npos);
}

TEST_CASE("collapse_short_edges: shortest edges first, the face floor kept, the border where it was") {
  const Mesh disk = make_ruffled_disk(6, 8, 0.0, 1);  // flat, its border turns by 45° at every vertex
  std::vector<int> all(disk.num_faces());
  for (int f = 0; f < disk.num_faces(); ++f) all[f] = f;
  const CollapseResult c = collapse_short_edges(disk, all, 1000, disk.num_faces() - 10, 1e9);
  CHECK(c.collapsed > 0);
  CHECK(c.mesh.num_faces() >= disk.num_faces() - 10);
  CHECK(c.mesh.num_faces() == static_cast<int>(c.old_face.size()));
  // Every surviving face keeps its input id and faces the same way (flat disk: +z).
  for (int f = 0; f < c.mesh.num_faces(); ++f) {
    CHECK(c.mesh.face_id[f] == disk.face_id[c.old_face[f]]);
    CHECK(face_area_vector(c.mesh.positions, c.mesh.faces[f]).z() > 0.0);
  }
  // The disk's area is unchanged: a border vertex only goes along a border turning by less than 30° (none here).
  double before = 0, after = 0;
  for (const Triangle& t : disk.faces) before += face_area(disk.positions, t);
  for (const Triangle& t : c.mesh.faces) after += face_area(c.mesh.positions, t);
  CHECK(after == doctest::Approx(before).epsilon(1e-12));
  const std::vector<bool> border = boundary_vertices(c.mesh.num_vertices(), c.mesh.faces);
  CHECK(std::count(border.begin(), border.end(), true) == 8);
}

TEST_CASE("collapse_short_edges: the corner UVs go with the faces, the kept vertex's UV where one was removed, seams kept") {
  Mesh disk = make_ruffled_disk(6, 8, 0.0, 1);
  give_seamed_uvs(disk);
  std::vector<int> all(disk.num_faces());
  for (int f = 0; f < disk.num_faces(); ++f) all[f] = f;
  const CollapseResult c = collapse_short_edges(disk, all, 1000, 20, 1e9);
  REQUIRE(c.collapsed > 0);
  REQUIRE(c.mesh.corner_uv.size() == c.mesh.faces.size());
  // A collapse keeps the kept vertex where it was: every corner's UV is its position's on its input face's side.
  for (int f = 0; f < c.mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      CHECK(c.mesh.corner_uv[f][k] == planar_uv(c.mesh.positions[c.mesh.faces[f][k]], left_side(disk, c.old_face[f])));
  // The seam's vertices (x = 0: the centre and 2 per ring) all stay.
  CHECK(seam_vertices(disk) == 13);
  CHECK(seam_vertices(c.mesh) == 13);
}

TEST_CASE("simplify for unfolding: a textured disk stays textured, every vertex with its UV") {
  Mesh disk = make_ruffled_disk(8, 24, 0.2, 4);
  give_seamed_uvs(disk);
  SimplifyForUnfoldingOptions o = by_iterations(200);
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(disk, o);
  REQUIRE(r.found);
  REQUIRE(r.approximated);
  REQUIRE(r.mesh.corner_uv.size() == r.mesh.faces.size());
  CHECK(r.faces_after < r.faces_before);  // edges were collapsed
  CHECK(seam_vertices(r.mesh) == seam_vertices(disk));
  // Every corner's UV is one its vertex had in the input, on the same side of the seam as its input face: the UV
  // names the input vertex, and the vertex moved from there by at most the rounds' moves.
  const double moved_at_most = r.rounds * 0.5 * o.max_hausdorff * bounding_box(disk.positions).diagonal();
  double farthest = 0.0;
  for (int f = 0; f < r.mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2f& uv = r.mesh.corner_uv[f][k];
      const bool left = uv.x() > 5.0f;
      const Vec3 was(uv.x() - (left ? 10.0 : 0.0), uv.y(), 0.0);
      const Vec3& now = r.mesh.positions[r.mesh.faces[f][k]];
      farthest = std::max(farthest, Vec3(now.x() - was.x(), now.y() - was.y(), 0.0).norm());
    }
  MESSAGE("farthest move in the plane " << farthest << " of at most " << moved_at_most);
  CHECK(farthest <= moved_at_most + 1e-5);  // UVs are floats
  CHECK(farthest > 0.0);  // vertices did move, and kept their UVs
  check_is_net_of(r.mesh, r.net);
}

TEST_CASE("carried_tree: the old hinges that survive are kept, the result is a spanning tree") {
  const Mesh sphere = make_icosphere(1);
  const Topology topo = build_topology(sphere.num_vertices(), sphere.faces);
  const TabuResult r = tabu_by_iterations(sphere, 1000);
  std::vector<int> same(sphere.num_faces());
  for (int f = 0; f < sphere.num_faces(); ++f) same[f] = f;
  CHECK(carried_tree(topo, same, r.net.parent) == r.net.parent);

  std::vector<int> all(sphere.num_faces());
  for (int f = 0; f < sphere.num_faces(); ++f) all[f] = f;
  const CollapseResult c = collapse_short_edges(sphere, all, 3, 10, 1e9);
  REQUIRE(c.collapsed == 3);
  const Topology t2 = build_topology(c.mesh.num_vertices(), c.mesh.faces);
  const std::vector<int> parent = carried_tree(t2, c.old_face, r.net.parent);
  int roots = 0;
  for (int f = 0; f < c.mesh.num_faces(); ++f) {
    if (parent[f] < 0) {
      ++roots;
      continue;
    }
    bool adjacent = false;
    for (int k = 0; k < 3; ++k) adjacent = adjacent || t2.neighbor[f][k] == parent[f];
    CHECK(adjacent);
  }
  CHECK(roots == 1);
  // make_net accepts it as a tree of the edited mesh (every face reached once).
  TabuOptions o = fast_tabu_options();
  o.time_limit = 0;
  o.max_iterations = 100;
  o.start_parent = parent;
  CHECK(tabu_unfold(c.mesh, t2, o).net.pieces.size() == 1);
}

TEST_CASE("cone_saddles: fewer saddles, the border and the far vertices in place, moves bounded") {
  // A ruffled disk: most of its interior vertices are saddles (angle sums above 2π).
  Mesh disk = make_ruffled_disk(4, 16, 0.5, 3);
  const Topology topo = build_topology(disk.num_vertices(), disk.faces);
  const std::vector<bool> border = boundary_vertices(disk.num_vertices(), disk.faces);
  auto saddles = [&](const Mesh& m) {
    const Eigen::VectorXd deficit = angle_deficits(m.positions, m.faces);
    int n = 0;
    for (int v = 0; v < m.num_vertices(); ++v) n += !border[v] && deficit[v] < 0.0;
    return n;
  };
  const int saddles_before = saddles(disk);
  const std::vector<Vec3> positions = disk.positions;
  const double mean_edge = mean_edge_length(disk);
  // Only the faces of the outer ring are given: the centre's vertices are not theirs.
  std::vector<int> outer;
  for (int f = disk.num_faces() - 32; f < disk.num_faces(); ++f) outer.push_back(f);
  const int moved = cone_saddles(disk, topo, outer, 0.3, 1e9);
  CHECK(moved > 0);
  CHECK(saddles(disk) < saddles_before);
  int changed = 0;
  for (int v = 0; v < disk.num_vertices(); ++v) {
    const double d = (disk.positions[v] - positions[v]).norm();
    changed += d > 0.0;
    if (border[v] || v < 1 + 2 * 16) CHECK(d == 0.0);  // the border, and the centre and rings 1-2
    CHECK(d <= 0.3 * 2.0 * mean_edge);
  }
  CHECK(changed == moved);
}

TEST_CASE("simplify_split_outcome: an overlapping unfold becomes the simplified shape's net, reported as approximated") {
  Mesh mesh = make_ruffled_disk(8, 24, 0.2, 4);
  const Mesh input = mesh;
  const int faces = mesh.num_faces();
  UnfoldOutcome outcome;
  TabuResult tabu = tabu_by_iterations(mesh, 200);
  REQUIRE(tabu.overlaps > 0);
  outcome.net = std::move(tabu.net);
  REQUIRE(simplify_split_outcome(mesh, outcome, by_iterations(200)).replaced);
  CHECK(mesh.num_faces() < faces);
  CHECK(outcome.overlap_free);
  CHECK(outcome.approximated);
  CHECK(outcome.flow == "simplify");
  CHECK(outcome.hausdorff > 0.0);
  // Over the simplified shape's diagonal: times that, the distance in model units the hausdorff module measures.
  HausdorffOptions samples;
  samples.samples = 1000;
  CHECK(outcome.hausdorff * bounding_box(mesh.positions).diagonal() ==
        doctest::Approx(hausdorff_distance(input.positions, input.faces, mesh.positions, mesh.faces, samples)));
  CHECK(outcome.net.approximation.hausdorff == outcome.hausdorff);
  CHECK(outcome.step >= 1);
  CHECK(outcome.step <= outcome.steps);
  CHECK(outcome.pieces.empty());
  check_is_net_of(mesh, outcome.net);

  // A one-piece overlap-free unfold is left as it is.
  Mesh sphere = make_icosphere(1);
  UnfoldOutcome exact;
  exact.net = tabu_by_iterations(sphere, 1000).net;
  REQUIRE(exact.net.overlaps == 0);
  CHECK_FALSE(simplify_split_outcome(sphere, exact, by_iterations(200)).replaced);
  CHECK(sphere.num_faces() == 80);

  // An unfold that failed where the route's own Tabu run succeeds on the shape as it is: that exact net is taken.
  const std::vector<Vec3> positions = sphere.positions;
  UnfoldOutcome failed;
  failed.net = exact.net;
  failed.net.overlaps = 1;  // as if the main job's Tabu had run out of budget
  const SplitSimplification s = simplify_split_outcome(sphere, failed, by_iterations(3000));
  CHECK(s.replaced);
  CHECK(s.clock_warning.empty());
  CHECK(failed.overlap_free);
  CHECK_FALSE(failed.approximated);
  CHECK(failed.net.overlaps == 0);
  CHECK(failed.net.pieces.size() == 1);
  CHECK(sphere.positions == positions);
  check_is_net_of(sphere, failed.net);
}
