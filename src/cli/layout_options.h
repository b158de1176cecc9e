#pragma once
// The layout and output options of the main job (`flowfold MODEL -o OUT.pdf|.svg|.png`), shared by every
// command that writes sheets. See docs/cli.md, "Layout and output options".
#include <CLI/CLI.hpp>
#include <string>

#include "mesh/mesh.h"
#include "unfold/net.h"

namespace flowfold::cli {

/// Every layout/output option. Zero or empty means "not given" where a default comes from elsewhere
/// (the profile for tab options, the model's file name for the title).
struct LayoutCliOptions {
  std::string paper;          ///< empty = the profile's, else a4
  bool landscape = false;
  double margin = 0;          ///< mm; 0 = the profile's, else 10
  double height = 0, width = 0, longest = 0, scale = 0;  ///< at most one; none = fit the page
  std::string oversize = "tile";
  std::string tabs;          ///< none|one|both|alternate; empty = the profile's
  double tab_width = 0;      ///< mm; 0 = the profile's
  double tab_angle = 0;      ///< degrees; 0 = the profile's
  double flat_angle = 3;
  double min_font = 6;       ///< pt: smallest edge id
  std::string profile = "print";
  std::string tab_fill = "grey";  ///< grey (the profile's tab colour) or texture (the glued face's texture)
  double dpi = 150;
  bool png_all_pages = false;
  std::string title;         ///< empty = the model file's name without folder and extension
  bool quiet = false;        ///< no warnings on stderr
};

/// Adds the options above to `cmd`, writing into `o` (which must outlive parsing).
void add_layout_options(CLI::App* cmd, LayoutCliOptions& o);

/// Lays out `net` and writes it to `out_path` in the format of its extension (.pdf, .svg, .png; .dxf and .plt
/// for cutters, and .svg as the plain cutter SVG with a cutter profile; see docs/cutters.md). A profile with
/// `cut_file` also writes OUT-cut.svg beside a print. Faces show the model's textures or colours. Warnings
/// (dropped tabs, tiling, shrinking) go to stderr unless `o.quiet`.
/// \throw UsageError for bad option values or an unknown extension, OutputError when writing fails.
void write_sheets(const Mesh& mesh, const Net& net, const LayoutCliOptions& o, const std::string& out_path);

}  // namespace flowfold::cli
