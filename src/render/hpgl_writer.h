#pragma once
// HPGL (.plt) for pen plotters and vinyl cutters: "IN;SP1;", then the strokes in the machine order of
// cutter_order.h (each piece's folds, then its cuts), one pen per tool: cuts pen 1, mountain folds pen 2,
// valley folds pen 3, tab hinges pen 4 (an SP only where the pen changes; perforated folds in dashes); each
// outline one continuous stroke (PU to its start, one PD through every corner and back), ending "PU;SP0;". 40 plotter units per mm,
// integer coordinates, origin at the page's bottom-left corner, Y up.
#include <string>

#include "layout/sheets.h"
#include "render/cutter_order.h"
#include "render/cutter_paths.h"
#include "render/render.h"

namespace flowfold {

inline constexpr double kHpglUnitsPerMm = 40;

/// The HPGL program of one page. Deterministic.
std::string hpgl_program(const Page& page, const CutterOptions& options = {});
/// The same from a plan made by plan_cutter_page(page, options).
std::string hpgl_program(const CutterPlan& plan, const Page& page, const CutterOptions& options);

/// Writes one .plt per page (names from page_file_names), each atomically. \throw OutputError
RenderResult write_hpgl(const Sheets& sheets, const std::string& path, const CutterOptions& options = {});

}  // namespace flowfold
