// `flowfold decimate IN --faces N -o OUT.obj`: a lower resolution of a model with the same topology.
#include <iostream>

#include "cli/command.h"
#include "cli/output_path.h"
#include "core/error.h"
#include "core/output_paths.h"
#include "mesh/decimate.h"
#include "mesh/obj_writer.h"
#include "mesh/validate.h"

namespace flowfold::cli {

namespace {

struct DecimateArgs {
  std::string in, out;
  int faces = 1000;
  double weld_tolerance = LoadOptions{}.weld_tolerance;
};

std::function<int()> setup_decimate(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<DecimateArgs>();
  CLI::App* cmd = app.add_subcommand("decimate", "Reduce a model to about N faces, keeping it manifold and its genus");
  cmd->add_option("model", args->in, "Input model (glTF/GLB, OBJ, STL, PLY, OFF)")->required();
  cmd->add_option("--faces", args->faces, "Target face count (the result is within 1%)")->required();
  cmd->add_option("-o,--out", args->out, "Output OBJ file")->required();
  cmd->add_option("--weld-tolerance", args->weld_tolerance, "Weld corners closer than this (relative to the bbox diagonal)");
  return [args, &global] {
    if (args->faces < 4) throw UsageError("--faces must be at least 4");
    check_outputs({args->in}, {{"-o", args->out}});
    check_output_path(args->out);
    LoadOptions load;
    load.weld_tolerance = args->weld_tolerance;
    load.limits = global.limits;
    const Mesh mesh = load_valid_mesh(args->in, load);
    // docs/cli.md promises a result within 1% of N, so a model already below N is refused, not copied.
    if (mesh.num_faces() < args->faces)
      throw UsageError(args->in + " has " + std::to_string(mesh.num_faces()) + " faces, already fewer than --faces " +
                       std::to_string(args->faces) + ": nothing to decimate");
    const Mesh reduced = decimate_mesh(mesh, {args->faces});
    write_obj(args->out, reduced, "decimated by flowfold from " + args->in);
    if (!global.quiet)
      std::cerr << "flowfold: " << args->in << ": " << mesh.num_faces() << " -> " << reduced.num_faces() << " faces, wrote "
                << args->out << "\n";
    return 0;
  };
}

Registrar registrar("decimate", setup_decimate);

}  // namespace

}  // namespace flowfold::cli
