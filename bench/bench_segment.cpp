// Segmentation into few compact pieces (issue 20 item 2) against the greedy split, on a real or generated model
// (a program, not a timed test).
//   bench_segment MODEL [--tabu S] [--tabu-iterations N] [--ml off|sphere|any] [--tabu-only 1] [--segment S]
//                 [--region N] [--region-iterations I] [--merge-iterations I] [--small-iterations N] [--seed K]
//                 [--reseeds N] [--reseed-iterations I] [--write-obj PATH]
// Unfolds MODEL (read and repaired as the main job reads it, without the scan clean-up; or a generated mesh: hand,
// genus4, genus4x3, spiky; --write-obj saves it for the main job) with Tabu (S seconds, default 10, or N iterations and no clock: the same net every run; --ml: which
// pieces take the multilevel start, default fast_tabu_options()'s closed spheres), then cuts every
// piece Tabu left overlapping both ways, the old greedy split (segment_net) and segment_compact (default budget
// 30 s), and prints per way: pieces, pieces per 500 faces, area-weighted outline / sqrt(area), seconds, and what
// the independent net checker says.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "mesh/obj_writer.h"
#include "mesh/validate.h"
#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "unfold/compact_segment.h"
#include "unfold/hard_meshes.h"
#include "unfold/net_check.h"
#include "unfold/piece_compactness.h"
#include "unfold/segment.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

Mesh model(const std::string& name) {
  if (name == "hand") return make_hand(2);
  if (name == "genus4") return make_genus4_plate();
  if (name == "genus4x3") return make_genus4_plate(3);  // 9 252 faces: issue 20's 10 000-face genus-4 class
  if (name == "spiky") return make_spiky_sphere(4, 0.5, 1.5, 3);
  return load_valid_mesh(name);  // read and repaired as the main job reads it (no scan clean-up)
}

