#pragma once
// The command line as people type it, before CLI11 reads it: the main job needs no command name
// (`flowfold MODEL -o OUT.pdf`, options before or after the model), and a mistyped option or command is
// refused with the closest real one ("did you mean").
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace flowfold::cli {

/// `args` (argv without the program name) with `default_command` inserted in front when the first word that
/// is neither an option nor an option's value is not a command of `app`.
/// \throw UsageError for an option no command (or its parents) knows, and for a first word that is not a file
///        but is one typo away from a command name, each with the closest name.
std::vector<std::string> normalise_arguments(const CLI::App& app, std::vector<std::string> args,
                                             const std::string& default_command);

}  // namespace flowfold::cli
