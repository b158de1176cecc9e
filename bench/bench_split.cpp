// `--oversize split` and glue tab counts on a real model (a program, not a timed test).
//   bench_split MODEL [--tabu S] [--height MM]... [--paper NAME]
// Unfolds MODEL with Tabu (S seconds at most, default 30), then prints
//   - at fit-to-page: pages, tabs kept at full height / shrunk / dropped;
//   - per --height (default 200): the parts each split strategy makes (compact, bottom-up smallest-first, bottom-up
//     largest-first, BFS chunks) and the lower bound ceil(area / page area), then the layout with
//     --oversize split, tile and shrink: pages, pieces, tabs kept / shrunk / dropped, seconds; each layout
//     also with the first version's tab placement ("v1", TabPlacement::FirstFit) on the same net;
//   - pages and fill of skyline against shelf packing, at fit, with split, and with every face its own piece.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "layout/geometry2d.h"
#include "layout/layout.h"
#include "layout/split.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/placement.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void report(const char* what, const Mesh& mesh, const Net& net, const LayoutOptions& o) {
  const double t0 = now();
  const Sheets s = layout_sheets(mesh, net, o);
  const double t1 = now();
  int tiled = 0;
  for (const Page& p : s.pages) tiled += p.tiled;
  const int tabs = s.cut_pairs - s.tabs_dropped;  // --tabs one: one tab per pair unless dropped
  std::printf("  %-10s pages %3zu (tiled %3d)  pieces %4zu  scale %8.3f  cut pairs %5d  tabs full %5d  shrunk %5d  "
              "dropped %5d (slits %4d)  %.2f s\n",
              what, s.pages.size(), tiled, s.pieces.size(), s.scale, s.cut_pairs, tabs - s.tabs_shrunk, s.tabs_shrunk,
              s.tabs_dropped, s.tabs_dropped_slits, t1 - t0);
}

/// Pages and fill (pieces' boxes over the pages' printable area less the footer) for skyline and shelf packing.
void packing(const char* what, const Mesh& mesh, const Net& net, LayoutOptions o) {
  std::printf("  %-10s packing:", what);
  for (const auto& [mode, name] : {std::pair{Packing::Skyline, "skyline"}, std::pair{Packing::Shelf, "shelf"},
                                   std::pair{Packing::Fewest, "fewest"}}) {
    o.packing = mode;
    const double t0 = now();
    const Sheets s = layout_sheets(mesh, net, o);
    const double t1 = now();
    double boxes = 0, paper = 0;
    for (const PlacedPiece& p : s.pieces) boxes += p.width * p.height;
    for (const Page& p : s.pages) paper += p.printable.width() * (p.printable.height() - 6);
    std::printf("  %s %3zu pages, fill %.3f (%.2f s)", name, s.pages.size(), boxes / paper, t1 - t0);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::string model, paper = "a4";
  double tabu_s = 30;
  std::vector<double> heights;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--tabu") && i + 1 < argc) tabu_s = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--height") && i + 1 < argc) heights.push_back(std::atof(argv[++i]));
    else if (!std::strcmp(argv[i], "--paper") && i + 1 < argc) paper = argv[++i];
    else model = argv[i];
  }
  if (model.empty()) {
    std::fprintf(stderr, "usage: bench_split MODEL [--tabu S] [--height MM]... [--paper NAME]\n");
    return 2;
  }
  if (heights.empty()) heights = {200};
  try {
    const Mesh mesh = load_valid_mesh(model);
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    TabuOptions to = fast_tabu_options();
    to.time_limit = tabu_s;
    const Net net = tabu_unfold(mesh, topo, to).net;
    std::printf("%s: %d faces, %zu pieces, %d overlaps\n", model.c_str(), mesh.num_faces(), net.pieces.size(),
                net.overlaps);
    LayoutOptions o;
    o.paper = parse_paper(paper);
    report("fit", mesh, net, o);
    o.tab_placement = TabPlacement::FirstFit;
    report("fit v1", mesh, net, o);
    o.tab_placement = TabPlacement::Search;
    packing("fit", mesh, net, o);
    const BoundingBox bb = bounding_box(mesh.positions);
    for (double h : heights) {
      std::printf("height %.0f mm:\n", h);
      // The same target layout_sheets splits for: the printable area below the footer, room for tabs.
      SplitOptions so;
      so.width = o.paper.width - 2 * o.margin;
      so.height = o.paper.height - 2 * o.margin - 6;
      so.scale = h / (bb.max.y() - bb.min.y()) / net.scale;
      so.pad = o.tab_width + 0.5;
      double area = 0;
      for (const auto& c : net.corners)
        area += 0.5 * std::abs(cross2(c[0], c[1], c[2]));
      area *= so.scale * so.scale;
      std::printf("  parts: lower bound %d (face area / printable area)", static_cast<int>(std::ceil(area / (so.width * so.height))));
      const std::pair<SplitStrategy, const char*> strategies[] = {{SplitStrategy::Compact, "compact"},
                                                                  {SplitStrategy::BottomUp, "bottom-up"},
                                                                  {SplitStrategy::BottomUpLargestFirst, "bottom-up largest-first"},
                                                                  {SplitStrategy::BfsChunks, "bfs-chunks"}};
      for (const auto& [strategy, name] : strategies) {
        so.strategy = strategy;
        const double t0 = now();
        const SplitResult r = split_net(net, so);
        const double seconds = now() - t0;
        std::vector<double> c;  // outline / sqrt(area) of the parts of split pieces
        std::vector<int> parts(net.pieces.size(), 0);
        for (int src : r.source) ++parts[src];
        for (size_t i = 0; i < r.net.pieces.size(); ++i)
          if (parts[r.source[i]] > 1) c.push_back(part_compactness(r.net, r.net.pieces[i], so.scale));
        std::sort(c.begin(), c.end());
        std::printf(", %s %zu (compactness median %.2f, %.2f s)", name, r.net.pieces.size(),
                    c.empty() ? 0.0 : c[c.size() / 2], seconds);
      }
      std::printf("\n");
      LayoutOptions e = o;
      e.size_mode = SizeMode::Height;
      e.size = h;
      for (const auto& [mode, name] : {std::pair{Oversize::Split, "split"}, std::pair{Oversize::Tile, "tile"},
                                       std::pair{Oversize::Shrink, "shrink"}}) {
        e.oversize = mode;
        e.tab_placement = TabPlacement::Search;
        report(name, mesh, net, e);
        e.tab_placement = TabPlacement::FirstFit;
        report((std::string(name) + " v1").c_str(), mesh, net, e);
        e.tab_placement = TabPlacement::Search;
        if (mode == Oversize::Split) packing(name, mesh, net, e);
      }
      // A packing workload: every face its own piece, no tabs.
      const Net faces = make_net(mesh, topo, std::vector<int>(mesh.num_faces(), -1));
      e.tabs = TabMode::None;
      packing("faces", mesh, faces, e);
      e.tabs = TabMode::One;
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "bench_split: %s\n", ex.what());
    return 1;
  }
  return 0;
}
