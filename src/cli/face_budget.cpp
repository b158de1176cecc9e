#include "cli/face_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "cli/lengths.h"
#include "core/clock.h"
#include "core/error.h"
#include "layout/paper.h"
#include "mesh/decimate.h"
#include "mesh/scan_cleanup.h"
#include "mesh/small_handles.h"
#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

namespace flowfold::cli {

namespace {

// The share of the page area below the title block that a page-fitted net covers (its pieces' surface over
// the printable area): measured on decimated real models, docs/cli.md ("the chosen size").
constexpr double kFitCoverage = 0.30;
// Decimation aims this much past --min-edge, so the median reached is at least --min-edge.
constexpr double kAim = 1.08;
// The face count at which `faces` faces whose median edge prints at `printed` mm reach a little past `min_edge`
// (kAim): edges grow as one over the square root of the face count. At least 4, a tetrahedron.
int faces_for_min_edge(int faces, double printed, double min_edge) {
  return std::max(4, static_cast<int>(faces * std::pow(printed / (kAim * min_edge), 2)));
}

// No collapse may leave a sliver longer than this × its height (unless it improves one): a sliver carries no
// tab and no id. Measured with bench/buildable_defaults.py over ten real models (docs/benchmarks.md): at 5 the
// decimater stops short, at 25 slivers come back (Wuson's tabs 90 % -> 56 %); 10 and 15 are best, 15 keeps
// more detail.
constexpr double kMaxAspect = 15;
// The title block and footer take about this much of the printable height (mm).
constexpr double kTitleAndFooter = 45;

double surface_area(const Mesh& mesh) {
  double a = 0;
  for (const Triangle& t : mesh.faces) a += face_area(mesh.positions, t);
  return a;
}

int parse_count(const std::string& text) {
  try {
    size_t used = 0;
    const long n = std::stol(text, &used);
    if (used == text.size() && n >= 4 && n <= 100000000) return static_cast<int>(n);
  } catch (const std::exception&) {
  }
  throw UsageError("--faces takes a face count of at least 4, auto or all, got '" + text + "'");
}

// `mesh` decimated towards `target`, keeping sharp edges of more than `angle` degrees. Kept sharp edges and
// seams can stop the collapses early on a noisy scan (every bump is a crease): then only the sharpest edges
// are kept, and if even those stop it (a scan's creases and ridges: the Stanford dragon stayed at 1 426 faces
// for a target of 280), none: UV seams, materials and boundaries stay. `angle` comes back as the one that
// served, so the corrections that follow start there (each try decimates the whole mesh again).
Mesh decimated(const Mesh& mesh, int target, double& angle, double short_edge_fraction = 0,
               double short_edge_max_length = 0) {
  DecimateOptions d;
  d.target_faces = target;
  d.keep_features = true;
  d.max_aspect = kMaxAspect;
  d.best_effort = true;
  d.short_edge_fraction = short_edge_fraction;
  d.short_edge_max_length = short_edge_max_length;
  d.feature_angle = angle;
  Mesh out = decimate_mesh(mesh, d);
  for (double wider : {75.0, 180.0}) {
    if (out.num_faces() <= 1.3 * target || wider <= angle) continue;
    d.feature_angle = wider;
    Mesh again = decimate_mesh(mesh, d);
    if (again.num_faces() < out.num_faces()) {
      out = std::move(again);
      angle = wider;
    }
  }
  ValidateOptions repair;
  validate_mesh(out, repair);  // drops a degenerate sliver a collapse may leave
  return out;
}

// A handle round which a loop shorter than this many median edges runs is a tunnel stuck as a knot of tiny
// faces; edges under kShortEdge × the median, and under kNoTabEdge on paper, are collapsed after it is cut
// (RoundRequest::thin_knots). A model's own thickness can be under a quarter of its median edge (openscad's
// wing: 2.4 mm of 19.4): collapsed, it flattened the wing by its whole thickness.
constexpr double kTunnelLoop = 1.0;
constexpr double kShortEdge = 0.25;

// `decimated`, and with `thin_knots` each tiny tunnel cut and closed and the mesh decimated again to `target`
// with the short-edge pass: the knot of tiny faces a tunnel kept thins out once it is no handle. `scale` is
// the round's mm per model unit (0: unknown).
Mesh decimated_for_paper(const Mesh& source, int target, double& angle, bool thin_knots, double scale,
                         ScanCleanupReport& report) {
  Mesh out = decimated(source, target, angle);
  if (!thin_knots) return out;
  report.tunnels_cut += cut_small_handles(out, kTunnelLoop * median_edge_length(out));
  ValidateOptions repair;
  validate_mesh(out, repair);
  return decimated(out, target, angle, kShortEdge, scale > 0 ? kNoTabEdge / scale : 0.0);
}

// A part decimated with the rest keeps the faces its shape's error asks for, not those its size on paper
// allows: assimp's spider.obj keeps 22 faces on each eye, a cap 8 mm across, and their edges (2.6 mm) carry
// neither a tab nor an id. A part whose median printed edge stays under this share of --min-edge is decimated
// again on its own, to the count --min-edge gives it.
constexpr double kSmallPartEdge = 0.5;
// Parts of at most this many faces are left as they are (a box's 12 faces keep their corners).
constexpr int kSmallPartFaces = 12;

// `part` decimated towards `target` keeping nothing but its surface: on a part a few millimetres across, the
// features `decimated` keeps (a boundary's corners, UV seams, 60° bends) are what hold its faces (the spider's
// eyes: a cap bordered by 12 edges stays at 22 faces). Its corners are its own vertices (half-edge
// collapses), so each takes the UV and material of a face of `part` round that vertex: a seam's two sides
// blur into one on a face or two, which at this size nobody sees.
Mesh decimated_shape_only(const Mesh& part, int target) {
  DecimateOptions d;
  d.target_faces = target;
  d.max_aspect = kMaxAspect;
  d.best_effort = true;
  Mesh out = decimate_mesh(part, d);
  std::map<std::array<double, 3>, std::pair<int, int>> corner_at;  // position -> (face, corner) of `part`
  for (int f = 0; f < part.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = part.corner(f, k);
      corner_at.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, std::make_pair(f, k));
    }
  out.materials = part.materials;
  const Eigen::Vector2f none = Eigen::Vector2f::Zero();
  if (part.has_uv()) out.corner_uv.assign(out.num_faces(), {none, none, none});
  for (int f = 0; f < out.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = out.corner(f, k);
      const auto it = corner_at.find({p.x(), p.y(), p.z()});
      if (it == corner_at.end()) continue;  // not reached: every vertex is one of part's
      const auto [from, corner] = it->second;
      if (k == 0 && from < static_cast<int>(part.face_material.size())) out.face_material[f] = part.face_material[from];
      if (part.has_uv()) out.corner_uv[f][k] = part.corner_uv[from][corner];
    }
  ValidateOptions repair;
  validate_mesh(out, repair);
  return out;
}

// `mesh` with each part (connected component) whose median edge printed at `scale` is under kSmallPartEdge ×
// `min_edge` decimated alone towards that edge; `mesh` itself when no part is. Parts keep their order.
Mesh small_parts_thinned(const Mesh& mesh, double scale, double min_edge, double angle) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> component;
  const int count = face_components(topo, component);
  std::vector<std::vector<int>> parts(count);
  std::vector<std::vector<double>> edges(count);  // each part's edge lengths, each once per face using it
  for (int f = 0; f < mesh.num_faces(); ++f) {
    parts[component[f]].push_back(f);
    for (int k = 0; k < 3; ++k) edges[component[f]].push_back((mesh.corner(f, (k + 1) % 3) - mesh.corner(f, k)).norm());
  }
  // A part's printed median edge, or 0 when it is left as it is.
  std::vector<double> printed(count, 0.0);
  bool any = false;
  for (int c = 0; c < count; ++c) {
    const double e = middle_value(edges[c]) * scale;
    if (static_cast<int>(parts[c].size()) > kSmallPartFaces && e > 0 && e < kSmallPartEdge * min_edge)
      printed[c] = e, any = true;
  }
  if (!any) return mesh;
  Mesh out;
  out.source_path = mesh.source_path;
  out.materials = mesh.materials;
  bool thinned = false;
  for (int c = 0; c < count; ++c) {
    SubMesh part = extract_faces(mesh, parts[c]);
    if (printed[c] > 0) {
      const int n = part.mesh.num_faces(), target = faces_for_min_edge(n, printed[c], min_edge);
      double part_angle = angle;
      Mesh fewer = decimated(part.mesh, target, part_angle);
      if (fewer.num_faces() > 2 * target) fewer = decimated_shape_only(part.mesh, target);
      if (fewer.num_faces() < n) {
        thinned = true;
        part.mesh = std::move(fewer);
      }
    }
    append_faces(out, part.mesh);
  }
  if (!thinned) return mesh;
  for (int f = 0; f < out.num_faces(); ++f) out.face_id[f] = out.face_polygon[f] = f;
  return out;
}

