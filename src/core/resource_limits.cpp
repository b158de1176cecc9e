#include "core/resource_limits.h"

namespace flowfold {

const std::vector<LimitInfo>& limit_infos() {
  // Upper ends: what the types behind each ceiling can hold (32-bit vertex indices: 3 per triangle; Cairo
  // images of at most 32767² pixels), not what a machine's memory allows.
  static const std::vector<LimitInfo> infos = {
      {"file", 1, 65536, "MiB one input file may hold"},
      {"triangles", 1, uint64_t{1} << 28, "triangles one model may hold, glTF after instancing by nodes"},
      {"sparse", 1, uint64_t{1} << 30, "glTF accessor elements without a bufferView, over all instances"},
      {"instances", 1, uint64_t{1} << 24, "glTF node instances visited"},
      {"image-mpixel", 1, 1024, "megapixels of one decoded texture image"},
      {"texture-mpixel", 1, 16384, "megapixels of all decoded and tinted textures together"},
      {"pages", 1, 100000, "pages of one layout"},
  };
  return infos;
}

bool set_limit(ResourceLimits& limits, const std::string& name, uint64_t value) {
  const LimitInfo* info = nullptr;
  for (const LimitInfo& i : limit_infos())
    if (name == i.name) info = &i;
  if (info == nullptr || value < info->min || value > info->max) return false;
  if (name == "file") limits.file_mib = value;
  else if (name == "triangles") limits.triangles = value;
  else if (name == "sparse") limits.sparse = value;
  else if (name == "instances") limits.instances = value;
  else if (name == "image-mpixel") limits.image_mpixel = value;
  else if (name == "texture-mpixel") limits.texture_mpixel = value;
  else if (name == "pages") limits.pages = static_cast<int>(value);
  return true;
}

std::string raise_hint(const std::string& name) { return "(--limit " + name + "=N raises it)"; }

}  // namespace flowfold
