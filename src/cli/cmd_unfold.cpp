// `flowfold unfold MODEL [-o OUT.pdf|.svg|.png] [--net-json NET.json] [--approx-mesh OUT.obj] [options]`, also the
// main job `flowfold MODEL -o OUT.pdf`: unfold a model by the chosen route (docs/cli.md, "unfold") and write the
// net, the approximated shape and the cutting sheets.
// Exit 0 when every piece is overlap-free, 5 (kExitIncomplete) when overlaps are left (outputs still written) or
// an explicitly chosen flow found no net (nothing written).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>

#include "approx/hausdorff.h"
#include "approx/simplify_outcome.h"
#include "cli/command.h"
#include "cli/face_budget.h"
#include "cli/layout_options.h"
#include "cli/output_path.h"
#include "cli/unfold_options.h"
#include "core/clock.h"
#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/obj_writer.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/cut_figures.h"
#include "unfold/net_json.h"
#include "unfold/slit_split.h"
#include "core/output_paths.h"

namespace flowfold::cli {

namespace {

struct UnfoldArgs {
  std::string path;
  std::string out;
  std::string net_json;
  std::string approx_mesh;
  double weld_tolerance = LoadOptions{}.weld_tolerance;
  UnfoldCliOptions unfold;
  LayoutCliOptions layout;
  FaceBudgetOptions faces;
};

// A progress line on a terminal, only once the run has taken more than a second; cleared at the end.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), t0_(Clock::now()) {}
  ~ProgressLine() { clear(); }
  ProgressCallback callback() {
    if (!enabled_) return {};
    return [this](const std::string& stage, double fraction, const std::string& detail) {
      const double s = seconds_since(t0_);
      if (s < 1.0) return;
      shown_ = true;
      if (fraction >= 0)
        std::fprintf(stderr, "\r\033[K%s: %s, %.0f%%, %.1f s", stage.c_str(), detail.c_str(),
                     100.0 * std::min(fraction, 1.0), s);
      else
        std::fprintf(stderr, "\r\033[K%s: %s, %.1f s", stage.c_str(), detail.c_str(), s);
      std::fflush(stderr);
    };
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
  Clock::time_point t0_;
};

// How Tabu's pieces were finished, e.g. "40 by Tabu, 3 by ccf2 (1 approximated), 2 segmented into 7": Tabu
// first, then the other routes in order of first use, so the line is the same for the same run.
std::string piece_tally(const std::vector<PieceOutcome>& pieces) {
  struct Count {
    std::string route;
    int pieces = 0, approximated = 0, segments = 0;
  };
  std::vector<Count> counts = {{"tabu"}};
  int overlapping = 0;
  for (const PieceOutcome& p : pieces) {
    if (!p.overlap_free) {
      ++overlapping;
      continue;
    }
    auto it = std::find_if(counts.begin(), counts.end(), [&](const Count& c) { return c.route == p.route; });
    if (it == counts.end()) it = counts.insert(counts.end(), Count{p.route});
    ++it->pieces;
    it->approximated += p.approximated;
    it->segments += p.segments;
  }
  std::string out;
  for (const Count& c : counts) {
    if (c.pieces == 0) continue;  // Tabu when it finished none
    if (!out.empty()) out += ", ";
    out += std::to_string(c.pieces);
    if (c.route == "segmentation") {
      out += " segmented";
      if (c.segments > 0) out += " into " + std::to_string(c.segments);
    } else {
      out += " by " + std::string(c.route == "tabu" ? "Tabu" : c.route);
      if (c.approximated > 0) out += " (" + std::to_string(c.approximated) + " approximated)";
    }
  }
  if (overlapping > 0) out += (out.empty() ? "" : ", ") + std::to_string(overlapping) + " left with overlaps";
  return out;
}

// How far the unfolded shape may be from the model, in model units: the Hausdorff distances are relative to
// the diagonal of the model (or of a piece, which is no larger), so this is an upper bound. 0 when exact.
double approximation_deviation(const Mesh& mesh, const UnfoldOutcome& r) {
  bool any = r.approximated;
  double relative = r.approximated ? r.hausdorff : 0.0;
  for (const PieceOutcome& p : r.pieces)
    if (p.approximated) any = true, relative = std::max(relative, p.hausdorff);
  if (!any) return 0.0;
  // An approximation at distance 0 is still not the model's own net: say so with a tiny, non-zero figure.
  return std::max(relative, 1e-9) * bounding_box(mesh.positions).diagonal();
}

std::string plural(long n, const std::string& word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

// "wrote cube.pdf (3 pages), net.json": every file the run wrote, the sheets with their pages.
std::string written_part(const SheetsWritten& sheets, const std::vector<std::string>& others) {
  std::string out;
  auto add = [&](const std::string& s) { out += (out.empty() ? "wrote " : ", ") + s; };
  // "4 pages, the last the assembly guide": a builder knows which page to print for reading.
  std::string pages = plural(sheets.pages, "page");
  if (sheets.guide_pages == 1) pages += sheets.pages == 1 ? ", the assembly guide" : ", the last the assembly guide";
  else if (sheets.guide_pages > 1) pages += ", the last " + std::to_string(sheets.guide_pages) + " the assembly guide";
  if (sheets.files.size() == 1) {
    add(sheets.files[0] + " (" + pages + ")");
  } else if (!sheets.files.empty()) {
    // One file per page (SVG, PNG), then any companion file (the print-and-cut SVG).
    const size_t per_page = std::min(sheets.files.size(), static_cast<size_t>(sheets.pages));
    add(per_page > 1 ? sheets.files[0] + " ... " + sheets.files[per_page - 1] + " (" + pages + ", one file each)"
                     : sheets.files[0] + " (" + pages + ")");
    for (size_t i = per_page; i < sheets.files.size(); ++i) add(sheets.files[i]);
  }
  for (const std::string& f : others) add(f);
  return out;
}

// The seams as a builder sees them (docs/cli.md): flat faces, glued edges, cuts across flat faces, cut length
// (in mm on the sheets when there are sheets, else in model units).
std::string seams_part(const Mesh& mesh, const UnfoldOutcome& r, double mm_per_unit) {
  const CutFigures seams = cut_figures(mesh, build_topology(mesh.num_vertices(), mesh.faces), r.net);
  char length[64];
  if (mm_per_unit > 0)
    std::snprintf(length, sizeof length, "cut length %.0f mm", seams.cut_length * mm_per_unit);
  else
    std::snprintf(length, sizeof length, "cut length %.4g", seams.cut_length);
  std::string out = plural(seams.flat_faces, "flat face") + ", " + plural(seams.glued_edges, "glued edge") + ", " +
                    plural(seams.flat_cuts, "flat cut") + ", " + length;
  if (r.flat_faces_cut > 0)
    out += " (" + plural(r.flat_faces_cut, "piece") + " with no net keeping its flat faces whole)";
  return out;
}

// A median printed edge within 1 % of --min-edge counts as reaching it (the summary prints one decimal).
bool reaches_min_edge(double printed, double min_edge) { return printed >= 0.99 * min_edge; }

// "printed 1.8 x larger than one page holds": what enlarge_to_min_edge did, for the summary and the title block.
std::string enlarged_text(double enlarged) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "printed %.1f x larger than one page holds", enlarged);
  return buf;
}

// The model's bounding-box extent (model units), what a size option measures.
Vec3 extent(const Mesh& mesh) { return bounding_box(mesh.positions).extent(); }

// The one line at the end of a run, built as "; "-separated parts so a figure is one more part: pieces, how
// they were made, the worst distance, time, the files written.
void print_summary(const std::string& path, const Mesh& mesh, const UnfoldOutcome& r, const FaceBudgetReport& budget,
                   const std::string& flattened, double min_edge, double enlarged, const SheetsWritten& sheets,
                   const std::string& written, const LayoutOptions& layout) {
  std::vector<std::string> parts;
  const size_t pieces = r.net.pieces.size();
  std::string head = std::to_string(mesh.num_faces()) + " faces, " + plural(static_cast<long>(pieces), "piece") + ", " +
                     plural(r.net.overlaps, "overlap") + " left, route " + r.net.method;
  if (r.approximated) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " (approximation: step %d of %d, Hausdorff %.4g of the diagonal)", r.step, r.steps,
                  r.hausdorff);
    head += buf;
  }
  parts.push_back(head);
  const bool all_tabu = std::all_of(r.pieces.begin(), r.pieces.end(),
                                    [](const PieceOutcome& p) { return p.route == "tabu" && p.overlap_free; });
  if (r.pieces.size() > 1 || !all_tabu) {
    parts.push_back("Tabu's " + plural(static_cast<long>(r.pieces.size()), "piece") + ": " + piece_tally(r.pieces));
    double worst = -1.0;
    for (const PieceOutcome& p : r.pieces)
      if (p.approximated) worst = std::max(worst, p.hausdorff);
    if (worst >= 0.0 && r.pieces.size() > 1) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "worst piece Hausdorff %.4g of its diagonal", worst);
      parts.push_back(buf);
    }
  }
  parts.push_back(seams_part(mesh, r, sheets.scale));
  char time[64];
  std::snprintf(time, sizeof time, "%ld iterations, %.2f s", r.iterations, r.seconds);
  parts.push_back(time);
  if (!flattened.empty()) parts.push_back(flattened + " (--flat-below 0 folds them)");
  if (budget.decimated) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " in %.2f s", budget.seconds);
    const std::string cleaned = budget.cleanup.summary();
    const std::string detail = enlarged > 0 ? "" : more_detail(budget, layout, extent(mesh), sheets.scale);
    parts.push_back("decimated from " + grouped(budget.from) + " to " + grouped(budget.to) + " faces" + buf +
                    (cleaned.empty() ? "" : " after it " + cleaned) +
                    (detail.empty() ? "" : " (" + detail + ", --faces all keeps every face)"));
  }
  if (sheets.scale > 0) {
    char buf[160];
    const double printed = median_edge_length(mesh) * sheets.scale;
    std::snprintf(buf, sizeof buf, "median printed edge %.1f mm", printed);
    parts.push_back(buf);
    if (enlarged > 0) {
      std::snprintf(buf, sizeof buf, " to reach --min-edge %.0f mm", min_edge);
      parts.push_back(enlarged_text(enlarged) + buf);
    }
    if (budget.decimated && !reaches_min_edge(printed, min_edge)) {
      std::snprintf(buf, sizeof buf, "below --min-edge %.0f mm even decimated (%s): give a larger size", min_edge,
                    budget.floored ? "small parts or kept edges" : "each net fits the page at another scale");
      parts.push_back(buf);
    }
  }
  if (sheets.pen_up_mm >= 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "pen-up travel %.2f m", sheets.pen_up_mm / 1000);
    parts.push_back(buf);
  }
  if (!written.empty()) parts.push_back(written);
  std::string line = "flowfold: " + path + ": ";
  for (size_t i = 0; i < parts.size(); ++i) line += (i ? "; " : "") + parts[i];
  std::fprintf(stderr, "%s\n", line.c_str());
}

