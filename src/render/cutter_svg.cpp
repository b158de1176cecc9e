#include "render/cutter_svg.h"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"

namespace flowfold {

const std::vector<CutterLayer>& cutter_layers() {
  static const std::vector<CutterLayer> layers = {
      {CutterTool::Mountain, FoldKind::Mountain, "score_mountain", kMountainColor, "SCORE_MOUNTAIN", 5},
      {CutterTool::Valley, FoldKind::Valley, "score_valley", kValleyColor, "SCORE_VALLEY", 3},
      {CutterTool::Tab, FoldKind::Tab, "score_tab", kTabColor, "SCORE_TAB", 6},
      {CutterTool::Cut, FoldKind::Mountain, "cut", kCutColor, "CUT", 1},
  };
  return layers;
}

std::string format_mm(double v) {
  char buf[64];
  double r = std::round(v * 1e4) / 1e4;
  if (r == 0) r = 0;  // no "-0"
  std::snprintf(buf, sizeof buf, "%.4f", r);
  std::string s = buf;
  s.erase(s.find_last_not_of('0') + 1);
  if (s.back() == '.') s.pop_back();
  return s;
}

namespace {

std::string point(const Vec2& p) { return format_mm(p.x()) + " " + format_mm(p.y()); }

std::string path_data(const std::vector<Vec2>& points, bool closed) {
  std::string d;
  for (size_t i = 0; i < points.size(); ++i) d += (i == 0 ? "M" : " L") + point(points[i]);
  if (closed) d += " Z";
  return d;
}

std::string style(const char* color, const CutterOptions& o, const std::vector<double>& dash) {
  std::string s = "fill:none;stroke:" + std::string(color) + ";stroke-width:" + format_mm(o.stroke_width) +
                  ";stroke-linecap:butt;stroke-linejoin:miter";
  if (!dash.empty()) {
    s += ";stroke-dasharray:";
    for (size_t i = 0; i < dash.size(); ++i) s += (i ? "," : "") + format_mm(dash[i]);
  }
  return s;
}

}  // namespace

std::string cutter_svg(const Page& page, const CutterOptions& options) {
  return cutter_svg(plan_cutter_page(page, options), page, options);
}

std::string cutter_svg(const CutterPlan& plan, const Page& page, const CutterOptions& options) {
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" "
         "version=\"1.1\" width=\"" +
         format_mm(page.width) + "mm\" height=\"" + format_mm(page.height) + "mm\" viewBox=\"0 0 " +
         format_mm(page.width) + " " + format_mm(page.height) + "\">\n";
  // One Inkscape layer per tool, scores first; inside each, the plan's order.
  for (const CutterLayer& layer : cutter_layers()) {
    const bool cut = layer.tool == CutterTool::Cut;
    const FoldAction action = cut ? FoldAction::Score : fold_action(options, layer.kind);
    if (action == FoldAction::Skip) continue;
    const std::string st = style(layer.svg_color, options,
                                 action == FoldAction::Perforate ? options.perforation : std::vector<double>{});
    svg += "<g id=\"" + std::string(layer.svg_id) + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" +
           layer.svg_id + "\" style=\"" + st + "\">\n";
    for (const CutterStroke& s : plan.strokes)
      if (s.tool == layer.tool) svg += "<path style=\"" + st + "\" d=\"" + path_data(s.points, s.closed) + "\"/>\n";
    svg += "</g>\n";
  }
  svg += "</svg>\n";
  return svg;
}

RenderResult write_cutter_svg(const Sheets& sheets, const std::string& path, const CutterOptions& options) {
  RenderResult result;
  result.files = write_page_files(path, static_cast<int>(sheets.pages.size()), [&](int i, const std::string& tmp) {
    const CutterPlan plan = plan_cutter_page(sheets.pages[i], options);
    result.pen_up_mm += plan.pen_up_mm;
    write_bytes_to(tmp, cutter_svg(plan, sheets.pages[i], options), path);
  });
  return result;
}

}  // namespace flowfold