// A model denser than this is first decimated once to an intermediate count (kCoarseFactor times the first
// round's target, at least kCoarseFaces), which later rounds start from: on the 201 031-face Stanford dragon
// each decimation of the whole mesh takes 7-10 s.
constexpr int kCoarseAbove = 40000;
constexpr int kCoarseFaces = 20000;
constexpr int kCoarseFactor = 8;

// The shared source, made on the first round: cleaned (auto), then decimated to the intermediate count.
const Mesh& prepared_source(const Mesh& mesh, const FaceBudgetOptions& o, int first_target, DecimationSource& shared) {
  if (shared.ready) return shared.mesh;
  const auto t0 = Clock::now();
  shared.ready = true;
  shared.feature_angle = DecimateOptions{}.feature_angle;
  // A scan's debris and pinholes would each stay on paper (a piece, an outline to cut round) and stop the
  // decimater (every part keeps some faces, every hole its corners): a builder drops and closes them.
  shared.mesh = o.faces == "auto" ? clean_scan(mesh, ScanCleanupOptions{}, shared.cleanup) : mesh;
  const int coarse = std::max(kCoarseFaces, kCoarseFactor * first_target);
  if (shared.mesh.num_faces() > kCoarseAbove && coarse < shared.mesh.num_faces() / 2)
    shared.mesh = decimated(shared.mesh, coarse, shared.feature_angle);
  shared.seconds = seconds_since(t0);
  return shared.mesh;
}