// A decimated model whose median printed edge is this many times --min-edge lost detail it could keep.
constexpr double kOvershoot = 1.3;

// What every round of a job starts from: the model as loaded (thin parts flattened), the options, and the
// title block's notes on what was done to the model before any round.
struct Job {
  const Mesh& loaded;
  const UnfoldArgs& args;
  const UnfoldPolicyOptions& options;
  const SheetPlan& plan;
  bool budget_applies = false;
  std::vector<std::string> notes;
};

// One pass of the job: the face budget, the unfold, the layout (not yet written).
struct Run {
  Mesh mesh;
  UnfoldOutcome result;
  FaceBudgetReport budget;
  Sheets sheets;
  double enlarged = 0;  ///< > 0: laid out at this many times the page-fitting scale to reach --min-edge
  std::vector<std::string> job_notes;  ///< Job::notes, first on the title block
  /// What the job did to the net beyond the layout (the approximation stopped by its clock, slits cut open):
  /// warned on every layout of the run.
  std::vector<std::string> warnings;
  bool trial = false;                  ///< `sheets` packed by boxes only, to be compared (Layout::Trial)
};

// The title block's notes for `run`: what was done to the model, what decimation and enlarging did. The
// decimation's note names a size for more detail at the scale the layout finds (`at_scale`): fitted to the
// page, the scale the decimation assumed is an estimate (openscad's wing: 0.39 where the layout found 0.86).
struct RoundNotes {
  std::vector<std::string> fixed;
  std::vector<ScaledNote> at_scale;
};
RoundNotes round_notes(const Run& run, const LayoutOptions& layout, double min_edge) {
  RoundNotes notes{run.job_notes, {}};
  if (run.budget.decimated) {
    const std::string head = "decimated from " + grouped(run.budget.from) + " to " + grouped(run.budget.to) +
                             " faces to be cut by hand" +
                             (run.budget.cleanup.changed() ? " (" + run.budget.cleanup.summary() + ")" : "");
    const std::string tail = ", --faces all keeps every face";
    if (run.enlarged > 0)
      notes.fixed.push_back(head + tail);
    else
      notes.at_scale.push_back([head, tail, budget = run.budget, layout, ext = extent(run.mesh)](double scale) {
        const std::string detail = more_detail(budget, layout, ext, scale);
        return head + (detail.empty() ? "" : "; more detail: " + detail) + tail;
      });
  }
  if (run.enlarged > 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, ", for edges of %.0f mm", min_edge);
    notes.fixed.push_back(enlarged_text(run.enlarged) + buf);
  }
  return notes;
}

