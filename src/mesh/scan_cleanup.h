#pragma once
// Cleaning a scan for paper: a 3D scan comes with debris (floating bits of a few triangles) and pinholes
// (small boundary loops, many left where the repair split touching fans). On paper each bit is a piece to cut
// and each hole an outline to cut round; both also stop decimation (every part keeps a few faces, every hole's
// corners stay), so a dense scan cannot come down to a face count a person can build. Dropping the debris and
// closing the pinholes is what a builder would do by hand.
#include <string>

#include "mesh/mesh.h"

namespace flowfold {

struct ScanCleanupOptions {
  int debris_faces = 10;           ///< a component of fewer faces ...
  double debris_area = 1e-3;       ///< ... and less than this share of the whole area is debris
  /// A boundary loop of at most this many edges and a perimeter of at most hole_perimeter × the bounding-box
  /// diagonal is a pinhole. 32 and 0.1 left two holes of 30-39 edges (10-12 % of the diagonal, 12 mm round on
  /// an A4 sheet) in the Stanford dragon res2, each a knot of tiny faces the decimater could not thin out.
  int hole_edges = 64;
  double hole_perimeter = 0.15;
};

struct ScanCleanupReport {
  int debris_dropped = 0;          ///< components dropped
  int debris_faces = 0;            ///< their faces
  double debris_area_share = 0;    ///< their area over the whole area
  int holes_filled = 0;            ///< boundary loops closed
  int faces_added = 0;             ///< triangles that closed them
  int tunnels_cut = 0;             ///< tiny handles cut and closed after decimating (mesh/small_handles.h)
  bool changed() const { return debris_dropped > 0 || holes_filled > 0; }
  /// "dropped 145 loose bits (0.3 % of the area), closed 98 pinholes" or empty.
  std::string summary() const;
};

/// Whether a component of `faces` faces and `area` (of a mesh of `total_area`) is debris by `options`' rule.
bool is_debris(int faces, double area, double total_area, const ScanCleanupOptions& options = {});

/// `mesh` (validated) without its debris and with its pinholes closed: a loop of n edges by a fan around a new
/// vertex at the loop's centroid (one triangle for n = 3), each new face taking the material and UVs of the
/// face across its loop edge. Loops that pass a vertex twice are left open. Debris is dropped only when some
/// component is not debris. The result is validated (and repaired) again as on loading; should it not be
/// unfoldable, `mesh` is returned as it was (report empty).
Mesh clean_scan(const Mesh& mesh, const ScanCleanupOptions& options, ScanCleanupReport& report);

}  // namespace flowfold
