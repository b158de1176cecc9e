// The simplification route (approx/simplify_for_unfolding.h, Bhargava et al. 2024) on a real model (a program, not
// a timed test).
//   bench_simplify MODEL [--component K] [--save-input OBJ] [--save-shape OBJ] [--time S] [--max-hausdorff H]
//                  [--seed K] [--height MM] [--first-per-face X] [--round-per-face X] [--rounds N] [--verbose 1]
// Reads MODEL as the main job does (load_valid_mesh, no decimation), with --component its K-th largest connected
// component alone (0: the largest; --save-input writes what is unfolded as OBJ, for the main job), runs the route
// (its Tabu budgets per face; S: the wall-clock safety limit, default 600 s; --verbose prints every round),
// checks the net with the independent checker and prints faces before -> after, pieces, the relative Hausdorff
// distance, the same in mm with the model printed MM tall (its Y extent; default 150), rounds and seconds.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "approx/simplify_for_unfolding.h"
#include <algorithm>
#include <numeric>

#include "mesh/obj_writer.h"
#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/net_check.h"

using namespace flowfold;

namespace {

// The k-th largest connected component of `mesh` (ties: the one with the smaller first face).
Mesh component(const Mesh& mesh, int k) {
  std::vector<int> of;
  const int n = face_components(build_topology(mesh.num_vertices(), mesh.faces), of);
  std::vector<std::vector<int>> faces(n);
  for (int f = 0; f < mesh.num_faces(); ++f) faces[of[f]].push_back(f);
  std::stable_sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return extract_faces(mesh, faces.at(k)).mesh;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_simplify MODEL [--time S] [--max-hausdorff H] [--seed K] [--height MM]\n");
    return 2;
  }
  SimplifyForUnfoldingOptions options;
  double height_mm = 150.0;
  int component_index = -1;
  std::string save_input, save_shape;
  for (int i = 2; i + 1 < argc; i += 2) {
    const double value = std::atof(argv[i + 1]);
    if (!std::strcmp(argv[i], "--time")) options.time_limit = value;
    else if (!std::strcmp(argv[i], "--max-hausdorff")) options.max_hausdorff = value;
    else if (!std::strcmp(argv[i], "--seed")) options.seed = static_cast<std::uint64_t>(value);
    else if (!std::strcmp(argv[i], "--height")) height_mm = value;
    else if (!std::strcmp(argv[i], "--component")) component_index = static_cast<int>(value);
    else if (!std::strcmp(argv[i], "--save-input")) save_input = argv[i + 1];
    else if (!std::strcmp(argv[i], "--save-shape")) save_shape = argv[i + 1];
    else if (!std::strcmp(argv[i], "--first-per-face")) options.first_iterations_per_face = value;
    else if (!std::strcmp(argv[i], "--round-per-face")) options.round_iterations_per_face = value;
    else if (!std::strcmp(argv[i], "--rounds")) options.max_rounds = static_cast<int>(value);
    else if (!std::strcmp(argv[i], "--verbose") && value > 0)
      options.progress = [](const std::string&, double, const std::string& detail) {
        std::fprintf(stderr, "  %s\n", detail.c_str());
      };
  }
  Mesh mesh = load_valid_mesh(argv[1]);
  if (component_index >= 0) mesh = component(mesh, component_index);
  if (!save_input.empty()) write_obj(save_input, mesh);
  const SimplifyForUnfoldingResult r = simplify_for_unfolding(mesh, options);
  if (!save_shape.empty()) write_obj(save_shape, r.mesh);
  const Topology topo = build_topology(r.mesh.num_vertices(), r.mesh.faces);
  const NetCheck check = check_net(r.mesh, topo, r.net);
  const BoundingBox box = bounding_box(mesh.positions);
  const double mm_per_unit = height_mm / (box.max.y() - box.min.y());
  std::printf("%s: faces %d -> %d, found %d, pieces %zu, overlaps %d, hausdorff %.4f %% of the diagonal (%.2f mm at %.0f mm "
              "tall), rounds %d, %ld iterations, %.2f s, clock stopped %d, check %s%s%s\n",
              argv[1], r.faces_before, r.faces_after, r.found ? 1 : 0, r.net.pieces.size(), r.overlaps,
              100.0 * r.hausdorff, r.hausdorff * box.diagonal() * mm_per_unit, height_mm, r.rounds, r.iterations,
              r.seconds, r.clock_stopped ? 1 : 0, check.ok ? "ok" : check.problems.front().c_str(), r.note.empty() ? "" : "; ", r.note.c_str());
  return r.found && check.ok ? 0 : 1;
}