// Rounds fitted to the page are compared by their scale, printed edges and tabs, which the packer does not
// change (fitted, no piece is split by page counts): each is packed by its pieces' boxes (a Trial), and the one
// the job writes laid out again as asked (nested by outlines by default). The 2CylinderEngine's rounds nested
// its 75 pieces each.
enum class Layout { Trial, Final };

void lay_out(Run& run, const SheetPlan& plan, const LayoutCliOptions& layout, double min_edge, Layout kind) {
  const RoundNotes notes = round_notes(run, plan.layout, min_edge);
  SheetPlan packed = plan;
  run.trial = kind == Layout::Trial && plan.layout.packing == Packing::Fewest;
  if (run.trial) packed.layout.packing = Packing::Skyline;
  run.sheets = lay_out_sheets(run.mesh, run.result.net, packed, layout, notes.fixed,
                              approximation_deviation(run.mesh, run.result), notes.at_scale);
  run.sheets.warnings.insert(run.sheets.warnings.end(), run.warnings.begin(), run.warnings.end());
}

// Glued edges with a tab that a sheet should reach (issue 18: 95 %): rounds below it are not taken for their
// detail when another reaches it, and slits are cut open only below it.
constexpr double kCoverageWanted = 0.95;

double tab_coverage(const Sheets& s) {
  return s.cut_pairs > 0 ? 1.0 - static_cast<double>(s.tabs_dropped) / s.cut_pairs : 1.0;
}

