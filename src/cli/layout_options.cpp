#include "cli/layout_options.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include "cli/lengths.h"
#include "cli/output_path.h"
#include "cli/suggest.h"
#include "core/error.h"
#include "core/file_extension.h"
#include "core/resource_limits.h"
#include "layout/layout.h"
#include "render/cutter_svg.h"
#include "render/dxf_writer.h"
#include "render/hpgl_writer.h"
#include "render/registration.h"
#include "render/render.h"

namespace flowfold::cli {

namespace {

/// The flag that sets a LayoutOptions field: the library says "the margin must be ...", the user reads
/// "--margin must be ...".
const char* flag_of(const std::string& option) {
  if (option == "margin") return "--margin";
  if (option == "tab_width") return "--tab-width";
  if (option == "tab_angle") return "--tab-angle";
  if (option == "flat_angle") return "--flat-angle";
  if (option == "min_font") return "--min-font";
  if (option == "paper") return "--paper";
  return nullptr;
}

/// layout_sheets with its option errors named by the flags that set them, and its ceilings by the `--limit`
/// that raises them.
Sheets layout_sheets_for_cli(const Mesh& mesh, const Net& net, const LayoutOptions& lo) {
  try {
    return layout_sheets(mesh, net, lo);
  } catch (const LayoutLimitError& e) {
    if (e.limit != "max_pages") throw;
    throw UsageError(std::string(e.what()) + " " + raise_hint("pages"));
  } catch (const LayoutOptionError& e) {
    const char* flag = flag_of(e.option);
    if (!flag) throw;
    throw UsageError(flag + e.detail);
  }
}

}  // namespace

void add_layout_options(CLI::App* cmd, LayoutCliOptions& o) {
  const std::string g = "Layout and output";
  cmd->add_option("--paper", o.paper, "Paper: a4, letter, a3, legal or WxH in mm (default: the profile's, a4)")->group(g);
  cmd->add_flag("--landscape", o.landscape, "Turn the paper to landscape")->group(g);
  cmd->add_option("--margin", o.margin, "Margin on every side, at least 6.35 mm (default: the profile's, 10 mm)")
      ->group(g)
      ->transform(length_mm());
  auto* h = cmd->add_option("--height", o.height, "Real height of the model (Y extent): 150, 150mm, 15cm, 6in")
                ->group(g)
                ->transform(length_mm());
  auto* w = cmd->add_option("--width", o.width, "Real width of the model (X extent), a length like --height")
                ->group(g)
                ->transform(length_mm());
  auto* l = cmd->add_option("--longest", o.longest, "Real longest extent of the model, a length like --height")
                ->group(g)
                ->transform(length_mm());
  auto* s = cmd->add_option("--scale", o.scale, "mm on paper per model unit")->group(g);
  h->excludes(w)->excludes(l)->excludes(s);
  w->excludes(l)->excludes(s);
  l->excludes(s);
  cmd->add_option("--oversize", o.oversize,
                  "A piece larger than a page at an explicit size: split (default), tile or shrink")
      ->group(g)
      ->check(CLI::IsMember({"tile", "split", "shrink"}));
  cmd->add_option("--tabs", o.tabs, "Glue tabs: none, one, both or alternate (default: the profile's, one)")
      ->group(g)
      ->check(CLI::IsMember({"none", "one", "both", "alternate"}));
  cmd->add_option("--tab-width", o.tab_width, "Glue tab height (default: the profile's, 5 mm)")
      ->group(g)
      ->transform(length_mm());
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
  cmd->add_option("--dpi", o.dpi, "PNG resolution, 10 to 1200")->group(g)->capture_default_str();
  // PNG writes every page now; the flag that asked for it is still accepted so scripts keep working.
  cmd->add_flag("--png-pages", o.png_pages, "PNG: every page (OUT-1.png, ...); the default, kept for old scripts")
      ->group(g);
  cmd->add_option("--guide", o.guide,
                  "Assembly guide after the sheets: page (the model in four views, pieces in colour, who joins "
                  "whom), pieces (also a card per piece) or none (default: page for .pdf/.svg/.png with a print profile)")
      ->group(g)
      ->check(CLI::IsMember({"none", "page", "pieces"}));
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

Profile load_profile_or_suggest(const std::string& name) {
  try {
    return load_profile(name);
  } catch (const UsageError& e) {
    const bool is_file = name.find('/') != std::string::npos || lower_extension(name) == ".ini";
    if (is_file) throw;
    throw UsageError(e.message() + did_you_mean(name, builtin_profile_names()));
  }
}

LayoutOptions layout_options(const LayoutCliOptions& o, const Profile& profile) {
  LayoutOptions lo;
  const std::string paper = !o.paper.empty() ? o.paper : !profile.paper.empty() ? profile.paper : "a4";
  try {
    lo.paper = parse_paper(paper);
  } catch (const LayoutOptionError& e) {
    throw UsageError(flag_of(e.option) + e.detail + did_you_mean(paper, {"a4", "a3", "letter", "legal"}));
  }
  lo.landscape = o.landscape;
  lo.margin = o.margin != 0 ? o.margin : profile.margin != 0 ? profile.margin : 10;
  int sizes = 0;
  auto size = [&](double v, SizeMode mode, const char* name) {
    if (v == 0) return;
    if (!(v > 0) || !std::isfinite(v)) throw UsageError(std::string(name) + " must be positive");
    ++sizes;
    lo.size_mode = mode;
    lo.size = v;
  };
  size(o.height, SizeMode::Height, "--height");
  size(o.width, SizeMode::Width, "--width");
  size(o.longest, SizeMode::Longest, "--longest");
  size(o.scale, SizeMode::Scale, "--scale");
  if (sizes > 1) throw UsageError("give at most one of --height, --width, --longest, --scale");
  // With an explicit size a piece larger than a page is cut into parts that fit (a person glues one more
  // edge) rather than tiled over pages they must tape together.
  const std::string oversize = o.oversize.empty() ? "split" : o.oversize;
  lo.oversize = oversize == "tile" ? Oversize::Tile : oversize == "shrink" ? Oversize::Shrink : Oversize::Split;
  lo.tabs = tab_mode(o.tabs.empty() ? profile.tabs : o.tabs);
  lo.tab_width = o.tab_width != 0 ? o.tab_width : profile.tab_width;
  lo.tab_angle = o.tab_angle != 0 ? o.tab_angle : profile.tab_angle;
  lo.flat_angle = o.flat_angle;
  lo.min_font = o.min_font;
  return lo;
}

// A right triangle with an extent along every axis and its isometric net: laying it out runs every check
// the layout makes on the options (margin against the paper, tab sizes, sizes) in a millisecond.
// Fitted to the page: the size options are checked above, and a huge --scale must not tile the probe.
void lay_out_probe(LayoutOptions lo, const Profile& profile) {
  lo.size_mode = SizeMode::Fit;
  Mesh mesh;
  mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 1)};
  mesh.add_face(0, 1, 2);
  Net net;
  net.parent = {-1};
  net.corners = {{Vec2(0, 0), Vec2(1, 0), Vec2(0, std::sqrt(2.0))}};
  net.pieces = {NetPiece{0, {0}}};
  const Sheets sheets = layout_sheets_for_cli(mesh, net, lo);
  if (profile.cutter.marks == "silhouette")
    for (const Page& page : sheets.pages)
      if (!keeps_clear(page, silhouette_type1_marks(page.width, page.height)))
        throw UsageError("the sheets reach into the registration marks' keep-out zones: use --margin " +
                         std::to_string(static_cast<int>(std::ceil(silhouette_margin()))) + " or more");
}

