#pragma once
// The explicit resource ceilings a hostile or careless input meets (docs/formats.md, "Resource ceilings"),
// as one plain struct handed down to the reader, the layout and the texture painter that check them, each
// before it allocates. The defaults are the documented ones; `--limit NAME=VALUE` (docs/cli.md) overrides
// any of them. Ceilings that come from the file itself (counts against the bytes left) are not here.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flowfold {

struct ResourceLimits {
  uintmax_t file_mib = 2048;              ///< file: a model, glTF buffer or MTL file, MiB
  size_t triangles = size_t{8} << 20;     ///< triangles: triangles one model may hold (glTF: after instancing)
  size_t sparse = size_t{4} << 20;        ///< sparse: glTF accessor elements without a bufferView, over all
                                          ///< instances (or 16 per byte of the file, whichever is larger)
  size_t instances = size_t{1} << 16;     ///< instances: glTF node instances visited
  size_t image_mpixel = 64;               ///< image-mpixel: one decoded texture image, megapixels (2^20)
  size_t texture_mpixel = 256;            ///< texture-mpixel: all decoded and tinted textures together
  int pages = 2000;                       ///< pages: pages of one layout

  uintmax_t file_bytes() const { return file_mib << 20; }
  size_t image_pixels() const { return image_mpixel << 20; }
  size_t texture_pixels() const { return texture_mpixel << 20; }
};

/// One ceiling as `--limit` names it: its name, the range a value may take, what it bounds.
struct LimitInfo {
  const char* name;
  uint64_t min, max;
  const char* what;
};

/// Every ceiling `--limit` knows, in the order docs/cli.md lists them.
const std::vector<LimitInfo>& limit_infos();

/// Sets ceiling `name` of `limits` to `value`; returns false (and changes nothing) for an unknown name or a
/// value outside the ceiling's range.
bool set_limit(ResourceLimits& limits, const std::string& name, uint64_t value);

/// "(--limit NAME=N raises it)": the hint every refusal by a ceiling ends with.
std::string raise_hint(const std::string& name);

}  // namespace flowfold