// The 3D length of a slit: the edge its two sides' faces share.
double slit_length(const Mesh& mesh, const SlitApex& slit) {
  const Triangle& a = mesh.faces[slit.face_a];
  const Triangle& b = mesh.faces[slit.face_b];
  for (int v : a)
    if (v != slit.vertex && std::find(b.begin(), b.end(), v) != b.end())
      return (mesh.positions[v] - mesh.positions[slit.vertex]).norm();
  return 0;
}

// The `count` longest of `slits` (the longest need glue most), in their order on a tie.
std::vector<SlitApex> longest_slits(const Mesh& mesh, const std::vector<SlitApex>& slits, size_t count) {
  std::vector<size_t> order(slits.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return slit_length(mesh, slits[i]) > slit_length(mesh, slits[j]); });
  std::vector<SlitApex> out;
  for (size_t i = 0; i < std::min(count, order.size()); ++i) out.push_back(slits[order[i]]);
  return out;
}

// Where taping the chosen run's slits would leave more than kCoverageWanted of its glued edges without a tab,
// parts its net at the longest of them, as many as reach it (each cut gives one tab back), or at all of them
// when those do not (unfold/slit_split.h), and lays it out again so that each side gets its tab. Every cut is
// one more piece to cut out: the icosphere at 93 % becomes 4 pieces at 95 %, not 12 at 100 %. Kept when fewer
// tabs are left out on no more pages; `plan` is then the plan the sheets were laid out by. Once, on the run the
// job writes (every round doing it cost res3 at 150 mm 43 s of nesting). Fitted to the page, at the scale the
// fit found: refitted, smaller pieces fit at a larger scale, which asked the rounds for more faces and more
// slits (the bunny went from 1 piece on 2 pages to 118 on 13).
void part_slits(Run& run, SheetPlan& plan, const LayoutCliOptions& layout, double min_edge) {
  if (!layout.split_slits() || run.sheets.slits.empty() || !(run.sheets.scale > 0) ||
      tab_coverage(run.sheets) >= kCoverageWanted)
    return;
  SheetPlan fixed = plan;
  if (plan.layout.size_mode == SizeMode::Fit) {
    fixed.layout.size_mode = SizeMode::Scale;
    fixed.layout.size = run.sheets.scale;
  }
  // Pages are compared as written: a layout split to fit its pages (Oversize::Split) splits by page counts.
  if (run.trial) lay_out(run, plan, layout, min_edge, Layout::Final);
  const Net taped_net = run.result.net;
  const Sheets taped = run.sheets;
  auto keep_taped = [&] {
    run.result.net = taped_net;
    run.sheets = taped;
  };
  const int allowed = static_cast<int>(std::floor((1 - kCoverageWanted) * taped.cut_pairs));
  const size_t enough = static_cast<size_t>(std::max(1, taped.tabs_dropped - allowed));
  auto cut_open = [&](size_t count) {
    run.result.net = taped_net;
    const int added = split_at_slits(run.result.net, run.mesh, longest_slits(run.mesh, taped.slits, count));
    if (added > 0) lay_out(run, fixed, layout, min_edge, Layout::Final);
    return added;
  };
  int added = cut_open(enough);
  if ((added == 0 || tab_coverage(run.sheets) < kCoverageWanted) && enough < taped.slits.size())
    added = cut_open(taped.slits.size());
  // A part may land where it crowds another's tabs; more pieces may take another page (shrunk to one page, the
  // icosphere at 400 mm went from 2 sheets to 3).
  if (added == 0 || run.sheets.tabs_dropped >= taped.tabs_dropped || run.sheets.pages.size() > taped.pages.size())
    return keep_taped();
  plan = fixed;
  run.warnings.push_back("cut " + std::to_string(added) + " slit(s) open into " + std::to_string(added) +
                         " more piece(s), so that both sides get a tab (--slits tape keeps them whole)");
  run.sheets.warnings.push_back(run.warnings.back());
}

