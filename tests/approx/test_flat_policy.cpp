// The main job's route with flat faces kept whole and seams polished: the nets it gives, on generated and real models.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "approx/policy.h"
#include "mesh/decimate.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/operators.h"
#include "mesh/validate.h"
#include "net_asserts.h"
#include "support/test_models.h"
#include "unfold/cut_figures.h"
#include "unfold/net_json.h"

using namespace flowfold;
using flowfold::test::by_iterations;
using flowfold::test::check_is_net_of_its_shape;

namespace {

struct Run {
  UnfoldOutcome outcome;
  CutFigures figures;
};

Run unfold_checked(const Mesh& mesh, const UnfoldPolicyOptions& options) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  Run r{unfold_mesh(mesh, topo, options), {}};
  REQUIRE(r.outcome.overlap_free);
  check_is_net_of_its_shape(mesh, topo, r.outcome.net);
  r.figures = cut_figures(mesh, topo, r.outcome.net);
  return r;
}

// The outer surface of a 4×3×2 block of voxels with one voxel notched out of a corner: a CAD-like solid of
// rectangles and L-shapes, each face made of several voxel squares.
Mesh make_notched_block() {
  std::vector<char> occ(4 * 3 * 2, 1);
  occ[(1 * 3 + 2) * 4 + 3] = 0;
  return make_voxel_surface(4, 3, 2, occ);
}

}  // namespace

TEST_CASE("flat policy: the cube comes out as six whole squares with 7 glued edges, whatever the seed") {
  const Mesh cube = make_cube(2.0);
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Run r = unfold_checked(cube, by_iterations(seed, 20000));
    CHECK(r.figures.flat_faces == 6);
    CHECK(r.figures.glued_edges == 7);
    CHECK(r.figures.flat_cuts == 0);
    CHECK(r.outcome.flat_faces_cut == 0);
  }
}

TEST_CASE("flat policy: the genus-2 slab has no net with its holed top and bottom whole, and the run says so") {
  // Each hole has four 1×1 walls, but only one fits into the top's 1×1 hole and one into the bottom's: the others
  // cannot lie anywhere, since the holed faces surround their holes. So some flat face must be cut.
  const Mesh slab = make_double_torus();
  const Run r = unfold_checked(slab, by_iterations(1, 20000));
  CHECK(r.outcome.flat_faces_cut == 1);
  CHECK(r.figures.flat_cuts > 0);
  bool said = false;
  for (const std::string& note : r.outcome.notes) said |= note.find("flat faces") != std::string::npos;
  CHECK(said);
}

namespace {

// A 5×5×2 block of voxels with a 3×3×1 pocket in its top: the pocket's floor hangs off one of its walls and
// lands, unfolded, a wall's depth past the opening, on the top itself, so the top (a square annulus) cannot stay
// whole.
Mesh make_pocketed_block() {
  std::vector<char> occ(5 * 5 * 2, 1);
  for (int y = 1; y <= 3; ++y)
    for (int x = 1; x <= 3; ++x) occ[(1 * 5 + y) * 5 + x] = 0;
  return make_voxel_surface(5, 5, 2, occ);
}

// The seam edges the run's note says the cut across may open ("... (N edges may be cut)"), or -1.
int edges_may_be_cut(const std::vector<std::string>& notes) {
  for (const std::string& note : notes) {
    const auto at = note.find(" edges may be cut)");
    if (at == std::string::npos) continue;
    const auto open = note.rfind('(', at);
    if (open != std::string::npos) return std::stoi(note.substr(open + 1, at - open - 1));
  }
  return -1;
}

}  // namespace

TEST_CASE("flat policy: a flat face that cannot stay whole is cut once across, not freed") {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("pocketed block", make_pocketed_block());
  meshes.emplace_back("genus-2 slab", make_double_torus());
  for (const auto& [name, mesh] : meshes) {
    CAPTURE(name);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      CAPTURE(seed);
      const Run r = unfold_checked(mesh, by_iterations(seed, 20000));
      REQUIRE(r.outcome.flat_faces_cut == 1);
      CHECK(r.figures.flat_cuts > 0);
      // Cut across: every flat cut is one of the seam's edges, not anywhere in the freed faces.
      const int seam = edges_may_be_cut(r.outcome.notes);
      CHECK(seam > 0);
      CHECK(r.figures.flat_cuts <= seam);
      // Against every triangle free (the same budget, no polishing): fewer cuts across flat faces.
      UnfoldPolicyOptions free = by_iterations(seed, 20000);
      free.keep_flat_faces = false;
      free.polish_seams = false;
      const Run all_free = unfold_checked(mesh, free);
      MESSAGE(name << " seed " << seed << ": flat cuts " << r.figures.flat_cuts << " cut across (seam of " << seam
                   << " edges), " << all_free.figures.flat_cuts << " with every triangle free");
      CHECK(r.figures.flat_cuts < all_free.figures.flat_cuts);
      // Reproducible.
      const Run again = unfold_checked(mesh, by_iterations(seed, 20000));
      CHECK(net_to_json(mesh, again.outcome.net) == net_to_json(mesh, r.outcome.net));
    }
  }
}

