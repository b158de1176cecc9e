#pragma once
// Draws laid-out sheets with Cairo: a multi-page vector PDF, one SVG per page, or PNG previews.
// Coordinates are millimetres from the page's top-left corner (layout/sheets.h); text goes through Pango
// (DejaVu Sans by default) with hinting off, so it scales exactly: the glyphs of the real font (embedded as
// a subset in PDF, as glyph outline symbols in SVG). Styles come from a Profile.
#include <functional>
#include <string>
#include <vector>

#include "core/resource_limits.h"
#include "layout/sheets.h"
#include "mesh/mesh.h"
#include "render/guide.h"
#include "render/profile.h"

namespace flowfold {

enum class OutputFormat { Pdf, Svg, Png };

/// The format of an output path from its extension (.pdf, .svg, .png, any case). \throw UsageError otherwise.
OutputFormat output_format(const std::string& path);

struct RenderOptions {
  double dpi = 150;             ///< PNG resolution, pixels per inch, in [10, 1200]
  bool png_all_pages = false;   ///< PNG: every page (out-1.png, out-2.png, ...) instead of page 1 only
  std::string creator = "flowfold 0.1.0";
  /// When set, faces are filled with this mesh's textures by their UVs, or its material colours
  /// (render/texture.h; pages say which mesh face each triangle is, Page::face_mesh).
  const Mesh* mesh = nullptr;
  bool tab_texture = false;  ///< with `mesh`: tabs show the texture of the face they are glued under
  /// When set: its pages follow the sheets' (in the PDF, as more SVG/PNG files), and each piece name on the
  /// sheets sits on a tag of the piece's guide colour, so a builder matches sheet and guide.
  const AssemblyGuide* guide = nullptr;
  /// The texture ceilings (image-mpixel, texture-mpixel) the painter keeps to.
  ResourceLimits limits;
};

struct RenderResult {
  std::vector<std::string> files;  ///< every file written, in page order
  std::vector<std::string> warnings;  ///< for the CLI (textures that could not be read)
  double pen_up_mm = 0;               ///< cutter outputs: pen-up travel over all pages (render/cutter_order.h)
};

/// The file names a multi-file output uses: `path` itself for one page, else "stem-1.ext", "stem-2.ext", ...
/// beside it (out.svg → out-1.svg, out-2.svg).
std::vector<std::string> page_file_names(const std::string& path, int pages);

/// Writes a multi-file output of `pages` pages (page_file_names) as one set: `write(i, tmp)` writes page i
/// (0-based) to a temporary, and only when every page is written are they all renamed into place (an error or
/// a signal leaves no page of this run). Then stale pages of an earlier run with the same name are removed:
/// `stem-K.ext` beyond the new count (and `path` itself when there are now several pages), each only when it
/// is a regular file that starts as flowfold writes that format (SVG, PNG, DXF, HPGL). Returns the names.
std::vector<std::string> write_page_files(const std::string& path, int pages,
                                          const std::function<void(int page, const std::string& tmp)>& write);

/// Renders every page to `path` in the format of its extension: PDF, one page per sheet, title and creator
/// metadata set and a fixed creation date (SOURCE_DATE_EPOCH when set) so the bytes depend only on the input;
/// SVG, one file per page (see page_file_names), width and height in mm; PNG, page 1 at `dpi` (or every page).
/// Each file is written to a temporary name and renamed. \throw UsageError, OutputError
RenderResult render_sheets(const Sheets& sheets, const Profile& profile, const std::string& path,
                           const RenderOptions& options = {});

}  // namespace flowfold
