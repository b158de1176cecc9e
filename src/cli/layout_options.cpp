#include "cli/layout_options.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "core/error.h"
#include "core/file_extension.h"
#include "layout/layout.h"
#include "render/cutter_svg.h"
#include "render/dxf_writer.h"
#include "render/hpgl_writer.h"
#include "render/registration.h"
#include "render/render.h"

namespace flowfold::cli {

void add_layout_options(CLI::App* cmd, LayoutCliOptions& o) {
  const std::string g = "Layout and output";
  cmd->add_option("--paper", o.paper, "Paper: a4, letter, a3, legal or WxH in mm (default: the profile's, a4)")->group(g);
  cmd->add_flag("--landscape", o.landscape, "Turn the paper to landscape")->group(g);
  cmd->add_option("--margin", o.margin, "Margin on every side in mm, at least 6.35 (default: the profile's, 10)")->group(g);
  auto* h = cmd->add_option("--height", o.height, "Real height of the model (Y extent) in mm")->group(g);
  auto* w = cmd->add_option("--width", o.width, "Real width of the model (X extent) in mm")->group(g);
  auto* l = cmd->add_option("--longest", o.longest, "Real longest extent of the model in mm")->group(g);
  auto* s = cmd->add_option("--scale", o.scale, "mm on paper per model unit")->group(g);
  h->excludes(w)->excludes(l)->excludes(s);
  w->excludes(l)->excludes(s);
  l->excludes(s);
  cmd->add_option("--oversize", o.oversize, "A piece larger than a page: tile, split or shrink")
      ->group(g)
      ->check(CLI::IsMember({"tile", "split", "shrink"}))
      ->capture_default_str();
  cmd->add_option("--tabs", o.tabs, "Glue tabs: none, one, both or alternate (default: the profile's, one)")
      ->group(g)
      ->check(CLI::IsMember({"none", "one", "both", "alternate"}));
  cmd->add_option("--tab-width", o.tab_width, "Glue tab height in mm (default: the profile's, 5)")->group(g);
  cmd->add_option("--tab-angle", o.tab_angle, "Glue tab side angle in degrees (default: the profile's, 45)")->group(g);
  cmd->add_option("--flat-angle", o.flat_angle, "Folds flatter than this (degrees) are not drawn")
      ->group(g)
      ->capture_default_str();
  cmd->add_option("--min-font", o.min_font, "Smallest edge id in points (font size; docs/cli.md says why 6)")
      ->group(g)
      ->capture_default_str();
  cmd->add_option("--profile", o.profile, "Output style: a built-in profile name or a .ini file")
      ->group(g)
      ->capture_default_str();
  cmd->add_option("--tab-fill", o.tab_fill, "Glue tabs of a textured model: grey, or texture (the face they glue under)")
      ->group(g)
      ->check(CLI::IsMember({"grey", "texture"}))
      ->capture_default_str();
  cmd->add_option("--dpi", o.dpi, "PNG resolution")->group(g)->capture_default_str();
  cmd->add_flag("--png-pages", o.png_all_pages, "PNG: write every page (OUT-1.png, ...), not only page 1")->group(g);
  cmd->add_option("--title", o.title, "Model name in the title block (default: the input file name)")->group(g);
}

namespace {
TabMode tab_mode(const std::string& s) {
  if (s == "none") return TabMode::None;
  if (s == "one") return TabMode::One;
  if (s == "both") return TabMode::Both;
  if (s == "alternate") return TabMode::Alternate;
  throw UsageError("--tabs must be none, one, both or alternate, got '" + s + "'");
}
}  // namespace

void write_sheets(const Mesh& mesh, const Net& net, const LayoutCliOptions& o, const std::string& out_path) {
  const Profile profile = load_profile(o.profile);
  const std::string ext = lower_extension(out_path);
  const bool cutter_file = ext == ".dxf" || ext == ".plt" || (ext == ".svg" && profile.cutter.plain_svg);
  if (!cutter_file) output_format(out_path);  // an unknown extension fails before any work
  LayoutOptions lo;
  lo.paper = parse_paper(!o.paper.empty() ? o.paper : !profile.paper.empty() ? profile.paper : "a4");
  lo.landscape = o.landscape;
  lo.margin = o.margin != 0 ? o.margin : profile.margin != 0 ? profile.margin : 10;
  int sizes = 0;
  auto size = [&](double v, SizeMode mode, const char* name) {
    if (v == 0) return;
    if (!(v > 0)) throw UsageError(std::string(name) + " must be positive");
    ++sizes;
    lo.size_mode = mode;
    lo.size = v;
  };
  size(o.height, SizeMode::Height, "--height");
  size(o.width, SizeMode::Width, "--width");
  size(o.longest, SizeMode::Longest, "--longest");
  size(o.scale, SizeMode::Scale, "--scale");
  if (sizes > 1) throw UsageError("give at most one of --height, --width, --longest, --scale");
  lo.oversize = o.oversize == "split" ? Oversize::Split : o.oversize == "shrink" ? Oversize::Shrink : Oversize::Tile;
  lo.tabs = tab_mode(o.tabs.empty() ? profile.tabs : o.tabs);
  lo.tab_width = o.tab_width != 0 ? o.tab_width : profile.tab_width;
  lo.tab_angle = o.tab_angle != 0 ? o.tab_angle : profile.tab_angle;
  lo.flat_angle = o.flat_angle;
  lo.min_font = o.min_font;
  lo.title = !o.title.empty() ? o.title
             : !mesh.source_path.empty() ? std::filesystem::path(mesh.source_path).stem().string()
                                         : std::string();
  const Sheets sheets = layout_sheets(mesh, net, lo);
  std::vector<std::string> warnings = sheets.warnings;
  if (profile.cutter.marks == "silhouette")
    for (const Page& page : sheets.pages)
      if (!keeps_clear(page, silhouette_type1_marks(page.width, page.height)))
        throw UsageError("the sheets reach into the registration marks' keep-out zones: use --margin " +
                         std::to_string(static_cast<int>(std::ceil(silhouette_margin()))) + " or more");
  CutterOptions co;
  co.perforation = profile.cutter.perforation;
  co.engrave_labels = profile.cutter.engrave;
  if (ext == ".dxf") {
    write_dxf(sheets, out_path, DxfOptions{co, profile.font});
  } else if (ext == ".plt") {
    write_hpgl(sheets, out_path, co);
  } else if (cutter_file) {
    write_cutter_svg(sheets, out_path, co);
  } else {
    RenderOptions ro;
    ro.dpi = o.dpi;
    ro.png_all_pages = o.png_all_pages;
    ro.mesh = &mesh;
    ro.tab_texture = o.tab_fill == "texture";
    const RenderResult r = render_sheets(sheets, profile, out_path, ro);
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
    if (profile.cutter.cut_file) {
      // Print-and-cut: the cut lines of the same pages, in the same page coordinates.
      const std::filesystem::path p(out_path);
      write_cutter_svg(sheets, (p.parent_path() / (p.stem().string() + "-cut.svg")).string(), co);
    }
  }
  if (!o.quiet)
    for (const std::string& w : warnings) std::cerr << "flowfold: warning: " << w << "\n";
}

}  // namespace flowfold::cli

#if defined(__SANITIZE_ADDRESS__)
// The sanitizer build runs with detect_leaks=1: fontconfig, under Pango, keeps font patterns it never frees
// (not ours to free). LeakSanitizer's documented hook for a program's own suppressions.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n"
         "leak:libpangoft2-1.0.so\n";
}
#endif
