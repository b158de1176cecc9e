#pragma once
// Reading a mesh from any supported file: glTF/GLB, OBJ, STL, PLY, OFF (chosen by content and extension).
// See docs/formats.md for what each reader supports. For a mesh ready to unfold use load_valid_mesh
// (validate.h), which also repairs and checks the surface.
#include <cstdint>
#include <string>
#include <vector>

#include "core/resource_limits.h"
#include "mesh/mesh.h"
#include "mesh/weld.h"

namespace flowfold {

struct LoadOptions {
  /// Corners closer than this, relative to the bounding-box diagonal, become one vertex. 0: exact matches only.
  double weld_tolerance = 1e-7;
  /// The file, triangle and glTF ceilings checked while reading (core/resource_limits.h; `--limit`).
  ResourceLimits limits;
};

/// What loading found, for `flowfold info`.
struct LoadInfo {
  std::string format;          ///< "glTF", "GLB", "OBJ", "STL", "PLY" or "OFF"
  int input_vertices = 0;      ///< vertices as the file lists them (glTF: after instancing by nodes)
  int input_polygons = 0;      ///< polygons before triangulation (distinct face_polygon values)
  int input_triangles = 0;     ///< triangles read (after triangulation, before any repair); 0: none in the file
  int64_t points = 0;          ///< point elements the file lists (not unfolded; io::ReadResult::points)
  int64_t line_segments = 0;   ///< line segments the file lists (not unfolded; io::ReadResult::line_segments)
  WeldResult weld;
  std::vector<std::string> warnings;  ///< things skipped or not found (e.g. a missing texture)
};

/// Loads, triangulates and welds the mesh in `path`. Does not validate topology (see validate.h); a file that
/// parses but holds no triangles gives a mesh without faces (require_unfoldable refuses it, exit 4).
/// Face ids are 0-based in input order after triangulation.
/// \throw InputError naming the file and the cause for a missing, empty, truncated, garbage or unsafe file.
/// \throw UsageError for a negative or non-finite weld tolerance.
Mesh load_mesh(const std::string& path, const LoadOptions& options = {});
Mesh load_mesh(const std::string& path, const LoadOptions& options, LoadInfo& info);

}  // namespace flowfold
