#pragma once
// The extension of a file name, for choosing a reader or writer by it.
#include <string>

namespace flowfold {

/// The extension of `path` with its dot, lower-cased ASCII ("model.GLB" -> ".glb"); empty when there is none.
std::string lower_extension(const std::string& path);

}  // namespace flowfold
