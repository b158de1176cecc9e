// `flowfold unfold MODEL [-o OUT.pdf|.svg|.png] [--net-json NET.json] [--approx-mesh OUT.obj] [options]`, also the
// main job `flowfold MODEL -o OUT.pdf`: unfold a model by the chosen route (docs/cli.md, "unfold") and write the
// net, the approximated shape and the cutting sheets.
// Exit 0 when every piece is overlap-free, 5 (kExitIncomplete) when overlaps are left (outputs still written) or
// an explicitly chosen flow found no net (nothing written).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/layout_options.h"
#include "cli/unfold_options.h"
#include "core/error.h"
#include "mesh/obj_writer.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/net_json.h"
#include "core/output_paths.h"

namespace flowfold::cli {

namespace {

struct UnfoldArgs {
  std::string path;
  std::string out;
  std::string net_json;
  std::string approx_mesh;
  double weld_tolerance = LoadOptions{}.weld_tolerance;
  UnfoldCliOptions unfold;
  LayoutCliOptions layout;
};

// A progress line on a terminal, only once the run has taken more than a second; cleared at the end.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), t0_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { clear(); }
  ProgressCallback callback() {
    if (!enabled_) return {};
    return [this](const std::string& stage, double fraction, const std::string& detail) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
      if (s < 1.0) return;
      shown_ = true;
      if (fraction >= 0)
        std::fprintf(stderr, "\r\033[K%s: %s, %.0f%%, %.1f s", stage.c_str(), detail.c_str(),
                     100.0 * std::min(fraction, 1.0), s);
      else
        std::fprintf(stderr, "\r\033[K%s: %s, %.1f s", stage.c_str(), detail.c_str(), s);
      std::fflush(stderr);
    };
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point t0_;
};

// How Tabu's pieces were finished, e.g. "40 by Tabu, 3 by ccf2 (1 approximated), 2 segmented into 7": Tabu
// first, then the other routes in order of first use, so the line is the same for the same run.
std::string piece_tally(const std::vector<PieceOutcome>& pieces) {
  struct Count {
    std::string route;
    int pieces = 0, approximated = 0, segments = 0;
  };
  std::vector<Count> counts = {{"tabu"}};
  int overlapping = 0;
  for (const PieceOutcome& p : pieces) {
    if (!p.overlap_free) {
      ++overlapping;
      continue;
    }
    auto it = std::find_if(counts.begin(), counts.end(), [&](const Count& c) { return c.route == p.route; });
    if (it == counts.end()) it = counts.insert(counts.end(), Count{p.route});
    ++it->pieces;
    it->approximated += p.approximated;
    it->segments += p.segments;
  }
  std::string out;
  for (const Count& c : counts) {
    if (c.pieces == 0) continue;  // Tabu when it finished none
    if (!out.empty()) out += ", ";
    out += std::to_string(c.pieces);
    if (c.route == "segmentation") {
      out += " segmented";
      if (c.segments > 0) out += " into " + std::to_string(c.segments);
    } else {
      out += " by " + std::string(c.route == "tabu" ? "Tabu" : c.route);
      if (c.approximated > 0) out += " (" + std::to_string(c.approximated) + " approximated)";
    }
  }
  if (overlapping > 0) out += (out.empty() ? "" : ", ") + std::to_string(overlapping) + " left with overlaps";
  return out;
}

// The one line at the end of a run: pieces, how they were made, the worst distance, time.
void print_summary(const std::string& path, const Mesh& mesh, const UnfoldOutcome& r) {
  const size_t pieces = r.net.pieces.size();
  std::fprintf(stderr, "flowfold: %s: %d faces, %zu piece%s, %d overlap%s left, route %s", path.c_str(),
               mesh.num_faces(), pieces, pieces == 1 ? "" : "s", r.net.overlaps, r.net.overlaps == 1 ? "" : "s",
               r.net.method.c_str());
  if (r.approximated)
    std::fprintf(stderr, " (approximation: step %d of %d, Hausdorff %.4g of the diagonal)", r.step, r.steps,
                 r.hausdorff);
  const bool all_tabu = std::all_of(r.pieces.begin(), r.pieces.end(),
                                    [](const PieceOutcome& p) { return p.route == "tabu" && p.overlap_free; });
  if (r.pieces.size() > 1 || !all_tabu) {
    std::fprintf(stderr, "; Tabu's %zu piece%s: %s", r.pieces.size(), r.pieces.size() == 1 ? "" : "s",
                 piece_tally(r.pieces).c_str());
    double worst = -1.0;
    for (const PieceOutcome& p : r.pieces)
      if (p.approximated) worst = std::max(worst, p.hausdorff);
    if (worst >= 0.0 && r.pieces.size() > 1)
      std::fprintf(stderr, "; worst piece Hausdorff %.4g of its diagonal", worst);
  }
  std::fprintf(stderr, "; %ld iterations, %.2f s\n", r.iterations, r.seconds);
}

std::function<int()> setup_unfold(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<UnfoldArgs>();
  CLI::App* cmd = app.add_subcommand("unfold", "Unfold a model into a one-piece, overlap-free net and cutting sheets");
  cmd->add_option("MODEL", args->path, "Model file (glTF/GLB, OBJ, STL, PLY, OFF)")->required();
  cmd->add_option("-o,--out", args->out, "Cutting sheets: .pdf (all pages), .svg (one file per page), .png");
  cmd->add_option("--net-json", args->net_json, "Write the net as flowfold-net JSON to this file");
  cmd->add_option("--approx-mesh", args->approx_mesh, "Write the shape that was unfolded (the approximation) as OBJ");
  cmd->add_option("--weld-tolerance", args->weld_tolerance,
                  "Weld corners closer than this, relative to the bounding-box diagonal")
      ->capture_default_str();
  add_unfold_options(cmd, args->unfold);
  add_layout_options(cmd, args->layout);
  return [args, &global]() -> int {
    UnfoldPolicyOptions options = to_policy_options(args->unfold);
    LoadOptions load;
    load.weld_tolerance = args->weld_tolerance;
    check_outputs({args->path}, {{"-o", args->out}, {"--net-json", args->net_json}, {"--approx-mesh", args->approx_mesh}});
    const Mesh mesh = load_valid_mesh(args->path, load);
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);

    ProgressLine progress(!global.quiet && isatty(STDERR_FILENO));
    options.progress = progress.callback();
    const UnfoldOutcome result = unfold_mesh(mesh, topo, options);
    progress.clear();

    // What each route tried on each piece: with --verbose, or when there is no net (the notes say why).
    const bool no_net = result.net.parent.empty();
    if (!global.quiet && (global.verbose || no_net))
      for (const std::string& note : result.notes) std::fprintf(stderr, "flowfold: %s: %s\n", args->path.c_str(), note.c_str());
    if (no_net) {
      std::fprintf(stderr, "flowfold: %s: no net found by --method %s; nothing written\n", args->path.c_str(),
                   args->unfold.method.c_str());
      return kExitIncomplete;
    }
    if (!args->net_json.empty()) write_net_json(args->net_json, mesh, result.net);
    if (!args->approx_mesh.empty())
      write_obj(args->approx_mesh, mesh, result.net.positions,
                result.approximated ? "flowfold approximation of " + args->path + " (" + result.flow + " step " +
                                          std::to_string(result.step) + " of " + std::to_string(result.steps) + ")"
                                    : "flowfold: " + args->path + " unfolded exactly");
    if (!args->out.empty()) {
      args->layout.quiet = args->layout.quiet || global.quiet;
      write_sheets(mesh, result.net, args->layout, args->out);
    }
    if (!global.quiet) print_summary(args->path, mesh, result);
    return result.net.overlaps == 0 ? kExitOk : kExitIncomplete;
  };
}

const Registrar reg("unfold", setup_unfold);

}  // namespace

}  // namespace flowfold::cli
