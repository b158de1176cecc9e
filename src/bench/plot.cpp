#include "bench/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

#include "core/reproducible_date.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace flowfold::bench {

namespace {

struct Rgb {
  double r, g, b;
};
// Eight colours that stay apart in print and for common colour-vision deficiencies (Okabe-Ito, plus grey).
const Rgb kColours[] = {{0.0, 0.0, 0.0},   {0.90, 0.62, 0.0}, {0.34, 0.71, 0.91}, {0.0, 0.62, 0.45},
                        {0.80, 0.47, 0.65}, {0.0, 0.45, 0.70}, {0.84, 0.37, 0.0},  {0.55, 0.55, 0.55}};


// Ticks at 1, 2 or 5 × 10^k covering [lo, hi]; widens the range to whole ticks.
std::vector<double> nice_ticks(double& lo, double& hi, int target = 5) {
  if (!(hi > lo)) {
    const double pad = std::max(std::abs(lo) * 0.1, 1e-3);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (double v = lo; v <= hi + step * 1e-6; v += step) ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

std::string tick_label(double v, bool percent) {
  char buf[32];
  if (percent)
    std::snprintf(buf, sizeof buf, "%g%%", std::round(v * 1000.0) / 10.0);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void text_at(cairo_t* cr, const std::string& s, double x, double y, double align_x, double align_y) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - e.width * align_x - e.x_bearing, y - e.height * align_y - e.y_bearing);
  cairo_show_text(cr, s.c_str());
}

Rgb colour_of(const PlotSeries& s, std::size_t position) {
  const std::size_t i = s.colour >= 0 ? static_cast<std::size_t>(s.colour) : position;
  return kColours[i % 8];
}

// Past the eight colours (the study's eight methods and tabu-plain), lines are dashed: no two series alike.
void set_dash_of(cairo_t* cr, const PlotSeries& s, std::size_t position) {
  const std::size_t i = s.colour >= 0 ? static_cast<std::size_t>(s.colour) : position;
  static const double dash[] = {5.0, 3.0};
  cairo_set_dash(cr, dash, i >= 8 ? 2 : 0, 0.0);
}

void draw(cairo_t* cr, const std::vector<PlotSeries>& series, const PlotOptions& o) {
  const double left = 64, right = 130, top = 40, bottom = 50;
  const double pw = o.width - left - right, ph = o.height - top - bottom;
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);

  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      for (double y : {s.y[i], s.low.empty() ? s.y[i] : s.low[i], s.high.empty() ? s.y[i] : s.high[i]}) {
        if (!std::isfinite(y)) continue;
        ylo = std::min(ylo, y);
        yhi = std::max(yhi, y);
        xlo = std::min(xlo, s.x[i]);
        xhi = std::max(xhi, s.x[i]);
      }
    }
  if (!std::isfinite(xlo)) xlo = 0, xhi = 1, ylo = 0, yhi = 1;
  if (o.percent) ylo = std::min(ylo, 0.0), yhi = std::max(yhi, 1.0);
  if (ylo > 0 && ylo < 0.5 * yhi) ylo = 0;  // start at zero unless that squeezes the lines flat
  if (xlo > 0 && xlo < 0.5 * xhi) xlo = 0;
  const std::vector<double> xt = nice_ticks(xlo, xhi, 8), yt = nice_ticks(ylo, yhi, 5);
  const auto X = [&](double x) { return left + (x - xlo) / (xhi - xlo) * pw; };
  const auto Y = [&](double y) { return top + ph - (y - ylo) / (yhi - ylo) * ph; };

