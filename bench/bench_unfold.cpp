// Benchmark of Tabu Unfolding (not a timed test): generated meshes at several sizes, several seeds, plain
// Tabu (the paper's) against our defaults (fast_tabu_options) in the same run. Every reported success is a
// net verified by check_net (brute-force overlap count, lengths, orientation, hinges).
//   bench_unfold [--quick] [--seeds N] [--time-limit S] [--mesh icosphere|bumpy|spiky|torus|hand|genus4] [--faces N] [--variant plain|fast|fast-bottom-up|fast-v1|fast-v2|plain-order|fast-nostall|fast-nofan|fast-norestart|fast-sK|fast-wK|fast-tK|fast-noswap|fast-across|fast-sweep|fast-noalt|fast-noml|fast-mlK|fast-nofp|fast-fpK|fast-swap-D|fast-swapp-D|fast-ncK|fast-WK|both|all|new|order|A,B,...] [--progress]
//                [--model FILE]... (real models instead of the generated ones)
// K/D are numbers: fast-sK stall factor, fast-wK worsen limit, fast-tK start trials, fast-swap(p)-D swap depth,
// fast-ncK neutral_side_limit (fast: 500), fast-WK side_limit_delta (fast: 2; fast-W0 as before session 6).
// Prints a Markdown table: mesh, faces, variant, successes/seeds, median seconds and iterations (successes only).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "mesh/generators.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/hard_meshes.h"
#include "unfold/net_check.h"
#include "unfold/tabu.h"

using namespace flowfold;

