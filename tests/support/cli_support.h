#pragma once
// Running the flowfold executable from tests, as a user's shell would, and scratch files for its outputs.
#include <filesystem>
#include <string>

namespace flowfold::test {

struct CommandResult {
  int code = -1;    ///< exit status, -1 when the process did not exit normally
  std::string out;  ///< what it printed (stdout, plus stderr when kept)
};

enum class Stderr { kKeep, kDiscard };

/// Runs `command` through the shell. With Stderr::kKeep, stderr is merged into `out`.
CommandResult run_command(const std::string& command, Stderr stderr_mode = Stderr::kKeep);

/// Runs the flowfold executable of this build with `args` (already shell-quoted where needed).
CommandResult run_flowfold(const std::string& args, Stderr stderr_mode = Stderr::kKeep);

/// A fresh empty folder under the system temp folder, unique to `name` and this process.
std::filesystem::path scratch_dir(const std::string& name);

/// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

/// The path of a bundled model, examples/NAME in the source tree.
std::string example(const std::string& name);

/// The page count pdfinfo reads from a PDF (-1 when it reads none).
int pdf_pages(const std::filesystem::path& pdf);

}  // namespace flowfold::test
