#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "bench/plot.h"
#include "bench/run_list.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace flowfold::bench {

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& v) {
  if (v.empty()) return kNaN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// Linear interpolation between order statistics (R's type 7).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double h = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

// Tabu has no reverse walk: no accumulated overlaps, no approximations.
bool is_tabu(const std::string& method) { return method == "tabu" || method == "tabu-plain"; }

CellStats stats_of(const std::string& method, int resolution, const std::vector<const BenchRow*>& rows) {
  CellStats c;
  c.method = method;
  c.resolution = resolution;
  c.runs = static_cast<int>(rows.size());
  std::vector<double> coverage, aspect, branching, height, time, overlaps, hausdorff;
  for (const BenchRow* r : rows) {
    if (r->outcome == Outcome::kFailed) continue;
    (r->outcome == Outcome::kNet ? c.nets : c.approximations)++;
    coverage.push_back(r->coverage);
    aspect.push_back(r->aspect_ratio);
    branching.push_back(r->branching);
    height.push_back(r->height);
    time.push_back(r->seconds);
    overlaps.push_back(static_cast<double>(r->accumulated_overlaps));
    if (r->outcome == Outcome::kApproximation) hausdorff.push_back(r->hausdorff);
  }
  c.success = c.runs ? double(c.nets) / c.runs : kNaN;
  c.success_approx = c.runs ? double(c.nets + c.approximations) / c.runs : kNaN;
  c.coverage = mean(coverage);
  c.aspect_ratio = mean(aspect);
  c.branching = mean(branching);
  c.height = mean(height);
  c.time_median = quantile(time, 0.5);
  c.time_q25 = quantile(time, 0.25);
  c.time_q75 = quantile(time, 0.75);
  c.overlaps_median = is_tabu(method) ? kNaN : quantile(overlaps, 0.5);
  c.hausdorff = mean(hausdorff);
  return c;
}

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

struct Figure {
  const char* name;
  const char* title;
  const char* y_label;
  double CellStats::*value;
  bool percent;
  bool band;         // 25-75 % quantile band (time)
  bool flows_only;   // no tabu line (no reverse walk)
};

const Figure kFigures[] = {
    {"coverage", "Mean coverage", "coverage", &CellStats::coverage, true, false, false},
    {"aspect_ratio", "Mean aspect ratio", "aspect ratio", &CellStats::aspect_ratio, false, false, false},
    {"branching", "Mean average branching factor", "branching factor", &CellStats::branching, false, false, false},
    {"success", "Success rate without approximation", "success", &CellStats::success, true, false, false},
    {"success_approx", "Success rate including approximations", "success", &CellStats::success_approx, true, false,
     false},
    {"time", "Median time (25-75% band)", "seconds", &CellStats::time_median, false, true, false},
    {"overlaps", "Median accumulated overlaps (reverse walk)", "overlaps", &CellStats::overlaps_median, false, false,
     true},
    {"hausdorff", "Mean relative Hausdorff distance of approximations", "Hausdorff / bbox diagonal",
     &CellStats::hausdorff, false, false, true},
};

}  // namespace

std::vector<CellStats> aggregate(const std::vector<BenchRow>& rows) {
  std::map<std::string, std::map<int, std::vector<const BenchRow*>>> cells;
  std::set<std::string> methods;
  for (const BenchRow& r : rows) {
    cells[r.method][r.resolution].push_back(&r);
    methods.insert(r.method);
  }
  std::vector<std::string> order;
  for (const std::string& m : bench_methods())
    if (methods.count(m)) order.push_back(m);
  for (const std::string& m : methods)
    if (std::find(order.begin(), order.end(), m) == order.end()) order.push_back(m);
  std::vector<CellStats> out;
  for (const std::string& m : order) {
    std::vector<const BenchRow*> all;
    for (const auto& [res, list] : cells[m]) {
      out.push_back(stats_of(m, res, list));
      all.insert(all.end(), list.begin(), list.end());
    }
    out.push_back(stats_of(m, 0, all));
  }
  return out;
}