Run run_once(const Job& job, DecimationSource& shared, const RoundRequest& request,
             const std::function<bool(const Mesh&)>& worth_unfolding = {}) {
  Run run;
  run.job_notes = job.notes;
  run.mesh = job.budget_applies
                 ? apply_face_budget(job.loaded, job.args.faces, job.plan.layout, run.budget, shared, request)
                 : job.loaded;
  if (worth_unfolding && !worth_unfolding(run.mesh)) return run;  // no net: not taken
  const Topology topo = build_topology(run.mesh.num_vertices(), run.mesh.faces);
  run.result = unfold_mesh(run.mesh, topo, job.options);
  if (job.args.unfold.simplify_to_unfold) {
    // Its budgets are iterations; --approx-time-limit (counted work) is only its safety net.
    SimplifyForUnfoldingOptions simplify;
    simplify.seed = job.args.unfold.seed;
    simplify.time_limit = job.args.unfold.approx_time_limit;
    simplify.round_max_iterations = job.args.unfold.step_max_iterations;
    simplify.progress = job.options.progress;
    const std::string clock_warning = simplify_split_outcome(run.mesh, run.result, simplify).clock_warning;
    if (!clock_warning.empty()) run.warnings.push_back(clock_warning + " (a larger --approx-time-limit avoids it)");
  }
  if (job.args.out.empty() || run.result.net.parent.empty()) return run;
  // Fitted to the page, the job compares rounds; at a given size, pieces are split to fit by page counts,
  // which the packer changes, and the first round is the one written but for a better one (better_round).
  lay_out(run, job.plan, job.args.layout, 0,
          job.plan.layout.size_mode == SizeMode::Fit ? Layout::Trial : Layout::Final);
  return run;
}

double printed_edge(const Run& r) { return median_edge_length(r.mesh) * r.sheets.scale; }

// A round that reached --min-edge by more than this factor kept less detail than it could: when another round
// fell short, the job tries the count between them.
constexpr double kNear = 1.12;

// The face count between the closest round short of --min-edge and the closest past it, when the one past it
// overshoots by more than kNear and the count is new; -1 when rounds bracket --min-edge but no new count is
// worth a round (the fitted scale jumps with each net: guessing again from it goes back and forth); 0 when
// they do not bracket it.
int count_between(const std::vector<Run>& rounds, double min_edge) {
  const Run* below = nullptr;
  const Run* above = nullptr;
  for (const Run& r : rounds) {
    const double e = printed_edge(r);
    if (e < min_edge && (!below || e > printed_edge(*below))) below = &r;
    if (e >= min_edge && (!above || e < printed_edge(*above))) above = &r;
  }
  if (!below || !above) return 0;
  if (printed_edge(*above) <= kNear * min_edge) return -1;
  const int n = interpolated_face_count(below->mesh.num_faces(), printed_edge(*below), above->mesh.num_faces(),
                                        printed_edge(*above), min_edge);
  for (const Run& r : rounds)
    if (n <= 0 || std::abs(r.mesh.num_faces() - n) <= 0.02 * n) return -1;
  return n;
}

// A round whose tab coverage is this much below the best round's lost more to its detail than it gained.
constexpr double kCoverageGiven = 0.10;

// The round to write. A new face count gives a new net and so a new fitted scale, which can swing back and
// forth, and more faces can mean fewer tabs that fit (thin faces, short edges kept as features): of the rounds
// that reached --min-edge, the most detailed whose tab coverage is within kCoverageGiven of the best of them
// (and at kCoverageWanted when one is). With none, the one with the longest printed edges times tab coverage:
// a round the decimater could not bring down to its count can be a few large faces among tiny ones stuck
// (the Stanford dragon at 75 000 faces: 88 faces, 4.7 mm, 42 % tabs, where the first round had 376 faces at
// 6.8 mm and 85 %).
Run choose_round(std::vector<Run> rounds, double min_edge) {
  double best = -1;
  auto reached = [&](const Run& r) { return printed_edge(r) >= min_edge; };
  for (const Run& r : rounds)
    if (reached(r)) best = std::max(best, tab_coverage(r.sheets));
  int chosen = 0;
  if (best >= 0) {
    const double floor = best >= kCoverageWanted ? std::max(best - kCoverageGiven, kCoverageWanted) : best - kCoverageGiven;
    chosen = -1;
    for (int i = 0; i < static_cast<int>(rounds.size()); ++i) {
      const Run& r = rounds[i];
      if (!reached(r) || tab_coverage(r.sheets) < floor) continue;
      if (chosen < 0 || r.mesh.num_faces() > rounds[chosen].mesh.num_faces()) chosen = i;
    }
  } else {
    auto worth = [](const Run& r) { return printed_edge(r) * tab_coverage(r.sheets); };
    for (int i = 1; i < static_cast<int>(rounds.size()); ++i)
      if (worth(rounds[i]) > worth(rounds[chosen])) chosen = i;
  }
  return std::move(rounds[chosen]);
}

