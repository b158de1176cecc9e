// Packing benchmark (a program, not a timed test): the same net laid out by each packer, at several sizes.
//   bench_packing MODEL [--faces N] [--heights 100,200,400] [--runs R] [--tabu S] [--decimated OUT.obj]
// The model is decimated to N faces (as `flowfold decimate --faces N`, features kept; default: no
// decimation), unfolded once by the main job's policy (seeded, S seconds, default 10), then laid out A4 with
// `--oversize split` at each height by the skyline, shelf and nesting packers and by the default (the fewest
// pages of the three). Per packer: pages, paper use (faces and tabs over the pages' printable area) and
// the layout's seconds (median of R runs, default 3); "whole-page" is the default without smaller parts
// (LayoutOptions::smaller_parts off), "no-last-page" the default without the last page's parts cut smaller
// (LayoutOptions::split_last_page off), "bottom-up" the default on the previous split rule's whole-page parts.
// `--packers default,nest` lays out with those packers only (quicker measurements while working).
// `--decimated` writes the decimated model, so that
// other tools (bench/blender_paper_model.py) can lay out the very same faces. `--pdf DIR` writes the default
// packer's layouts, with the compact and the bottom-up split, as DIR/HEIGHTmm-default.pdf, -bottom-up.pdf.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "approx/policy.h"
#include "layout/layout.h"
#include "layout/split.h"
#include "mesh/decimate.h"
#include "mesh/obj_writer.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "render/render.h"

using namespace flowfold;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return std::abs(a) / 2;
}

/// Faces and tabs (the paper a piece takes) over the printable area of all pages.
double paper_use(const Sheets& sheets, double margin) {
  double ink = 0, printable = 0;
  for (const Page& page : sheets.pages) {
    for (const auto& f : page.faces) ink += polygon_area({f[0], f[1], f[2]});
    for (const Tab& t : page.tabs) ink += polygon_area(t.polygon);
    printable += (page.width - 2 * margin) * (page.height - 2 * margin);
  }
  return printable > 0 ? ink / printable : 0;
}