SheetFormat sheet_format(const std::string& out_path, const Profile& profile) {
  const std::string ext = lower_extension(out_path);
  if (ext == ".dxf") return SheetFormat::Dxf;
  if (ext == ".plt") return SheetFormat::Hpgl;
  if (ext == ".svg" && profile.cutter.plain_svg) return SheetFormat::CutterSvg;
  try {
    output_format(out_path);
  } catch (const UsageError&) {
    throw UsageError(out_path + ": unknown output extension '" + ext + "' (use .pdf, .svg, .png, .dxf or .plt)" +
                     did_you_mean(ext, {".pdf", ".svg", ".png", ".dxf", ".plt"}));
  }
  return SheetFormat::Print;
}

}  // namespace

SheetPlan plan_sheets(const LayoutCliOptions& o, const std::string& out_path, const ResourceLimits& limits) {
  SheetPlan plan;
  plan.profile = load_profile_or_suggest(o.profile);
  plan.layout = layout_options(o, plan.profile);
  plan.limits = limits;
  plan.layout.max_pages = limits.pages;
  plan.out_path = out_path;
  if (!(o.dpi >= 10 && o.dpi <= 1200)) throw UsageError("--dpi must be in [10, 1200]");
  if (!(o.flat_angle >= 0 && o.flat_angle <= 180)) throw UsageError("--flat-angle must be in [0, 180] degrees");
  lay_out_probe(plan.layout, plan.profile);
  if (!out_path.empty()) {
    check_output_path(out_path);
    plan.format = sheet_format(out_path, plan.profile);
  }
  // The guide is a page to read: it comes with printed sheets of a print profile (a cutter profile's prints
  // go to the cutter's software, page by page), never with a file a machine cuts.
  if (o.guide.empty()) {
    const bool print_profile = !plan.profile.cutter.plain_svg;
    plan.guide = plan.format == SheetFormat::Print && !out_path.empty() && print_profile ? GuideMode::Page
                                                                                          : GuideMode::None;
  } else {
    plan.guide = parse_guide_mode(o.guide);
    if (plan.guide != GuideMode::None && plan.format != SheetFormat::Print)
      throw UsageError("--guide " + o.guide + " needs a printed output (.pdf, .svg drawing or .png), not " +
                       out_path + ": cutter files have no pages to read");
  }
  return plan;
}

