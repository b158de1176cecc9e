#pragma once
// `--limit NAME=VALUE` (repeatable, any command): raise or lower one of the resource ceilings of
// docs/formats.md ("Resource ceilings"). Checked before any work; see docs/cli.md.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/resource_limits.h"

namespace flowfold::cli {

/// Adds `--limit` to `app`, collecting its values into `assignments`.
void add_limit_option(CLI::App& app, std::vector<std::string>& assignments);

/// The defaults with every `NAME=VALUE` of `assignments` applied in order (a later one wins).
/// \throw UsageError (exit 2) for a word without '=', an unknown name (with the closest one) or a value that
///        is not a whole number in the ceiling's range.
ResourceLimits parse_limits(const std::vector<std::string>& assignments);

}  // namespace flowfold::cli
