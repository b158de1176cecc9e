// libFuzzer entry for glTF with embedded images, through to the print stage: the bytes are read as glTF
// (or GLB, by their first four bytes) with external references disabled, then every face's texture is
// decoded as the TexturePainter does before drawing. InputError is the expected refusal; a crash, a
// sanitizer report or any other exception is a bug. Seeds: tests/data/gltf (embedded PNG/JPEG models).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "mesh/readers.h"
#include "render/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const bool binary = size >= 4 && bytes.substr(0, 4) == "glTF";
  try {
    flowfold::io::ReadResult r = flowfold::io::read_gltf(bytes, binary, {"fuzz-input", ""});
    const flowfold::TexturePainter painter(r.mesh);  // decodes, tints, checks UV wrap per face
    (void)painter.any();
  } catch (const flowfold::InputError&) {
  }
  return 0;
}