// The size option that prints a model of bounding-box extent `ext` `factor` times larger than at `scale` (mm
// per model unit), rounded up to 10 mm, on the axis a user would grow.
std::string size_option(const LayoutOptions& layout, const Vec3& ext, double scale, double factor) {
  const char* name = "--height";
  double printed = ext.y() * scale;
  // Fitted to the page, a model lying flat (openscad's wing: 2.8 mm high, 152 mm long) would be told
  // "--height 10mm" for more detail, which reads as smaller: its longest side says what grows.
  const bool flat = ext.y() < 0.5 * ext.maxCoeff();
  if (layout.size_mode == SizeMode::Width) name = "--width", printed = ext.x() * scale;
  const bool fitted = layout.size_mode == SizeMode::Fit || layout.size_mode == SizeMode::Scale;
  if (layout.size_mode == SizeMode::Longest || (flat && fitted))
    name = "--longest", printed = ext.maxCoeff() * scale;
  const double mm = std::ceil(printed * factor / 10.0) * 10.0;
  return std::string(name) + " " + std::to_string(static_cast<long>(mm)) + "mm";
}

}  // namespace

void add_face_budget_options(CLI::App* cmd, FaceBudgetOptions& o) {
  const std::string g = "Face count";
  cmd->add_option("--faces", o.faces,
                  "auto (default): decimate a dense model until its median printed edge reaches --min-edge; "
                  "N: about N faces; all: every face")
      ->group(g)
      ->each([&o](const std::string&) { o.faces_given = true; });
  cmd->add_option("--min-edge", o.min_edge, "Median printed edge --faces auto aims for (default 8mm)")
      ->group(g)
      ->transform(length_mm());
  cmd->add_option("--flat-below", o.flat_below,
                  "Cut a plate-like part thinner than this when printed as one flat sheet, its widest side "
                  "(default 2mm; 0: fold every part)")
      ->group(g)
      ->transform(length_mm());
}

