#pragma once
// An output path checked before any work, so a typo in a folder name costs milliseconds, not an unfold.
#include <string>

namespace flowfold::cli {

/// \throw OutputError naming `path` (the user's, never a temporary name) and the reason when its folder does
/// not exist, is not a folder or cannot be written to, or when `path` itself is a folder.
void check_output_path(const std::string& path);

}  // namespace flowfold::cli