TEST_CASE("flat policy: seam polishing keeps nets overlap-free, never raises the cut cost, and repeats itself") {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("notched block", make_notched_block());
  meshes.emplace_back("icosphere", make_icosphere(2));
  meshes.emplace_back("torus", make_torus(2.0, 0.7, 16, 8));
  for (const auto& [name, mesh] : meshes) {
    CAPTURE(name);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Run polished = unfold_checked(mesh, by_iterations(seed, 50000));
      CHECK(polished.outcome.polish.cost_after <= polished.outcome.polish.cost_before);
      CHECK(polished.figures.flat_cuts == 0);
      const Run again = unfold_checked(mesh, by_iterations(seed, 50000));
      CHECK(net_to_json(mesh, again.outcome.net) == net_to_json(mesh, polished.outcome.net));
    }
  }
}

TEST_CASE("flat policy: OpenSCAD and assimp models keep their flat faces whole, seams polished on real models") {
  int tried = 0;
  double before = 0, after = 0;
  // (model, whether a net keeping every flat face whole is known to exist)
  const std::vector<std::pair<std::string, bool>> models = {
      {"openscad-testing-data/root/usr/share/openscad/testdata/scad/3D/features/import.stl", true},
      {"openscad-testing-data/root/usr/share/openscad/testdata/manual/issue214/cube2.stl", true},
      {"openscad-testing-data/root/usr/share/openscad/testdata/scad/bugs/issue1580-zero-area-triangle.stl", true},
      {"assimp-testmodels/root/usr/share/assimp/models/OBJ/box.obj", true},
      // A building's walls with openings whose reveals cannot fold out of them: some flat faces must be cut.
      {"assimp-testmodels/root/usr/share/assimp/models/OBJ/regr01.obj", false}};
  for (const auto& [rel, whole] : models) {
    const std::string path = test::fetched_model(rel);
    if (path.empty()) continue;
    CAPTURE(rel);
    const Mesh mesh = load_valid_mesh(path);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Run r = unfold_checked(mesh, by_iterations(seed, 50000));
      MESSAGE(rel << " seed " << seed << ": lengths within " << r.outcome.net.flat_length_error << " relative");
      CHECK(r.outcome.net.flat_length_error <= 1e-2);
      if (whole) CHECK(r.figures.flat_cuts == 0);
      // Flat faces are cut only in pieces the run names.
      if (r.figures.flat_cuts > 0) CHECK(r.outcome.flat_faces_cut > 0);
      CHECK(r.outcome.polish.cost_after <= r.outcome.polish.cost_before);
      before += r.outcome.polish.cost_before;
      after += r.outcome.polish.cost_after;
    }
    ++tried;
  }
  if (tried == 0) {
    MESSAGE("FLOWFOLD_TEST_MODELS not set: real models skipped");
    return;
  }
  CHECK(after < before);  // over the real models together, polishing found cheaper seams
}

TEST_CASE("flat policy: polishing moves cuts off edges too short for a glue tab (openscad's pcbvicebar, 1-2 mm chamfers)") {
  const std::string path = test::fetched_model("openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-pcbvicebar.stl");
  if (path.empty()) return;
  // As the main job cuts it at its defaults: decimated to 82 faces, sharp edges kept.
  DecimateOptions decimate;
  decimate.target_faces = 82;
  decimate.keep_features = true;
  decimate.best_effort = true;
  decimate.max_aspect = 15;
  const Mesh mesh = decimate_mesh(load_valid_mesh(path), decimate);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const std::vector<Vec3> normal = face_normals(mesh.positions, mesh.faces);
  const double too_short = SeamPolishOptions{}.short_cut_length * mean_edge_length(mesh);
  // Cut edges (not hinges, not closed inside a flat face) shorter than a tab needs.
  auto short_cuts = [&](const Run& r) {
    int n = 0;
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int g = topo.neighbor[f][k];
        if (g < f || r.outcome.net.parent[f] == g || r.outcome.net.parent[g] == f) continue;
        if (normal[f].dot(normal[g]) > 1 - 1e-9) continue;  // closed inside a flat face
        n += (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm() < too_short;
      }
    return n;
  };
  UnfoldPolicyOptions charged = by_iterations(1, 50000), free = charged;
  free.short_cut_cost = 0;
  const Run with = unfold_checked(mesh, charged), without = unfold_checked(mesh, free);
  CHECK(with.outcome.polish.cost_after <= with.outcome.polish.cost_before);
  CAPTURE(short_cuts(without));
  CHECK(with.outcome.polish.swaps > 0);
  CHECK(short_cuts(with) * 4 <= short_cuts(without) * 3);  // 20 against 32 when measured
}