void check_face_budget(const FaceBudgetOptions& o) {
  if (o.faces != "auto" && o.faces != "all") parse_count(o.faces);
  if (!(o.min_edge > 0 && o.min_edge <= 200)) throw UsageError("--min-edge must be in (0, 200] mm");
  if (!(o.flat_below >= 0 && o.flat_below <= 50)) throw UsageError("--flat-below must be in [0, 50] mm");
}

Mesh flatten_for_paper(const Mesh& mesh, const FaceBudgetOptions& o, const LayoutOptions& layout,
                       ThinPartsReport& report) {
  report = ThinPartsReport{};
  const double scale = expected_scale(mesh, layout);
  if (!(o.flat_below > 0) || !(scale > 0)) return mesh;
  Mesh out = flatten_thin_parts(mesh, o.flat_below / scale, report);
  const double flat_scale = expected_scale(out, layout);
  if (report.parts + report.shells > 0 && flat_scale > 0 && flat_scale != scale) out = flatten_thin_parts(mesh, o.flat_below / flat_scale, report);
  return out;
}

std::string thin_parts_text(const ThinPartsReport& report, const FaceBudgetOptions& o) {
  std::string out;
  char buf[200];
  if (report.parts > 0) {
    std::snprintf(buf, sizeof buf, "%d part%s thinner than %.3g mm cut as one flat sheet each (%s widest side)",
                  report.parts, report.parts == 1 ? "" : "s", o.flat_below, report.parts == 1 ? "its" : "their");
    out = buf;
  }
  if (report.shells > 0) {
    std::snprintf(buf, sizeof buf, "%s%d part%s with walls thinner than %.3g mm made as %s outer skin", out.empty() ? "" : ", ",
                  report.shells, report.shells == 1 ? "" : "s", o.flat_below, report.shells == 1 ? "its" : "their");
    out += buf;
  }
  return out;
}

std::string grouped(long n) {
  std::string digits = std::to_string(std::abs(n)), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return (n < 0 ? "-" : "") + out;
}

int interpolated_face_count(int faces_short, double edge_short, int faces_long, double edge_long, double min_edge) {
  if (!(edge_short > 0 && edge_short < min_edge && edge_long >= min_edge) || faces_short <= faces_long) return 0;
  const double slope = std::log(edge_long / edge_short) / std::log(double(faces_long) / faces_short);  // < 0
  if (!(slope < 0)) return 0;
  const double n = faces_short * std::pow(kAim * min_edge / edge_short, 1.0 / slope);
  return std::clamp(static_cast<int>(std::lround(n)), faces_long, faces_short);
}