// At most this many times the page-fitting scale (about nine times the pages) when enlarging.
constexpr double kMaxEnlarge = 3.0;

// Another round is taken when its Hausdorff distance to what the rounds decimate from is at most this many
// times the chosen round's, plus kCloseAbove of the diagonal, or within kHandAccuracy of the model on the sheet.
constexpr double kCloser = 1.25;
constexpr double kCloseAbove = 0.003;
// mm: a paper model cut and glued by hand is about this far from its net's shape anyway (card a third of a
// millimetre thick, each fold rounded), so a round this close to the model on the sheet is close enough
// (openscad's wing, 2.4 mm thick at the page's size: its 0.4–1.9 mm edges collapsed move it 1.0 mm).
constexpr double kHandAccuracy = 1.0;

// The round written may leave tabs out for two reasons a second decimation of its face count can remove
// (RoundRequest): sharp edges kept by the first tiers of --faces auto (bends over 60°, then 75°) keep short
// edges among large faces on a smooth model (assimp's Wuson: 93 % of the glued edges with a tab at 60°, 96.5 %
// keeping no bend); and a scan's tunnels and crumpled bits stay knots of tiny faces (the 75 000-face Stanford
// dragon: 85 %). Either is taken only when it gives more tabs, prints its edges as long (or can be printed
// larger to), and stays as close to the model: a CAD model's boxes fold into tetrahedra without their edges,
// and move far.
bool wants_tabs(const Run& run) { return run.budget.decimated && tab_coverage(run.sheets) < kCoverageWanted; }

// A second decimation is unfolded only when it has at most this share of the first's edges too short for a tab
// (an unfold of a model of many parts can take half a minute: assimp's regr01).
constexpr double kFewerShort = 0.7;

int edges_printed_under(const Mesh& mesh, double scale, double mm) {
  int n = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) n += (mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm() * scale < mm;
  return n;
}

// How many times larger enlarge_to_min_edge prints a fitted round whose median printed edge is `printed`: 1
// when it reaches --min-edge as the summary counts it ("printed 1.0 x larger" would say nothing), else what
// reaches it, kMaxEnlarge at most.
double enlarge_factor(double printed, double min_edge) {
  if (!(printed > 0) || reaches_min_edge(printed, min_edge)) return 1.0;
  return std::min(kMaxEnlarge, min_edge / printed);
}

// The scale `r` is printed at: fitted to the page (`enlargeable`), enlarged after (enlarge_to_min_edge).
double printed_scale(const Run& r, double min_edge, bool enlargeable) {
  return enlargeable ? r.sheets.scale * enlarge_factor(printed_edge(r), min_edge) : r.sheets.scale;
}

// `enlargeable`: fitted to the page, where a net that fits at a smaller scale is printed larger after
// (enlarge_to_min_edge), so its edges count as long enough when kMaxEnlarge times them are.
bool better_round(const Run& candidate, const Run& run, const Mesh& source, double min_edge, bool enlargeable) {
  const double reach = printed_edge(candidate) * (enlargeable ? kMaxEnlarge : 1.0);
  if (candidate.result.net.parent.empty() || tab_coverage(candidate.sheets) <= tab_coverage(run.sheets) ||
      reach < std::min(min_edge, printed_edge(run)))
    return false;
  const double now = relative_hausdorff(source.positions, source.faces, run.mesh.positions, run.mesh.faces);
  const double then = relative_hausdorff(source.positions, source.faces, candidate.mesh.positions, candidate.mesh.faces);
  const double diagonal_mm = bounding_box(source.positions).diagonal() * printed_scale(candidate, min_edge, enlargeable);
  return then <= kCloser * now + kCloseAbove || then * diagonal_mm <= kHandAccuracy;
}

