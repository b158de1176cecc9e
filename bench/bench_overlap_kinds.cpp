// What kind of overlaps Tabu is left with (not a timed test): the CLI's Tabu on a torus of about --faces faces,
// stopped after each of the given iteration counts; the overlapping pairs of its net are split into pairs whose
// faces share a 3D vertex (local: two copies of that vertex lie close in the net) and the rest, and the local
// ones into pairs in the same arc of the vertex's fan (faces joined by hinges around the vertex: that arc's
// angles add up to more than 2π) and pairs in different arcs.
//   bench_overlap_kinds [--faces N] [--seed S] ITERATIONS...
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mesh/generators.h"
#include "mesh/topology.h"
#include "unfold/overlap_index.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

int shared_vertex(const Mesh& mesh, int f, int g) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (mesh.faces[f][a] == mesh.faces[g][b]) return mesh.faces[f][a];
  return -1;
}

// Faces around vertex v reachable from f through hinges whose edge has v as an end.
std::vector<int> arc_of(const Mesh& mesh, const Topology& topo, const Net& net, int v, int f) {
  std::vector<int> arc{f};
  for (size_t h = 0; h < arc.size(); ++h) {
    const int x = arc[h];
    for (int k = 0; k < 3; ++k) {
      const int y = topo.neighbor[x][k];
      if (y < 0 || (net.parent[x] != y && net.parent[y] != x)) continue;
      if (mesh.faces[x][k] != v && mesh.faces[x][(k + 1) % 3] != v) continue;
      bool seen = false;
      for (int z : arc) seen |= z == y;
      if (!seen) arc.push_back(y);
    }
  }
  return arc;
}

}  // namespace

int main(int argc, char** argv) {
  int faces = 20000;
  std::uint64_t seed = 1;
  std::vector<long> budgets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--faces" && i + 1 < argc) faces = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else budgets.push_back(std::atol(argv[i]));
  }
  if (budgets.empty()) budgets = {1, 5000, 20000};
  const int nu = std::max(6, static_cast<int>(std::sqrt(faces / 2.0 * 3.0)));  // as bench_unfold's torus
  const int nv = std::max(3, faces / 2 / nu);
  const Mesh mesh = make_torus(2.0, 0.7, nu, nv);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::printf("| torus faces | iterations | overlapping pairs | share a 3D vertex | same arc | different arcs |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (long budget : budgets) {
    TabuOptions o = fast_tabu_options();
    o.seed = seed;
    o.time_limit = 0;
    o.stall_factor = 0;
    o.max_iterations = budget;
    const TabuResult r = tabu_unfold(mesh, topo, o);
    std::vector<int> piece(mesh.num_faces(), 0), all(mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) all[f] = f;
    const std::vector<Corners2> corners(r.net.corners.begin(), r.net.corners.end());
    const OverlapIndex index(all, corners, piece, mean_edge_length(mesh));
    int pairs = 0, local = 0, same_arc = 0;
    for (int f : index.overlapping_faces())
      for (int g : index.partners(f)) {
        if (g < f) continue;
        ++pairs;
        const int v = shared_vertex(mesh, f, g);
        if (v < 0) continue;
        ++local;
        for (int x : arc_of(mesh, topo, r.net, v, f)) same_arc += x == g;
      }
    std::printf("| %d | %ld | %d | %d | %d | %d |\n", mesh.num_faces(), r.iterations, pairs, local, same_arc,
                local - same_arc);
  }
  return 0;
}
