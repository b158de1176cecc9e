#pragma once
// The layout and output options of the main job (`flowfold MODEL -o OUT.pdf|.svg|.png`), shared by every
// command that writes sheets. See docs/cli.md, "Layout and output options".
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "layout/layout.h"
#include "mesh/mesh.h"
#include "render/guide.h"
#include "render/profile.h"
#include "unfold/net.h"

namespace flowfold::cli {

/// Every layout/output option. Zero or empty means "not given" where a default comes from elsewhere
/// (the profile for tab options, the model's file name for the title).
struct LayoutCliOptions {
  std::string paper;          ///< empty = the profile's, else a4
  bool landscape = false;
  double margin = 0;          ///< mm; 0 = the profile's, else 10
  double height = 0, width = 0, longest = 0, scale = 0;  ///< at most one; none = fit the page
  std::string oversize;      ///< tile|split|shrink; empty = split with an explicit size (nothing is oversized when fitted)
  std::string tabs;          ///< none|one|both|alternate; empty = the profile's
  double tab_width = 0;      ///< mm; 0 = the profile's
  double tab_angle = 0;      ///< degrees; 0 = the profile's
  double flat_angle = 3;
  double min_font = 6;       ///< pt: smallest edge id
  std::string profile = "print";
  std::string tab_fill = "grey";  ///< grey (the profile's tab colour) or texture (the glued face's texture)
  double dpi = 150;
  bool png_pages = false;    ///< --png-pages, accepted and without effect: PNG writes every page
  std::string title;         ///< empty = the model file's name without folder and extension
  std::string guide;         ///< none|page|pieces; empty = page for a print (.pdf, .svg, .png), none for cutter files
  bool quiet = false;        ///< no warnings on stderr
  /// The main job only (a saved net is laid out as it is): slits whose tabs find no room are cut open into
  /// two pieces (split), or left to be taped (tape). `--slits`.
  std::string slits = "split";
  bool split_slits() const { return slits == "split"; }
};

/// Adds the options above to `cmd`, writing into `o` (which must outlive parsing). Lengths take units
/// (150, 150mm, 15cm, 6in; cli/lengths.h).
void add_layout_options(CLI::App* cmd, LayoutCliOptions& o);

/// What kind of file `-o` names.
enum class SheetFormat { Print, Dxf, Hpgl, CutterSvg };

/// The sheets' settings, resolved and checked before any unfolding work, so a bad option costs milliseconds.
struct SheetPlan {
  Profile profile;
  LayoutOptions layout;    ///< everything but the title (which comes from the mesh)
  SheetFormat format = SheetFormat::Print;
  GuideMode guide = GuideMode::None;  ///< the assembly guide's pages after the sheets (render/guide.h)
  std::string out_path;    ///< empty: no sheets are written (the options are still checked)
  ResourceLimits limits;   ///< the page ceiling (also in `layout`) and the texture ceilings (--limit)
};

/// Resolves `o` against its profile and checks every value the way layout and rendering will (paper, margin
/// against the paper, tab sizes, --dpi, the profile, the output extension, the output's folder), by laying
/// out a one-triangle net with them. \throw UsageError (exit 2), OutputError when the output's folder is
/// missing or not writable (exit 6).
SheetPlan plan_sheets(const LayoutCliOptions& o, const std::string& out_path, const ResourceLimits& limits = {});

/// What was written: every file with its pages, and the figures of the layout.
struct SheetsWritten {
  std::vector<std::string> files;  ///< in page order (several for SVG and PNG with several pages)
  int pages = 0;                   ///< every page, the guide's included
  int guide_pages = 0;             ///< of them, the assembly guide's (the last ones)
  int pieces = 0;
  double scale = 0;                ///< mm on paper per model unit
  double pen_up_mm = -1;           ///< cutter files (.dxf, .plt, plain or -cut.svg): pen-up travel, all pages; -1 none
};

/// Lays out `net` by `plan` (page numbers count the guide's pages) and writes it to `plan.out_path` in its format (.pdf, .svg, .png; .dxf and .plt
/// for cutters, and .svg as the plain cutter SVG with a cutter profile; see docs/cutters.md). A profile with
/// `cut_file` also writes OUT-cut.svg beside a print. Faces show the model's textures or colours. Warnings
/// (dropped tabs, tiling, shrinking) go to stderr unless `o.quiet`. `notes` are more title block lines;
/// `approximation_deviation` (model units, 0 = exact) is stated there in mm at the printed size.
/// \throw UsageError for values that only this net makes impossible, OutputError when writing fails.
/// The two halves of write_sheets: the layout (and the checks that need it), then the files.
/// `notes_at_scale` come after `notes`, written at the scale the layout finds.
Sheets lay_out_sheets(const Mesh& mesh, const Net& net, const SheetPlan& plan, const LayoutCliOptions& o,
                      const std::vector<std::string>& notes = {}, double approximation_deviation = 0,
                      const std::vector<ScaledNote>& notes_at_scale = {});
SheetsWritten write_laid_out_sheets(const Sheets& sheets, const Mesh& mesh, const SheetPlan& plan,
                                    const LayoutCliOptions& o);

SheetsWritten write_sheets(const Mesh& mesh, const Net& net, const SheetPlan& plan, const LayoutCliOptions& o,
                           const std::vector<std::string>& notes = {}, double approximation_deviation = 0);

}  // namespace flowfold::cli