namespace {

struct Case {
  std::string name;
  Mesh mesh;
};

int subdivisions_for(int faces) {
  int s = 0;
  while (20 * (1 << (2 * (s + 1))) <= faces * 2 && s < 7) ++s;  // nearest 20·4^s
  return s;
}

Mesh make_case(const std::string& name, int faces) {
  const int s = subdivisions_for(faces);
  if (name == "icosphere") return make_icosphere(s);
  if (name == "spiky") return make_spiky_sphere(s, 0.3, 1.0, 7);
  if (name == "bumpy") return make_bumpy_sphere(s, 0.35, 6.0);
  if (name == "hand") return make_hand(1);      // fixed size (--faces ignored)
  if (name == "genus4") return make_genus4_plate();
  if (name == "torus") {
    const int nu = std::max(6, static_cast<int>(std::sqrt(faces / 2.0 * 3.0)));
    const int nv = std::max(3, faces / 2 / nu);
    return make_torus(2.0, 0.7, nu, nv);
  }
  std::fprintf(stderr, "unknown mesh %s\n", name.c_str());
  std::exit(2);
}

// Variants that switch one of fast's later additions off, so each is measured against the one before.
//   fast-v1: fast as of commit 6b3488b (greedy start + cheap_first), rebuilding the preorder every iteration.
//   fast-v2: fast-v1 + skip_hopeless + root_at_partner (commit e24d3b1), still rebuilding the preorder.
//   fast-nofan: fast-v2 without the O(n) preorder rebuild (same moves as fast-v2).
//   fast-norestart: fast-nofan + fan_moves (improving moves at the faces around the vertices f shares with its partner).
//   fast:    fast-norestart + restart_factor 1 (fresh start trees for the overlapping pieces after n iterations without a new best).
// plain-order: plain rebuilding the preorder (plain as of commit 6b3488b; same moves as plain).
// Whether `variant` is `prefix` followed by a number (fast-s200), and that number. A digit must follow, so
// fast-swap, fast-steepest and fast-nostall are not read as fast-s with 0.
bool numbered(const std::string& variant, const char* prefix, long& value) {
  const size_t n = std::strlen(prefix);
  if (variant.compare(0, n, prefix) != 0 || variant.size() <= n || !std::isdigit(static_cast<unsigned char>(variant[n])))
    return false;
  value = std::atol(variant.c_str() + n);
  return true;
}

void apply_variant(const std::string& variant, TabuOptions& opt) {
  if (variant == "fast-bottom-up" || variant == "fast-v1" || variant == "fast-v2" || variant == "plain-order")
    opt.rebuild_order = true;
  if (variant == "fast-bottom-up" || variant == "fast-v1") opt.root_at_partner = false;
  long k = 0;  // the number of a numbered variant (fast-p50, fast-s200, ...)
  if (numbered(variant, "fast-p", k)) opt.partner_percent = static_cast<int>(k);
  if (variant == "fast-bottom-up") opt.cheap_first = false;
  if (variant == "fast-nostall") opt.stall_factor = 0;
  if (variant == "fast-norestart" || variant == "fast-nofan" || variant == "fast-v1" || variant == "fast-v2" ||
      variant == "fast-bottom-up")
    opt.restart_factor = 0;
  if (variant == "fast-nofan" || variant == "fast-v1" || variant == "fast-v2" || variant == "fast-bottom-up") opt.fan_moves = false;
  if (numbered(variant, "fast-w", k)) opt.worsen_limit = static_cast<int>(k);
  if (numbered(variant, "fast-s", k)) opt.stall_factor = k;
  if (variant == "fast-bottom-up" || variant == "fast-v1") opt.skip_hopeless = false;
  if (numbered(variant, "fast-t", k)) opt.start_trials = static_cast<int>(k);
  if (variant == "fast-steepest") opt.start = StartTree::kSteepestEdge;
  if (variant == "fast-noswap") opt.swap_moves = false;
  // The greedy orders are measured as they grow (fast-across is fast before session 6): no multilevel start.
  if (variant == "fast-across" || variant == "fast-sweep" || variant == "fast-noalt") {
    opt.alternate_order = false;
    opt.multilevel_min_faces = 0;
  }
  if (variant == "fast-noml") opt.multilevel_min_faces = 0;
  if (numbered(variant, "fast-ml", k)) opt.multilevel_min_faces = k;
  if (variant == "fast-nofp") opt.first_pass_delta = -1;
  if (numbered(variant, "fast-fp", k)) opt.first_pass_delta = static_cast<int>(k);
  if (variant == "fast-across") opt.greedy_order = GreedyOrder::kAcross;  // fast before session 6
  if (variant == "fast-sweep") opt.greedy_order = GreedyOrder::kSweep;
  if (numbered(variant, "fast-W", k)) opt.side_limit_delta = static_cast<int>(k);
  if (numbered(variant, "fast-nc", k)) opt.neutral_side_limit = k;
  if (variant.rfind("fast-swap", 0) == 0) {  // fast-swap, fast-swap-D (depth), fast-swapp-D (cuts on the climb only), any size
    opt.swap_moves = true;
    opt.swap_max_faces = 0;
    opt.swap_on_path = variant.rfind("fast-swapp", 0) == 0;
    const size_t at = opt.swap_on_path ? 11 : 10;
    if (variant.size() > at) opt.swap_depth = std::atoi(variant.c_str() + at);
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5;
  double time_limit = 60.0;
  std::vector<std::string> meshes{"icosphere", "bumpy", "spiky", "torus"};
  std::vector<int> sizes{100, 500, 2000, 10000, 20000};
  std::vector<std::string> variants{"plain", "fast"};
  std::vector<std::string> models;  // real model files, run as they are
  int climb = -1;
  long restart = -1;
  bool progress = false;  // --progress: the overlaps left, about once a second, on stderr
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) std::exit(2);
      return argv[++i];
    };
    if (a == "--quick") {
      seeds = 3, sizes = {100, 500, 2000}, time_limit = 10.0;
    } else if (a == "--seeds") {
      seeds = std::atoi(next().c_str());
    } else if (a == "--time-limit") {
      time_limit = std::atof(next().c_str());
    } else if (a == "--mesh") {
      meshes = {next()};
    } else if (a == "--faces") {
      sizes = {std::atoi(next().c_str())};
    } else if (a == "--model") {
      models.push_back(next());
    } else if (a == "--climb") {
      climb = std::atoi(next().c_str());
    } else if (a == "--progress") {
      progress = true;
    } else if (a == "--restart") {
      restart = std::atol(next().c_str());
    } else if (a == "--variant") {
      const std::string v = next();
      if (v.find(',') != std::string::npos) {  // a list: plain,fast-v2,fast
        variants.clear();
        size_t from = 0;
        for (size_t to; (to = v.find(',', from)) != std::string::npos; from = to + 1)
          variants.push_back(v.substr(from, to - from));
        variants.push_back(v.substr(from));
        continue;
      }
      variants = v == "both"  ? std::vector<std::string>{"plain", "fast"}
                 : v == "all" ? std::vector<std::string>{"plain", "fast-bottom-up", "fast-v1", "fast"}
                 : v == "new" ? std::vector<std::string>{"fast-v1", "fast-v2", "fast"}
                 : v == "order" ? std::vector<std::string>{"fast-v2", "fast"}
                              : std::vector<std::string>{v};
    } else {
      std::fprintf(stderr, "usage: bench_unfold [--quick] [--seeds N] [--time-limit S] [--mesh NAME] [--faces N] "
                           "[--variant plain|fast|fast-bottom-up|fast-v1|fast-v2|plain-order|fast-nostall|fast-nofan|fast-norestart|fast-sK|fast-wK|fast-tK|fast-noswap|fast-across|fast-sweep|fast-noalt|fast-noml|fast-mlK|fast-nofp|fast-fpK|fast-swap-D|fast-swapp-D|fast-ncK|fast-WK|both|all|new|order|A,B,...] [--progress] [--model FILE]...\n");
      return 2;
    }
  }
  std::printf("| mesh | faces | variant | success | median s | median iterations | placed / iteration | initial overlaps | stalled | longest stall / faces |\n");
  std::printf("| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  std::vector<std::pair<std::string, int>> jobs;
  if (models.empty())
    for (const auto& name : meshes)
      for (int faces : name == "hand" || name == "genus4" ? std::vector<int>{1} : sizes) jobs.emplace_back(name, faces);
  else
    for (const auto& m : models) jobs.emplace_back(m, 0);
  for (const auto& [name, faces] : jobs) {
    {
      const Mesh mesh = faces > 0 ? make_case(name, faces) : load_valid_mesh(name);
      const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
      for (const auto& variant : variants) {
        std::vector<double> secs, iters, initial, placed;
        int ok = 0, stalled = 0;
        double stall_ratio = 0.0;  // longest stall / faces, most over the solved seeds
        for (int seed = 1; seed <= seeds; ++seed) {
          TabuOptions opt = variant == "plain" || variant == "plain-order" ? TabuOptions{} : fast_tabu_options();
          apply_variant(variant, opt);
          opt.seed = static_cast<std::uint64_t>(seed);
          opt.time_limit = time_limit;
          if (climb >= 0) opt.climb_limit = climb;
          if (restart >= 0) opt.restart_after = restart;
          int tick = 0;
          if (progress)
            opt.progress = [&tick](const std::string&, double fraction, const std::string& detail) {
              if (tick++ % 4 == 0) std::fprintf(stderr, "  %.2f %s\n", fraction, detail.c_str());
            };
          const TabuResult r = tabu_unfold(mesh, topo, opt);
          if (progress)
            std::fprintf(stderr, "  seed %d: %ld iterations, %ld worsening moves adding %ld overlaps (most %d), %ld swaps, %d restarts, %.1f s, %d left\n",
                         seed, r.iterations, r.worsening_moves, r.worsening_added, r.worst_move, r.swaps, r.restarts,
                         r.seconds, r.overlaps);
          const NetCheck check = check_net(mesh, topo, r.net);
          initial.push_back(r.initial_overlaps);
          stalled += r.stalled;
          if (!check.ok) {
            std::fprintf(stderr, "%s %d seed %d: net check failed: %s\n", name.c_str(), mesh.num_faces(), seed,
                         check.problems.empty() ? "?" : check.problems[0].c_str());
            continue;
          }
          if (r.overlap_free && check.overlaps == 0) {
            ++ok;
            secs.push_back(r.seconds);
            iters.push_back(static_cast<double>(r.iterations));
            placed.push_back(static_cast<double>(r.faces_placed) / std::max(1L, r.iterations));
            stall_ratio = std::max(stall_ratio, static_cast<double>(r.longest_stall) / mesh.num_faces());
          }
        }
        std::printf("| %s | %d | %s | %d/%d | %.3f | %.0f | %.0f | %.0f | %d | %.2f |\n", name.c_str(), mesh.num_faces(),
                    variant.c_str(), ok, seeds, median(secs), median(iters), median(placed), median(initial), stalled,
                    stall_ratio);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