double expected_scale(const Mesh& mesh, const LayoutOptions& layout) {
  const BoundingBox bb = bounding_box(mesh.positions);
  const Vec3 ext = bb.extent();
  auto per = [&](double e) { return e > 0 ? layout.size / e : 0.0; };
  switch (layout.size_mode) {
    case SizeMode::Height: return per(ext.y());
    case SizeMode::Width: return per(ext.x());
    case SizeMode::Longest: return per(ext.maxCoeff());
    case SizeMode::Scale: return layout.size;
    case SizeMode::Fit: break;
  }
  const double w = layout.paper.width - 2 * layout.margin, h = layout.paper.height - 2 * layout.margin - kTitleAndFooter;
  const double area = surface_area(mesh);
  if (!(area > 0) || w <= 0 || h <= 0) return 0.0;
  return std::sqrt(kFitCoverage * w * h / area);
}

std::string more_detail(const FaceBudgetReport& report, const LayoutOptions& layout, const Vec3& extent, double scale) {
  if (!report.decimated || !(scale > 0) || !(report.detail_factor > 0)) return "";
  return size_option(layout, extent, scale, report.detail_factor) + " keeps about " + grouped(report.detail_faces);
}

Mesh apply_face_budget(const Mesh& mesh, const FaceBudgetOptions& o, const LayoutOptions& layout,
                       FaceBudgetReport& report, DecimationSource& shared, const RoundRequest& request) {
  const double known_scale = request.known_scale;
  const int exact_target = request.exact_target;
  report = FaceBudgetReport{};
  report.from = report.to = mesh.num_faces();
  if (o.faces == "all") return mesh;
  const double scale = known_scale > 0 ? known_scale : expected_scale(mesh, layout);
  report.expected_scale = scale;
  int target = 0;
  if (o.faces != "auto") {
    target = parse_count(o.faces);
  } else if (exact_target > 0) {
    target = std::max(4, exact_target);
  } else {
    const double printed = median_edge_length(mesh) * scale;
    if (!(printed > 0) || printed >= o.min_edge) return mesh;
    // Edges grow as one over the square root of the face count: aim a little past --min-edge (collapses
    // leave the edges uneven), then correct once from what came out.
    target = faces_for_min_edge(mesh.num_faces(), printed, o.min_edge);
  }
  if (target >= mesh.num_faces()) return mesh;
  const Mesh& source = prepared_source(mesh, o, target, shared);
  const auto round_start = Clock::now();  // the shared work is counted once, below
  report.cleanup = shared.cleanup;
  double angle = std::max(request.feature_angle, shared.feature_angle);  // from where the shared decimation served
  Mesh out = decimated_for_paper(source, target, angle, o.faces == "auto" && request.thin_knots, scale, report.cleanup);
  // The median edge grows more slowly than the square root rule says (collapses leave edges uneven):
  // correct from what came out, a few times at most, while the decimater still reaches its targets.
  for (int round = 0; o.faces == "auto" && exact_target <= 0 && round < 3; ++round) {
    const double reached = median_edge_length(out) * scale;
    if (!(reached > 0) || reached >= o.min_edge || out.num_faces() > 1.05 * target || target <= 4) break;
    target = faces_for_min_edge(target, reached, o.min_edge);
    report.cleanup.tunnels_cut = 0;  // the tunnels of the decimation kept, not of every try
    out = decimated_for_paper(source, target, angle, o.faces == "auto" && request.thin_knots, scale, report.cleanup);
  }
  report.floored = o.faces == "auto" && out.num_faces() > 1.05 * target;
  if (o.faces == "auto") out = small_parts_thinned(out, scale, o.min_edge, angle);
  report.feature_angle = angle;
  report.decimated = out.num_faces() < mesh.num_faces();
  report.to = out.num_faces();
  report.seconds = shared.seconds + seconds_since(round_start);
  if (report.decimated) {
    // Twice the size keeps about four times the faces (edges scale with the size).
    report.detail_factor = std::min(2.0, std::sqrt(double(mesh.num_faces()) / report.to));
    report.detail_faces = std::min<long>(mesh.num_faces(),
                                         std::lround(report.to * report.detail_factor * report.detail_factor / 10.0) * 10);
  }
  if (!report.decimated) return mesh;
  return out;
}

}  // namespace flowfold::cli
