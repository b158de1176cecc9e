// The approximation pipeline per flow on hard generated meshes (a program, not a test): whether a net was
// found, the step unfolded, and the relative Hausdorff distance of the unfolded shape to the input. Tabu runs
// on iteration budgets only, so the figures are reproducible; compare two builds with the same arguments.
// Usage: bench_approx_flows [--iterations N] [--flow NAME] [--save DIR]  (--save writes the meshes as OBJ)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "approx/approximate.h"
#include "core/error.h"
#include "mesh/generators.h"
#include "mesh/generators_shapes.h"
#include "mesh/obj_writer.h"
#include "mesh/topology.h"
#include "unfold/hard_meshes.h"

using namespace flowfold;

int main(int argc, char** argv) {
  long iterations = 3000;
  std::string only, save;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--iterations") && i + 1 < argc) iterations = std::atol(argv[++i]);
    if (!std::strcmp(argv[i], "--flow") && i + 1 < argc) only = argv[++i];
    if (!std::strcmp(argv[i], "--save") && i + 1 < argc) save = argv[++i];
  }
  const std::vector<std::pair<std::string, Mesh>> meshes{
      {"spiked_tetrahedron", make_spiked_tetrahedron(2.0)},
      {"spiky_sphere", make_spiky_sphere(2, 0.5, 2.0, 7)},
      {"bumpy_sphere", make_bumpy_sphere(2, 0.3, 3.0)},
      {"capsule_cactus", make_capsule_cactus(6)},
  };
  if (!save.empty()) {
    for (const auto& [name, mesh] : meshes) write_obj(save + "/" + name + ".obj", mesh);
    write_obj(save + "/cactus_1280.obj", make_capsule_cactus(8));
    write_obj(save + "/cactus_5120.obj", make_capsule_cactus(16));
    write_obj(save + "/blob_4000.obj", make_bumpy_blob(4000));
    write_obj(save + "/blob_20000.obj", make_bumpy_blob(20000));
    return 0;
  }
  std::printf("%-20s %-5s %6s %6s %6s %10s %s\n", "mesh", "flow", "found", "step", "steps", "hausdorff", "stop");
  for (const auto& [name, mesh] : meshes) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    for (FlowKind kind : all_flows()) {
      if (!only.empty() && only != flow_name(kind)) continue;
      ApproximateOptions options;
      options.flow = kind;
      options.time_limit = 0;
      options.step_max_iterations = iterations;
      try {
        const ApproximateResult r = unfold_by_approximation(mesh, topo, options);
        std::printf("%-20s %-5s %6d %6d %6d %10.5f %s\n", name.c_str(), flow_name(kind), r.found ? 1 : 0, r.step,
                    r.steps, r.found ? r.hausdorff : -1.0, r.stop.c_str());
      } catch (const Error& e) {
        std::printf("%-20s %-5s refused: %s\n", name.c_str(), flow_name(kind), e.what());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
