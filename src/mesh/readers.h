#pragma once
// The per-format readers behind load_mesh (load.h). Each reads bytes already in memory, so the fuzz targets and
// the mutated-corpus test drive exactly the code a user's file meets.
//
// A reader returns an UNWELDED mesh: `positions` as the file lists them, `faces` indexing them (every index
// checked), face_id 0.. in input order after triangulation, face_polygon = index of the input polygon (or
// triangle, or glTF primitive triangle), face_material, corner_uv (or empty) and materials.
// Non-finite coordinates are kept (validate_mesh reports them); everything else that is wrong is an InputError.
// A file that parses but holds no triangles is returned as it is (no faces): it is readable, and
// require_unfoldable (validate.h) refuses it with exit 4, naming what it held (ReadResult::points, line_segments).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/resource_limits.h"
#include "mesh/mesh.h"

namespace flowfold::io {

enum class Format { kUnknown, kGltf, kGlb, kObj, kStl, kPly, kOff };

/// "glTF", "GLB", "OBJ", "STL", "PLY", "OFF" or "unknown".
const char* format_name(Format format);

/// Chooses the format from the content first (GLB magic, "ply", "OFF", binary STL size, JSON with "asset",
/// "solid ... facet", OBJ statements) and from the extension when the content does not decide.
Format detect_format(std::string_view bytes, const std::string& path);

/// Where a reader may look for the files a model refers to (glTF buffers and images, OBJ mtllib and map_Kd).
struct ReadContext {
  std::string path;    ///< the model file, for messages
  std::string folder;  ///< the model's folder; empty: every external reference is refused (fuzzing, tests)
  ResourceLimits limits;  ///< the ceilings the reader checks before allocating (core/resource_limits.h)
};

/// What a reader found besides the mesh: things it skipped or could not use, for `flowfold info`.
struct ReadResult {
  Mesh mesh;
  std::vector<std::string> warnings;
  int64_t points = 0;         ///< point elements listed and skipped (OBJ `p` vertices, glTF POINTS)
  int64_t line_segments = 0;  ///< line segments listed and skipped (OBJ `l`, PLY `edge`, glTF LINES/LINE_LOOP/LINE_STRIP)
};

ReadResult read_obj(std::string_view bytes, const ReadContext& context);
ReadResult read_stl(std::string_view bytes, const ReadContext& context);
ReadResult read_ply(std::string_view bytes, const ReadContext& context);
ReadResult read_off(std::string_view bytes, const ReadContext& context);
/// glTF JSON (`binary` false) or GLB (`binary` true), through tinygltf with our own file access and checks.
ReadResult read_gltf(std::string_view bytes, bool binary, const ReadContext& context);

/// Reads a whole file, refusing directories, devices and files over `max_bytes` (the `file` ceiling).
/// \throw InputError naming `path`.
std::string read_whole_file(const std::string& path, uintmax_t max_bytes = ResourceLimits{}.file_bytes());

/// Text saved as UTF-16 (with a byte order mark) becomes ASCII/UTF-8; other bytes are returned unchanged.
std::string utf16_to_utf8(std::string bytes);

/// `bytes` without a leading UTF-8 byte order mark.
std::string without_utf8_bom(std::string bytes);

/// Dispatches to the reader of `format`. \throw InputError for kUnknown.
ReadResult read_format(std::string_view bytes, Format format, const ReadContext& context);

}  // namespace flowfold::io