void report(const char* way, const Mesh& mesh, const Topology& topo, const Net& net, double seconds) {
  const Compactness c = piece_compactness(mesh, topo, net);
  NetCheckOptions o;
  o.count_overlaps = mesh.num_faces() <= 20000;  // brute force: O(n^2) box tests per piece
  const NetCheck check = check_net(mesh, topo, net, o);
  std::printf("  %-8s pieces %5zu  per 500 faces %6.2f  cut/sqrt(area) %7.1f  piece mean %6.2f  %7.2f s  check %s%s\n",
              way, net.pieces.size(), 500.0 * net.pieces.size() / mesh.num_faces(), c.cut_length / std::sqrt(c.area),
              c.weighted, seconds,
              check.ok ? "ok" : check.problems.front().c_str(), o.count_overlaps ? "" : " (overlaps not counted)");
  int small = 0, medium = 0, large = 0;  // pieces of at most 5 faces, at most 50, more
  for (const NetPiece& p : net.pieces) (p.faces.size() <= 5 ? small : p.faces.size() <= 50 ? medium : large) += 1;
  std::printf("           pieces of 1-5 faces %d, 6-50 faces %d, more %d\n", small, medium, large);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_segment MODEL [--tabu S] [--tabu-iterations N] [--ml off|sphere|any] [--tabu-only 1] "
                         "[--segment S] [--region N] [--region-iterations I] [--merge-iterations I] [--small-iterations N] [--seed K] "
                         "[--reseeds N] [--reseed-iterations I] [--write-obj PATH]\n");
    return 2;
  }
  double tabu_seconds = 10.0;
  CompactSegmentOptions options;
  long tabu_iterations = 0;             // --tabu-iterations N: Tabu stops after N iterations (no clock), the same net every run
  bool tabu_only = false;               // --tabu-only 1: no segmentation, Tabu's figures only
  std::string multilevel = "default";  // --ml off|sphere|any: which pieces take the multilevel start
  std::string obj_path;                 // --write-obj PATH: the mesh as read or generated, then exit
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--tabu")) tabu_seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--segment")) options.time_limit = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--region")) options.region_faces = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) options.tabu.seed = std::stoull(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--ml")) multilevel = argv[i + 1];
    else if (!std::strcmp(argv[i], "--small-iterations")) options.merge_small_iterations = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--tabu-iterations")) tabu_iterations = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--merge-iterations")) options.merge_iterations_per_face = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reseeds")) options.reseeds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--reseed-iterations")) options.reseed_iterations_per_face = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--write-obj")) obj_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--tabu-only")) tabu_only = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--region-iterations")) options.region_iterations_per_face = options.tight_iterations_per_face = std::atof(argv[i + 1]);
  }
  const Mesh whole = model(argv[1]);
  if (!obj_path.empty()) {
    write_obj(obj_path, whole, std::string("bench_segment ") + argv[1]);
    std::printf("%s: %d faces written to %s\n", argv[1], whole.num_faces(), obj_path.c_str());
    return 0;
  }
  const Topology whole_topo = build_topology(whole.num_vertices(), whole.faces);
  TabuOptions tabu = fast_tabu_options();
  tabu.seed = options.tabu.seed;
  tabu.time_limit = tabu_iterations > 0 ? 0.0 : tabu_seconds;
  tabu.max_iterations = tabu_iterations;
  if (multilevel == "off") tabu.multilevel_min_faces = 0;
  if (multilevel == "sphere") tabu.multilevel_any_topology = false;
  if (multilevel == "any") tabu.multilevel_any_topology = true;
  const double t0 = now();
  const TabuResult r = tabu_unfold(whole, whole_topo, tabu);
  std::printf("%s: %d faces, %zu pieces, Tabu %.1f s (%ld iterations, start %d overlaps%s), %d overlaps left\n",
              argv[1], whole.num_faces(), r.net.pieces.size(), now() - t0, r.iterations, r.initial_overlaps,
              r.multilevel ? ", multilevel" : "", r.overlaps);
  for (std::size_t k = 0; k < r.net.pieces.size(); ++k) {
    if (r.piece_overlaps[k] == 0) continue;
    const SubMesh sub = extract_faces(whole, r.net.pieces[k].faces);
    const Topology topo = build_topology(sub.mesh.num_vertices(), sub.mesh.faces);
    // The piece's own Tabu net, as the policy hands it on (parents and corners restricted to the piece).
    Net piece;
    piece.positions = sub.mesh.positions;
    std::vector<int> local(whole.num_faces(), -1);
    for (int i = 0; i < static_cast<int>(sub.face.size()); ++i) local[sub.face[i]] = i;
    NetPiece p;
    for (int f : sub.face) {
      piece.parent.push_back(r.net.parent[f] < 0 ? -1 : local[r.net.parent[f]]);
      piece.corners.push_back(r.net.corners[f]);
    }
    for (int f : r.net.pieces[k].faces) p.faces.push_back(local[f]);
    p.root = p.faces.front();
    piece.pieces.push_back(p);
    std::printf(" piece %zu: %d faces, %d overlaps\n", k + 1, sub.mesh.num_faces(), r.piece_overlaps[k]);
    if (tabu_only) continue;
    double t = now();
    const Net greedy = segment_net(sub.mesh, topo, piece);
    report("greedy", sub.mesh, topo, greedy, now() - t);
    t = now();
    const CompactSegmentResult c = segment_compact(sub.mesh, topo, piece, options);
    report("compact", sub.mesh, topo, c.net, now() - t);
    std::printf("           %d regions, %d halved, %d split greedily (%.1f s), %d merged (%d with other seeds) of %d tried (%.1f s)%s\n",
                c.regions, c.splits, c.greedy_regions, c.region_seconds, c.merges, c.reseeded_merges, c.merge_attempts, c.merge_seconds,
                c.fallback ? ", some regions without Tabu (out of time)" : "");
  }
  return 0;
}
