#pragma once
// A run's outputs never replace one of its inputs or each other. Checked before any work starts, by file
// identity (device and inode), not by spelling: "in.obj", "./in.obj", a hard link or a symlink to it are one.
#include <string>
#include <utility>
#include <vector>

namespace flowfold {

/// An output as the user gave it: the option that names it ("-o", "--net-json", ...) and its path ("" = none).
struct NamedOutput {
  std::string option;
  std::string path;
};

/// Refuses an output that is the same file as an input or as another output (exit 2), then checks each
/// output's target (check_output_target in atomic_file.h: no symlink, directory, device or read-only file;
/// exit 6). Paths that do not exist yet are compared by their absolute, normalised form.
/// \throw UsageError, OutputError
void check_outputs(const std::vector<std::string>& inputs, const std::vector<NamedOutput>& outputs);

/// Whether `a` and `b` name the same file (see above).
bool same_file(const std::string& a, const std::string& b);

}  // namespace flowfold
