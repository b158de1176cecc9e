#include "render/hpgl_writer.h"

#include <cmath>

#include "core/atomic_file.h"

namespace flowfold {

namespace {

class Program {
 public:
  explicit Program(double page_height) : height_(page_height) {}
  void pen(int n) {
    if (n != pen_) text_ += "SP" + std::to_string(n) + ";\n";
    pen_ = n;
  }
  /// One stroke: pen up to the first point, pen down through the rest (and back to the first when closed).
  void stroke(const std::vector<Vec2>& pts, bool closed) {
    if (pts.size() < 2) return;
    text_ += "PU" + xy(pts[0]) + ";PD";
    for (size_t i = 1; i < pts.size(); ++i) text_ += (i > 1 ? "," : "") + xy(pts[i]);
    if (closed) text_ += "," + xy(pts[0]);
    text_ += ";\n";
  }
  std::string finish() { return text_ + "PU;SP0;\n"; }

 private:
  std::string xy(const Vec2& p) const {
    const long long x = std::llround(p.x() * kHpglUnitsPerMm);
    const long long y = std::llround((height_ - p.y()) * kHpglUnitsPerMm);
    return std::to_string(x) + "," + std::to_string(y);
  }
  double height_;
  int pen_ = 1;
  std::string text_ = "IN;SP1;\n";
};

}  // namespace

std::string hpgl_program(const Page& page, const CutterOptions& options) {
  return hpgl_program(plan_cutter_page(page, options), page, options);
}

std::string hpgl_program(const CutterPlan& plan, const Page& page, const CutterOptions& options) {
  Program prog(page.height);
  for (const CutterStroke& s : plan.strokes) {
    prog.pen(hpgl_pen(s.tool));
    if (s.perforated && !options.perforation.empty())
      for (const auto& dash : dash_polyline(s.points, s.closed, options.perforation)) prog.stroke(dash, false);
    else
      prog.stroke(s.points, s.closed);
  }
  return prog.finish();
}

RenderResult write_hpgl(const Sheets& sheets, const std::string& path, const CutterOptions& options) {
  RenderResult result;
  result.files = write_page_files(path, static_cast<int>(sheets.pages.size()), [&](int i, const std::string& tmp) {
    const CutterPlan plan = plan_cutter_page(sheets.pages[i], options);
    result.pen_up_mm += plan.pen_up_mm;
    write_bytes_to(tmp, hpgl_program(plan, sheets.pages[i], options), path);
  });
  return result;
}

}  // namespace flowfold