/// Outline over sqrt(area) of all the parts of the pieces that were split, together: Σ outline / sqrt(Σ area)
/// (0 when none was), the cutter's path per size, at the layout's scale. For the parts of the first split
/// layout_sheets makes (parts split again for their tabs are not in it). A mean of per-part ratios would
/// favour many small parts: a net's outline grows with its faces, its sqrt(area) with their square root.
double split_outline_ratio(const Mesh& mesh, const Net& net, const Sheets& sheets, const LayoutOptions& o) {
  SplitOptions so;
  so.width = o.paper.width - 2 * o.margin;
  so.height = o.paper.height - 2 * o.margin - 6;
  so.scale = sheets.scale / net.scale;
  so.pad = o.tab_width + 0.5;
  so.strategy = o.split;
  so.faces = &mesh.faces;
  so.positions = net.positions.empty() ? &mesh.positions : &net.positions;
  const SplitResult r = split_net(net, so);
  std::vector<int> parts(net.pieces.size(), 0);
  for (int s : r.source) ++parts[s];
  double outline = 0, area = 0;
  for (size_t i = 0; i < r.net.pieces.size(); ++i) {
    if (parts[r.source[i]] < 2) continue;
    double a = 0;
    for (int f : r.net.pieces[i].faces) {
      const auto& c = r.net.corners[f];
      a += polygon_area({c[0] * so.scale, c[1] * so.scale, c[2] * so.scale});
    }
    outline += part_compactness(r.net, r.net.pieces[i], so.scale) * std::sqrt(a);
    area += a;
  }
  return area > 0 ? outline / std::sqrt(area) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, decimated_out, pdf_dir, only;
  int faces = 0, runs = 3;
  double tabu_s = 10;
  std::vector<double> heights = {100, 200, 400};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--faces") && i + 1 < argc) faces = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--tabu") && i + 1 < argc) tabu_s = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--decimated") && i + 1 < argc) decimated_out = argv[++i];
    else if (!std::strcmp(argv[i], "--pdf") && i + 1 < argc) pdf_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--packers") && i + 1 < argc) only = "," + std::string(argv[++i]) + ",";
    else if (!std::strcmp(argv[i], "--heights") && i + 1 < argc) {
      heights.clear();
      std::stringstream list(argv[++i]);
      for (std::string h; std::getline(list, h, ',');) heights.push_back(std::stod(h));
    } else model = argv[i];
  }
  if (model.empty()) {
    std::fprintf(stderr, "usage: bench_packing MODEL [--faces N] [--heights 100,200,400] [--runs R] [--tabu S] "
                         "[--decimated OUT.obj] [--pdf DIR] [--packers A,B]\n");
    return 2;
  }
  try {
    Mesh mesh = load_valid_mesh(model);
    if (faces > 0 && faces < mesh.num_faces()) {
      DecimateOptions d;
      d.target_faces = faces;
      d.keep_features = true;
      d.best_effort = true;
      mesh = decimate_mesh(mesh, d);
    }
    if (!decimated_out.empty()) write_obj(decimated_out, mesh);
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    UnfoldPolicyOptions po;
    po.tabu.time_limit = tabu_s;
    const double t0 = now();
    const UnfoldOutcome unfolded = unfold_mesh(mesh, topo, po);
    std::printf("%s: %d faces, %zu pieces, unfolded in %.1f s\n", model.c_str(), mesh.num_faces(),
                unfolded.net.pieces.size(), now() - t0);
    struct Packer {
      Packing packing;
      SplitStrategy split;
      const char* name;
    };
    // The last two: the default packer with parts of a whole page (the baseline of smaller parts), and with
    // the previous split rule (the baseline of the compact split).
    const Packer packers[] = {{Packing::Skyline, SplitStrategy::Compact, "skyline"},
                              {Packing::Shelf, SplitStrategy::Compact, "shelf"},
                              {Packing::Nest, SplitStrategy::Compact, "nest"},
                              {Packing::Fewest, SplitStrategy::Compact, "default"},
                              {Packing::Fewest, SplitStrategy::Compact, "no-last-page"},
                              {Packing::Fewest, SplitStrategy::Compact, "whole-page"},
                              {Packing::Fewest, SplitStrategy::BottomUp, "bottom-up"}};
    for (const double height : heights) {
      std::printf("  height %4.0f mm:", height);
      for (const auto& [packing, split, name] : packers) {
        if (!only.empty() && only.find("," + std::string(name) + ",") == std::string::npos) continue;
        LayoutOptions o;
        o.size_mode = SizeMode::Height;
        o.size = height;
        o.oversize = Oversize::Split;
        o.packing = packing;
        o.split = split;
        // The baselines: parts of a whole page only (LayoutOptions::smaller_parts off).
        o.smaller_parts = std::strcmp(name, "default") == 0 || std::strcmp(name, "no-last-page") == 0 ||
                          packing != Packing::Fewest;
        // The baseline of the last page's parts cut smaller (LayoutOptions::split_last_page off).
        o.split_last_page = std::strcmp(name, "no-last-page") != 0;
        std::vector<double> seconds;
        Sheets sheets;
        for (int r = 0; r < runs; ++r) {
          const double a = now();
          sheets = layout_sheets(mesh, unfolded.net, o);
          seconds.push_back(now() - a);
        }
        std::sort(seconds.begin(), seconds.end());
        if (!pdf_dir.empty() && packing == Packing::Fewest)
          render_sheets(sheets, Profile{}, pdf_dir + "/" + std::to_string(static_cast<int>(height)) + "mm-" + name + ".pdf");
        std::printf("  %s %zu pages %.0f%% %.2f s (%zu parts, outline %.1f);", name, sheets.pages.size(),
                    100 * paper_use(sheets, o.margin), seconds[seconds.size() / 2], sheets.pieces.size(),
                    split_outline_ratio(mesh, unfolded.net, sheets, o));
      }
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_packing: %s\n", e.what());
    return 1;
  }
  return 0;
}
