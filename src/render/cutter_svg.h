#pragma once
// A plain SVG for cutting machines (Cricut Design Space, Silhouette Studio, LightBurn, Inkscape): written
// by hand, not by Cairo, because cutter software trips on Cairo's glyph <use>s, clips and colour syntax.
// Only <svg>, <g> and <path>; width/height in mm with a viewBox in mm (1 user unit = 1 mm); fill:none;
// hairline strokes in exact hex colours, one Inkscape layer (a <g> with inkscape:groupmode="layer") per
// tool: "score_mountain" (#0000FF), "score_valley" (#00E000), "score_tab" (#FF00FF; fold lines, dashed when
// perforated, a kind left out has no layer), then "cut" (#FF0000: inner cuts and one closed path per piece
// outline with its tabs). Inside each layer the paths follow the machine order of cutter_order.h.
#include <string>
#include <vector>

#include "layout/sheets.h"
#include "render/cutter_order.h"
#include "render/cutter_paths.h"
#include "render/render.h"

namespace flowfold {

inline constexpr const char* kCutColor = "#FF0000";
inline constexpr const char* kMountainColor = "#0000FF";
inline constexpr const char* kValleyColor = "#00E000";
inline constexpr const char* kTabColor = "#FF00FF";

/// How each tool is named and coloured in the cutter files (docs/cutters.md, "Layers"): the SVG layer id and
/// colour, the DXF layer and its AutoCAD colour index. HPGL pens are hpgl_pen(). Scores first, cut last.
struct CutterLayer {
  CutterTool tool;
  FoldKind kind;  ///< the fold kind it draws (not used for the cut layer)
  const char* svg_id;
  const char* svg_color;
  const char* dxf_name;
  int dxf_color;
};
const std::vector<CutterLayer>& cutter_layers();

/// The SVG text of one page. Deterministic (fixed number formatting).
std::string cutter_svg(const Page& page, const CutterOptions& options = {});
/// The same from a plan made by plan_cutter_page(page, options).
std::string cutter_svg(const CutterPlan& plan, const Page& page, const CutterOptions& options);

/// Writes one SVG per page (names from page_file_names), each atomically. \throw OutputError
RenderResult write_cutter_svg(const Sheets& sheets, const std::string& path, const CutterOptions& options = {});

/// A length or coordinate in mm as the cutter writers print it: at most 4 decimals, no trailing zeros,
/// never "-0".
std::string format_mm(double v);

}  // namespace flowfold
