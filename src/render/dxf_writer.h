#pragma once
// DXF for laser software (LightBurn, RDWorks, LaserGRBL, LibreCAD), written with dxflib (DXF 2000):
// layer CUT (colour 1, red) with one closed polyline per piece outline with its tabs and inner cuts,
// SCORE_MOUNTAIN (5, blue), SCORE_VALLEY (3, green) and SCORE_TAB (6, magenta) with the fold lines joined into
// polylines (cut into dashes where the options perforate), in the machine order of cutter_order.h; ENGRAVE (7) with piece names and edge ids as closed glyph-outline polylines. 1 unit = 1 mm
// ($INSUNITS 4), origin at the page's bottom-left corner, Y up (x, page height − y).
#include <string>

#include "layout/sheets.h"
#include "render/cutter_paths.h"
#include "render/render.h"

namespace flowfold {

struct DxfOptions {
  CutterOptions cutter;
  std::string font = "DejaVu Sans";  ///< for the ENGRAVE glyph outlines
};

/// Writes one DXF per page (names from page_file_names), each atomically. Deterministic.
/// \throw OutputError when a file cannot be written.
RenderResult write_dxf(const Sheets& sheets, const std::string& path, const DxfOptions& options = {});

}  // namespace flowfold
