#include "render/cutter_svg.h"

#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"

namespace flowfold {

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

std::string path_data(const CutterPath& path) {
  std::string d;
  for (size_t i = 0; i < path.points.size(); ++i) d += (i == 0 ? "M" : " L") + point(path.points[i]);
  if (path.closed) d += " Z";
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
  const CutterPaths paths = cutter_paths(page, options);
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + format_mm(page.width) +
         "mm\" height=\"" + format_mm(page.height) + "mm\" viewBox=\"0 0 " + format_mm(page.width) + " " +
         format_mm(page.height) + "\">\n";
  const std::string score_style = style(kScoreColor, options, options.perforation);
  svg += "<g id=\"score\" style=\"" + score_style + "\">\n";
  for (const Segment& s : paths.scores)
    svg += "<path style=\"" + score_style + "\" d=\"M" + point(s.a) + " L" + point(s.b) + "\"/>\n";
  svg += "</g>\n";
  const std::string cut_style = style(kCutColor, options, {});
  svg += "<g id=\"cut\" style=\"" + cut_style + "\">\n";
  for (const auto* group : {&paths.inner, &paths.open, &paths.outer})
    for (const CutterPath& p : *group) svg += "<path style=\"" + cut_style + "\" d=\"" + path_data(p) + "\"/>\n";
  svg += "</g>\n</svg>\n";
  return svg;
}

RenderResult write_cutter_svg(const Sheets& sheets, const std::string& path, const CutterOptions& options) {
  RenderResult result;
  result.files = write_page_files(path, static_cast<int>(sheets.pages.size()), [&](int i, const std::string& tmp) {
    write_bytes_to(tmp, cutter_svg(sheets.pages[i], options), path);
  });
  return result;
}

}  // namespace flowfold
