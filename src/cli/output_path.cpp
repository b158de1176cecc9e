#include "cli/output_path.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace flowfold::cli {

void check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw OutputError(path, "is a directory");  // as check_outputs says it
  const fs::file_status st = fs::status(folder, ec);
  if (!fs::exists(st)) throw OutputError(path, "cannot write: the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(st)) throw OutputError(path, "cannot write: " + folder.string() + " is not a folder");
  // Files are written to a temporary name in the folder and renamed, so the folder must be writable.
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    throw OutputError(path, "cannot write in " + folder.string() + ": " + std::strerror(errno));
}

}  // namespace flowfold::cli