Sheets lay_out_sheets(const Mesh& mesh, const Net& net, const SheetPlan& plan, const LayoutCliOptions& o,
                      const std::vector<std::string>& notes, double approximation_deviation,
                      const std::vector<ScaledNote>& notes_at_scale) {
  LayoutOptions lo = plan.layout;
  lo.title = !o.title.empty() ? o.title
             : !mesh.source_path.empty() ? std::filesystem::path(mesh.source_path).stem().string()
                                         : std::string();
  lo.notes = notes;
  lo.notes_at_scale = notes_at_scale;
  lo.approximation_deviation = approximation_deviation;
  Sheets sheets = layout_sheets_for_cli(mesh, net, lo);
  const int guide_pages = guide_page_count(sheets, plan.guide);
  if (guide_pages > 0) renumber_pages(sheets, static_cast<int>(sheets.pages.size()) + guide_pages);
  if (plan.profile.cutter.marks == "silhouette")
    for (const Page& page : sheets.pages)
      if (!keeps_clear(page, silhouette_type1_marks(page.width, page.height)))
        throw UsageError("the sheets reach into the registration marks' keep-out zones: use --margin " +
                         std::to_string(static_cast<int>(std::ceil(silhouette_margin()))) + " or more");
  return sheets;
}

SheetsWritten write_laid_out_sheets(const Sheets& sheets, const Mesh& mesh, const SheetPlan& plan,
                                    const LayoutCliOptions& o) {
  const Profile& profile = plan.profile;
  const std::string& out_path = plan.out_path;
  std::vector<std::string> warnings = sheets.warnings;
  SheetsWritten written;
  written.pages = static_cast<int>(sheets.pages.size());
  written.pieces = static_cast<int>(sheets.pieces.size());
  written.scale = sheets.scale;
  CutterOptions co;
  co.perforation = profile.cutter.perforation;
  auto action = [](const std::string& a) {
    return a == "skip" ? FoldAction::Skip : a == "perforate" ? FoldAction::Perforate : FoldAction::Score;
  };
  co.mountain = action(profile.cutter.mountain);
  co.valley = action(profile.cutter.valley);
  co.tab = action(profile.cutter.tab_fold);
  co.group_tools = profile.cutter.group_tools;
  co.engrave_labels = profile.cutter.engrave;
  if (plan.format == SheetFormat::Dxf) {
    const RenderResult r = write_dxf(sheets, out_path, DxfOptions{co, profile.font});
    written.files = r.files;
    written.pen_up_mm = r.pen_up_mm;
  } else if (plan.format == SheetFormat::Hpgl) {
    const RenderResult r = write_hpgl(sheets, out_path, co);
    written.files = r.files;
    written.pen_up_mm = r.pen_up_mm;
  } else if (plan.format == SheetFormat::CutterSvg) {
    const RenderResult r = write_cutter_svg(sheets, out_path, co);
    written.files = r.files;
    written.pen_up_mm = r.pen_up_mm;
  } else {
    RenderOptions ro;
    AssemblyGuide guide;
    if (plan.guide != GuideMode::None) {
      guide = build_guide(mesh, sheets, plan.guide, written.pages + 1,
                          written.pages + guide_page_count(sheets, plan.guide));
      ro.guide = &guide;
      written.guide_pages = static_cast<int>(guide.pages.size());
      written.pages += written.guide_pages;
    }
    ro.dpi = o.dpi;
    ro.png_all_pages = true;
    ro.mesh = &mesh;
    ro.tab_texture = o.tab_fill == "texture";
    ro.limits = plan.limits;
    const RenderResult r = render_sheets(sheets, profile, out_path, ro);
    written.files = r.files;
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
    if (profile.cutter.cut_file) {
      // Print-and-cut: the cut lines of the same pages, in the same page coordinates.
      const std::filesystem::path p(out_path);
      const std::string cut = (p.parent_path() / (p.stem().string() + "-cut.svg")).string();
      const RenderResult c = write_cutter_svg(sheets, cut, co);
      for (const std::string& f : c.files) written.files.push_back(f);
      written.pen_up_mm = c.pen_up_mm;
    }
  }
  if (!o.quiet)
    for (const std::string& w : warnings) std::cerr << "flowfold: warning: " << w << "\n";
  return written;
}

SheetsWritten write_sheets(const Mesh& mesh, const Net& net, const SheetPlan& plan, const LayoutCliOptions& o,
                           const std::vector<std::string>& notes, double approximation_deviation) {
  return write_laid_out_sheets(lay_out_sheets(mesh, net, plan, o, notes, approximation_deviation), mesh, plan, o);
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