  // Grid and axes.
  cairo_set_font_size(cr, 10);
  cairo_set_line_width(cr, 0.5);
  for (double y : yt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, left, Y(y));
    cairo_line_to(cr, left + pw, Y(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, tick_label(y, o.percent), left - 6, Y(y), 1.0, 0.5);
  }
  for (double x : xt) {
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, X(x), top);
    cairo_line_to(cr, X(x), top + ph);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, tick_label(x, false), X(x), top + ph + 6, 0.5, 0.0);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11);
  text_at(cr, o.x_label, left + pw / 2, o.height - 14, 0.5, 1.0);
  cairo_save(cr);
  cairo_translate(cr, 16, top + ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  text_at(cr, o.y_label, 0, 0, 0.5, 0.5);
  cairo_restore(cr);
  cairo_set_font_size(cr, 13);
  text_at(cr, o.title, left + pw / 2, 14, 0.5, 0.0);

  // Bands first, lines over them, clipped to the plot area.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const Rgb c = colour_of(series[k], k);
    if (!s.low.empty()) {
      // One filled polygon per run of consecutive finite points.
      std::size_t i = 0;
      while (i < s.x.size()) {
        while (i < s.x.size() && !(std::isfinite(s.low[i]) && std::isfinite(s.high[i]))) ++i;
        std::size_t j = i;
        while (j < s.x.size() && std::isfinite(s.low[j]) && std::isfinite(s.high[j])) ++j;
        if (j > i) {
          for (std::size_t t = i; t < j; ++t) cairo_line_to(cr, X(s.x[t]), Y(s.high[t]));
          for (std::size_t t = j; t-- > i;) cairo_line_to(cr, X(s.x[t]), Y(s.low[t]));
          cairo_close_path(cr);
          cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.15);
          cairo_fill(cr);
        }
        i = j;
      }
    }
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const Rgb c = colour_of(series[k], k);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 1.6);
    set_dash_of(cr, s, k);
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        if (pen) cairo_stroke(cr);
        pen = false;
        continue;
      }
      if (pen) cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
      else cairo_move_to(cr, X(s.x[i]), Y(s.y[i]));
      pen = true;
    }
    if (pen) cairo_stroke(cr);
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.y[i])) {
        cairo_arc(cr, X(s.x[i]), Y(s.y[i]), 2.2, 0, 2 * M_PI);
        cairo_fill(cr);
      }
  }
  cairo_restore(cr);

  // Legend to the right of the plot.
  cairo_set_font_size(cr, 10);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Rgb c = colour_of(series[k], k);
    const double y = top + 8 + 16.0 * static_cast<double>(k);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2);
    set_dash_of(cr, series[k], k);
    cairo_move_to(cr, left + pw + 12, y);
    cairo_line_to(cr, left + pw + 32, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text_at(cr, series[k].name, left + pw + 38, y, 0.0, 0.5);
  }
}

// Cairo numbers SVG surfaces with a process-wide counter (id="surface51"); one chart is one surface, so
// name it surface1 and the file no longer depends on what was drawn before in the process.
void normalise_svg_ids(const std::string& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string tag = "id=\"surface";
  std::string out;
  std::size_t pos = 0;
  for (std::size_t hit; (hit = text.find(tag, pos)) != std::string::npos;) {
    std::size_t end = hit + tag.size();
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    out.append(text, pos, hit - pos).append(tag).append("1");
    pos = end;
  }
  out.append(text, pos, std::string::npos);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << out;
}

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS) throw OutputError(path, std::string("cairo: ") + cairo_status_to_string(status));
}

}  // namespace

void write_plot(const std::string& path, const std::vector<PlotSeries>& series, const PlotOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".svg" && ext != ".pdf") throw UsageError("plots are .svg or .pdf, not '" + path + "'");
  write_atomically(path, [&](const std::string& tmp) {
    cairo_surface_t* surface = ext == ".svg" ? cairo_svg_surface_create(tmp.c_str(), options.width, options.height)
                                             : cairo_pdf_surface_create(tmp.c_str(), options.width, options.height);
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> guard(surface, cairo_surface_destroy);
    check(cairo_surface_status(surface), path);
    if (ext == ".pdf") {
      const std::string date = reproducible_date();
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, options.title.c_str());
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "flowfold bench report");
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, date.c_str());
      cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, date.c_str());
    } else {
      cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
    }
    cairo_t* cr = cairo_create(surface);
    draw(cr, series, options);
    const cairo_status_t status = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    check(status, path);
    check(cairo_surface_status(surface), path);
    guard.reset();  // closes the file
    if (ext == ".svg") normalise_svg_ids(tmp);
  });
}

}  // namespace flowfold::bench
