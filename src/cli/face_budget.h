#pragma once
// How many faces the main job cuts: `--faces N|auto|all` and `--min-edge LEN` (docs/cli.md, "A face count a
// person can build"). A dense scan printed at a page's size has edges of a millimetre or two, which nobody can
// cut, fold or number; with `auto` the model is first decimated until its median printed edge reaches
// --min-edge at the size the sheets will have.
#include <CLI/CLI.hpp>
#include <string>

#include "layout/layout.h"
#include "mesh/mesh.h"
#include "mesh/scan_cleanup.h"
#include "mesh/thin_parts.h"

namespace flowfold::cli {

/// mm: an edge printed shorter than this has no room for a 45° tab of 1 mm (the layout's smallest).
constexpr double kNoTabEdge = 2.0;

struct FaceBudgetOptions {
  std::string faces = "auto";  ///< N, auto or all
  bool faces_given = false;    ///< --faces was on the command line (then --net-json alone decimates too)
  double min_edge = 8;         ///< mm: the median printed edge `auto` aims for
  /// mm: a plate-like part thinner than this at the printed size is cut as one flat sheet (0: never). 2 mm, the
  /// edge below which no tab fits: a plate's rim is a strip as wide as the plate is thick.
  double flat_below = 2;
};

/// Adds --faces, --min-edge and --flat-below to `cmd`.
void add_face_budget_options(CLI::App* cmd, FaceBudgetOptions& o);

/// \throw UsageError for a --faces that is not a count >= 4, auto or all, a --min-edge outside (0, 200] mm or a
/// --flat-below outside [0, 50] mm.
void check_face_budget(const FaceBudgetOptions& o);

/// What decimation did, for the summary and the title block.
struct FaceBudgetReport {
  bool decimated = false;
  int from = 0, to = 0;          ///< face counts before and after
  double seconds = 0;
  double expected_scale = 0;     ///< mm per model unit the rule assumed (the page-fitting estimate without a size)
  /// The decimater stopped short of the count --min-edge asked for (kept features, or many small parts of
  /// a few faces each): fewer faces cannot be had this way, and a larger size is the way to longer edges.
  bool floored = false;
  /// More detail: printed this many times larger, about `detail_faces` faces are kept (more_detail says it).
  double detail_factor = 0;
  long detail_faces = 0;
  double feature_angle = 0;      ///< the sharp-edge angle the decimation kept (180: no bend)
  ScanCleanupReport cleanup;     ///< debris dropped and pinholes closed before decimating (`auto` only)
};

/// "--height 300mm keeps about 2 560": the size option that prints a model of bounding-box `extent` (model
/// units) report.detail_factor times larger than at `scale` (mm per model unit, the one the sheets were laid
/// out at), or "" when nothing was decimated.
std::string more_detail(const FaceBudgetReport& report, const LayoutOptions& layout, const Vec3& extent, double scale);

/// The paper scale (mm per model unit) the sheets will have, known before unfolding: from the size option,
/// or without one an estimate of the page-fitting scale from the surface area (nets of buildable face
/// counts cover about kFitCoverage of the page area below the title block; measured, docs/cli.md).
double expected_scale(const Mesh& mesh, const LayoutOptions& layout);

/// `mesh` with its parts thinner than `o.flat_below` at the sheets' size (expected_scale, estimated again once
/// the parts are flat, as a fitted model's scale grows when its area shrinks) each cut as its widest side
/// (mesh/thin_parts.h); `mesh` itself when there are none or o.flat_below is 0.
Mesh flatten_for_paper(const Mesh& mesh, const FaceBudgetOptions& o, const LayoutOptions& layout,
                       ThinPartsReport& report);

/// "12 parts thinner than 2 mm cut as one flat sheet each (their widest side)", or empty when none.
std::string thin_parts_text(const ThinPartsReport& report, const FaceBudgetOptions& o);

/// What every round of a job decimates from, made once per job (for one mesh and one FaceBudgetOptions):
/// with `auto` the scan cleaned, and a dense model decimated once to an intermediate count, so that the rounds
/// that correct the count for the scale the layout found do not decimate 200 000 faces again each time.
struct DecimationSource {
  bool ready = false;
  Mesh mesh;                    ///< what the rounds decimate from
  ScanCleanupReport cleanup;
  double feature_angle = 0;     ///< the sharp-edge angle that served so far (rounds start there)
  double seconds = 0;           ///< the time it took
};

/// What one round of a job asks of the face budget beyond the options.
struct RoundRequest {
  double known_scale = 0;    ///< > 0: the scale a first layout found, instead of expected_scale
  int exact_target = 0;      ///< > 0 (auto only): decimate to that count, no corrections
  double feature_angle = 0;  ///< > 0: keep only bends sharper than that (180: none), or the shared one's if wider
  /// (auto only) After decimating, cut the handles a loop shorter than the median edge goes round (a scan's
  /// tunnels, each a knot of tiny faces), close both sides, and decimate again collapsing every edge under a
  /// quarter of the median, and under kNoTabEdge at the round's scale, where no sliver comes of it
  /// (mesh/small_handles.h, DecimateOptions).
  bool thin_knots = false;
};

/// The mesh to unfold: `mesh` itself, or decimated (OpenMesh, keeping sharp edges, boundaries, UV seams
/// and textures) to the given count, or for `auto` to the count whose median printed edge at
/// expected_scale (or the request's known scale) reaches min_edge. `shared` carries the work rounds share
/// (pass the same one for every round of a job). Deterministic.
Mesh apply_face_budget(const Mesh& mesh, const FaceBudgetOptions& o, const LayoutOptions& layout,
                       FaceBudgetReport& report, DecimationSource& shared, const RoundRequest& request = {});

/// The face count between two rounds whose median printed edges bracket --min-edge (`edge_short` below it,
/// `edge_long` at or past it), aiming a little past it: the edge taken as a power of the face count through
/// both rounds (a secant in log-log, as the fitted scale changes with the net). 0 when they do not bracket.
int interpolated_face_count(int faces_short, double edge_short, int faces_long, double edge_long, double min_edge);

/// "19 994": digits in groups of three, as the title block and summary print counts.
std::string grouped(long n);

}  // namespace flowfold::cli