// Even decimated, a model can stay below --min-edge at the scale that fits it on a page, and nobody can cut
// that: a model of many small parts (or kept sharp edges) the decimater cannot reduce further (assimp's
// regr01, a building of 42 parts: 4.4 mm), or one whose nets fit the page at scales that swing from round to
// round (a 75 000-face Stanford dragon: 6.8 mm at 376 faces, 7.4 mm at 186, 4.7 mm at the decimater's floor
// of 88). It is laid out larger instead, at the scale that reaches --min-edge (kMaxEnlarge at most), over more
// pages with its large pieces split. The plan the sheets were laid out by comes back.
SheetPlan enlarge_to_min_edge(Run& run, const SheetPlan& plan, const LayoutCliOptions& layout, double min_edge) {
  const double factor = enlarge_factor(printed_edge(run), min_edge);
  if (factor == 1.0 || run.sheets.scale <= 0) return plan;
  SheetPlan larger = plan;
  run.enlarged = factor;
  larger.layout.size_mode = SizeMode::Scale;
  larger.layout.size = run.sheets.scale * run.enlarged;
  lay_out(run, larger, layout, min_edge, Layout::Final);
  return larger;
}

std::function<int()> setup_unfold(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<UnfoldArgs>();
  CLI::App* cmd = app.add_subcommand("unfold", "Unfold a model into a one-piece, overlap-free net and cutting sheets");
  cmd->add_option("MODEL", args->path, "Model file (glTF/GLB, OBJ, STL, PLY, OFF)")->required();
  cmd->add_option("-o,--out", args->out,
                  "Cutting sheets, by extension: .pdf (every page in one file), .svg (one file per page), .png (one "
                  "file per page, at --dpi); for cutters .dxf, .plt (HPGL), and .svg with a cutter --profile");
  cmd->add_option("--net-json", args->net_json, "Write the net as flowfold-net JSON to this file");
  cmd->add_option("--slits", args->layout.slits,
                  "Where a cut ends in a slit too narrow for a glue tab: split (cut the piece open there into two, "
                  "each side with its tab; the default) or tape (keep the piece whole, join the slit edge to edge)")
      ->check(CLI::IsMember({"split", "tape"}));
  cmd->add_option("--approx-mesh", args->approx_mesh, "Write the shape that was unfolded (the approximation) as OBJ");
  cmd->add_option("--weld-tolerance", args->weld_tolerance,
                  "Weld corners closer than this, relative to the bounding-box diagonal")
      ->capture_default_str();
  add_unfold_options(cmd, args->unfold);
  add_face_budget_options(cmd, args->faces);
  add_layout_options(cmd, args->layout);
  return [args, &global]() -> int {
    // Every option is checked before the model is read, so a bad one costs milliseconds, not an unfold.
    UnfoldPolicyOptions options = to_policy_options(args->unfold);
    check_outputs({args->path}, {{"-o", args->out}, {"--net-json", args->net_json}, {"--approx-mesh", args->approx_mesh}});
    const SheetPlan plan = plan_sheets(args->layout, args->out, global.limits);
    check_face_budget(args->faces);
    if (!args->net_json.empty()) check_output_path(args->net_json);
    if (!args->approx_mesh.empty()) check_output_path(args->approx_mesh);
    LoadOptions load;
    load.weld_tolerance = args->weld_tolerance;
    load.limits = global.limits;
    LoadInfo info;
    Mesh loaded = load_valid_mesh(args->path, load, info);
    // What the reader skipped or could not find (a texture, a material library) matters on paper too.
    if (!global.quiet)
      for (const std::string& w : info.warnings)
        std::fprintf(stderr, "flowfold: %s: warning: %s\n", args->path.c_str(), w.c_str());
    // Sheets are cut by hand: a dense model is decimated to what can be cut at the sheets' size. The net
    // JSON alone is for programs, which get every face unless --faces says otherwise.
    const bool budget_applies = !args->out.empty() || args->faces.faces_given;
    // UVs with no texture to paint show nothing on paper, yet their seams would hold the decimation back
    // (assimp's Wuson.ply kept 435 faces where the same model from Wuson.off keeps 227).
    if (budget_applies && std::none_of(loaded.materials.begin(), loaded.materials.end(),
                                       [](const Material& m) { return m.has_texture(); }))
      loaded.corner_uv.clear();
    args->layout.quiet = args->layout.quiet || global.quiet;
    ProgressLine progress(!global.quiet && isatty(STDERR_FILENO));
    options.progress = progress.callback();
    // Walls, floors and rafters a millimetre thick at the sheets' size cannot be folded: each is cut flat.
    ThinPartsReport thin_parts;
    const Mesh model = budget_applies ? flatten_for_paper(loaded, args->faces, plan.layout, thin_parts) : loaded;
    Job job{model, *args, options, plan, budget_applies, {}};
    const std::string flattened = thin_parts_text(thin_parts, args->faces);
    if (!flattened.empty()) job.notes.push_back(flattened + ": cut them from card");
    std::vector<Run> rounds;
    DecimationSource shared;
    rounds.push_back(run_once(job, shared, {}));
    // Fitted to the page, the scale is an estimate until the layout (a model of many parts is fitted piece by
    // piece, not as one net): when the median printed edge came out short of --min-edge, or far past it after
    // decimating, decimate again for the scale the layout found (twice at most).
    // Once two rounds bracket --min-edge, the count between them (three passes at most: the decimation they
    // share is done once).
    for (int pass = 0; pass < 3 && budget_applies && args->faces.faces == "auto" &&
                       plan.layout.size_mode == SizeMode::Fit && rounds.back().sheets.scale > 0;
         ++pass) {
      const Run& last = rounds.back();
      const double printed = printed_edge(last);
      const double found_scale = last.sheets.scale;
      const bool short_of = printed < args->faces.min_edge && !last.budget.floored;  // fewer faces are to be had
      const int between = count_between(rounds, args->faces.min_edge);
      if (between > 0)
        rounds.push_back(run_once(job, shared, {found_scale, between}));
      else if (between < 0)
        break;
      else if (short_of || (last.budget.decimated && printed > kOvershoot * args->faces.min_edge))
        rounds.push_back(run_once(job, shared, {found_scale}));
      else
        break;
    }
    Run run = choose_round(std::move(rounds), args->faces.min_edge);
    if (budget_applies && args->faces.faces == "auto" && !args->out.empty()) {
      auto again = [&](RoundRequest r) {
        r.known_scale = run.sheets.scale;
        r.exact_target = run.mesh.num_faces();
        const int short_now = edges_printed_under(run.mesh, run.sheets.scale, kNoTabEdge);
        return run_once(job, shared, r, [&](const Mesh& m) {
          return edges_printed_under(m, run.sheets.scale, kNoTabEdge) <= kFewerShort * short_now;
        });
      };
      for (const bool thin : {false, true}) {
        if (!wants_tabs(run) || (!thin && run.budget.feature_angle >= 180)) continue;
        Run other = again(thin ? RoundRequest{0, 0, run.budget.feature_angle, true} : RoundRequest{0, 0, 180.0});
        if (better_round(other, run, shared.mesh, args->faces.min_edge, plan.layout.size_mode == SizeMode::Fit))
          run = std::move(other);
      }
    }
    SheetPlan used = plan;
    if (budget_applies && args->faces.faces == "auto" && plan.layout.size_mode == SizeMode::Fit)
      used = enlarge_to_min_edge(run, plan, args->layout, args->faces.min_edge);
    if (!args->out.empty() && !run.result.net.parent.empty()) {
      part_slits(run, used, args->layout, args->faces.min_edge);
      if (run.trial) lay_out(run, used, args->layout, args->faces.min_edge, Layout::Final);
    }
    progress.clear();
    const Mesh& mesh = run.mesh;
    const UnfoldOutcome& result = run.result;
    const FaceBudgetReport& budget = run.budget;

    // What each route tried on each piece: with --verbose, or when there is no net (the notes say why).
    const bool no_net = result.net.parent.empty();
    if (!global.quiet && (global.verbose || no_net))
      for (const std::string& note : result.notes) std::fprintf(stderr, "flowfold: %s: %s\n", args->path.c_str(), note.c_str());
    if (no_net) {
      std::fprintf(stderr, "flowfold: %s: no net found by --method %s; nothing written\n", args->path.c_str(),
                   args->unfold.method.c_str());
      return kExitIncomplete;
    }
    std::vector<std::string> others;
    if (!args->net_json.empty()) {
      write_net_json(args->net_json, mesh, result.net);
      others.push_back(args->net_json);
    }
    if (!args->approx_mesh.empty()) {
      others.push_back(args->approx_mesh);
      write_obj(args->approx_mesh, mesh, result.net.positions,
                result.approximated ? "flowfold approximation of " + args->path + " (" + result.flow + " step " +
                                          std::to_string(result.step) + " of " + std::to_string(result.steps) + ")"
                                    : "flowfold: " + args->path + " unfolded exactly");
    }
    SheetsWritten sheets;
    if (!args->out.empty()) sheets = write_laid_out_sheets(run.sheets, mesh, used, args->layout);
    if (!global.quiet)
      print_summary(args->path, mesh, result, budget, flattened, args->faces.min_edge, run.enlarged, sheets,
                    written_part(sheets, others), used.layout);
    return result.net.overlaps == 0 ? kExitOk : kExitIncomplete;
  };
}

const Registrar reg("unfold", setup_unfold);

}  // namespace

}  // namespace flowfold::cli
