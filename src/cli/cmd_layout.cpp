// `flowfold layout NET.json -o OUT.pdf [layout and output options]`: lay a saved net (flowfold-net, as
// `--net-json` writes it, perhaps edited) out again on other paper, at another size, with another profile,
// without unfolding again. The file is untrusted: read_net_json checks it and verifies the net first.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/command.h"
#include "cli/layout_options.h"
#include "cli/output_path.h"
#include "core/error.h"
#include "core/output_paths.h"
#include "unfold/net_json.h"

namespace flowfold::cli {

namespace {

struct LayoutArgs {
  std::string path;
  std::string out;
  LayoutCliOptions layout;
};

std::string plural(long n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

std::function<int()> setup_layout(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<LayoutArgs>();
  CLI::App* cmd = app.add_subcommand("layout", "Lay out a saved net (flowfold-net JSON from --net-json) as cutting sheets");
  cmd->add_option("NET", args->path, "flowfold-net JSON file (written by --net-json, perhaps edited)")->required();
  cmd->add_option("-o,--out", args->out, "Cutting sheets, by extension, as for unfold: .pdf, .svg, .png, .dxf, .plt")
      ->required();
  add_layout_options(cmd, args->layout);
  return [args, &global]() -> int {
    check_outputs({args->path}, {{"-o", args->out}});
    const SheetPlan plan = plan_sheets(args->layout, args->out, global.limits);
    LoadedNet loaded = read_net_json(args->path);
    LayoutCliOptions o = args->layout;
    o.quiet = o.quiet || global.quiet;
    // The title block names the model, as the main job's does, not the JSON file.
    if (o.title.empty() && !loaded.source_path.empty())
      o.title = std::filesystem::path(loaded.source_path).stem().string();
    const Sheets sheets = lay_out_sheets(loaded.mesh, loaded.net, plan, o);
    const SheetsWritten w = write_laid_out_sheets(sheets, loaded.mesh, plan, o);
    if (!global.quiet) {
      std::string pages = plural(w.pages, "page");
      if (w.guide_pages > 0) pages += w.guide_pages == 1 ? ", the last the assembly guide"
                                                         : ", the last " + std::to_string(w.guide_pages) + " the assembly guide";
      std::string files = w.files.empty() ? "" : w.files.front();
      if (w.files.size() > 1) files += " ... " + w.files.back();
      char scale[64];
      std::snprintf(scale, sizeof scale, "scale %.4g mm per model unit", w.scale);
      std::fprintf(stderr, "flowfold: %s: %d faces, %s; %s; wrote %s (%s)\n", args->path.c_str(),
                   loaded.mesh.num_faces(), plural(w.pieces, "piece").c_str(), scale, files.c_str(), pages.c_str());
    }
    return kExitOk;
  };
}

const Registrar reg("layout", setup_layout);

}  // namespace

}  // namespace flowfold::cli