std::string markdown_table(const std::vector<CellStats>& stats) {
  std::string t =
      "| method | faces | runs | success | success incl. approx. | median s | 25% s | 75% s | median acc. overlaps "
      "| coverage | aspect ratio | branching | tree height | rel. Hausdorff |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const CellStats& c : stats) {
    t += "| " + c.method + " | " + (c.resolution ? std::to_string(c.resolution) : std::string("all")) + " | " +
         std::to_string(c.runs) + " | " + fmt(100.0 * c.success, "%.1f%%") + " | " +
         fmt(100.0 * c.success_approx, "%.1f%%") + " | " + fmt(c.time_median, "%.3g") + " | " +
         fmt(c.time_q25, "%.3g") + " | " + fmt(c.time_q75, "%.3g") + " | " + fmt(c.overlaps_median, "%.1f") + " | " +
         fmt(100.0 * c.coverage, "%.1f%%") + " | " + fmt(c.aspect_ratio, "%.3f") + " | " + fmt(c.branching, "%.3f") +
         " | " + fmt(c.height, "%.1f") + " | " + fmt(c.hausdorff, "%.4f") + " |\n";
  }
  return t;
}

ReportSummary write_report(const std::string& results_dir, const std::string& out_dir) {
  const ResultsRead read = read_results(results_dir);
  if (read.rows.empty()) throw InputError(results_dir, "no bench results (results.jsonl missing or empty)");
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir, ec)) throw OutputError(out_dir, "cannot create the report folder");
  const std::vector<CellStats> stats = aggregate(read.rows);
  ReportSummary summary;

  std::set<std::string> models;
  for (const BenchRow& r : read.rows) models.insert(r.model);
  for (const Figure& fig : kFigures) {
    std::vector<PlotSeries> series;
    for (const CellStats& c : stats) {
      if (c.resolution == 0) continue;
      if (fig.flows_only && is_tabu(c.method)) continue;
      if (series.empty() || series.back().name != c.method) {
        series.push_back({c.method, {}, {}, {}, {}, -1});
        // The method's place among all methods of the results: the same colour in every figure.
        std::vector<std::string> methods;
        for (const CellStats& d : stats)
          if (methods.empty() || methods.back() != d.method) methods.push_back(d.method);
        series.back().colour =
            static_cast<int>(std::find(methods.begin(), methods.end(), c.method) - methods.begin());
      }
      PlotSeries& s = series.back();
      s.x.push_back(c.resolution);
      s.y.push_back(c.*fig.value);
      if (fig.band) {
        s.low.push_back(c.time_q25);
        s.high.push_back(c.time_q75);
      }
    }
    PlotOptions po;
    po.title = fig.title;
    po.y_label = fig.y_label;
    po.percent = fig.percent;
    for (const char* ext : {".svg", ".pdf"}) {
      const std::string name = std::string(fig.name) + ext;
      write_plot((fs::path(out_dir) / name).string(), series, po);
      summary.files.push_back(name);
    }
  }

  const std::string table = markdown_table(stats);
  std::string md = "# flowfold bench report\n\n" + std::to_string(read.rows.size()) + " runs, " +
                   std::to_string(models.size()) + " models, from `" + results_dir + "`.\n\n" + table;
  write_file_atomically((fs::path(out_dir) / "table.md").string(), md);
  summary.files.push_back("table.md");

  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>flowfold bench report</title>\n"
      "<style>body{font-family:sans-serif;margin:2em}img{max-width:48%;margin:0.5%}"
      "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
      "</style></head><body>\n<h1>flowfold bench report</h1>\n<p>" +
      std::to_string(read.rows.size()) + " runs, " + std::to_string(models.size()) + " models.</p>\n";
  for (const Figure& fig : kFigures)
    html += "<a href=\"" + std::string(fig.name) + ".pdf\"><img src=\"" + fig.name + ".svg\" alt=\"" + fig.title +
            "\"></a>\n";
  html += "<h2>Table</h2>\n<table>\n";
  // The Markdown table as HTML: header, then rows (the alignment row skipped).
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < table.size()) {
    const std::size_t end = table.find('\n', pos);
    const std::string line = table.substr(pos, end - pos);
    pos = end + 1;
    if (line_no++ == 1) continue;
    const char* cell = line_no == 1 ? "th" : "td";
    html += "<tr>";
    std::size_t a = 1;
    while (a < line.size()) {
      const std::size_t b = line.find('|', a);
      if (b == std::string::npos) break;
      std::string v = line.substr(a, b - a);
      v.erase(0, v.find_first_not_of(' '));
      v.erase(v.find_last_not_of(' ') + 1);
      html += std::string("<") + cell + ">" + html_escape(v) + "</" + cell + ">";
      a = b + 1;
    }
    html += "</tr>\n";
  }
  html += "</table>\n</body></html>\n";
  write_file_atomically((fs::path(out_dir) / "index.html").string(), html);
  summary.files.push_back("index.html");
  return summary;
}

}  // namespace flowfold::bench
