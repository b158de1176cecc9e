#pragma once
// Each `flowfold` subcommand lives in its own src/cli/*.cpp and registers itself here, so adding a command
// touches no other file. The default job (`flowfold IN -o OUT.pdf`) is the `unfold` command.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/resource_limits.h"

namespace flowfold::cli {

/// Global options every command sees.
struct GlobalOptions {
  bool quiet = false;    ///< -q: nothing on stderr but errors
  bool verbose = false;  ///< -v: also what each route tried on each piece (unfold)
  std::vector<std::string> limit_assignments;  ///< --limit NAME=VALUE, as given
  ResourceLimits limits;  ///< the ceilings with every --limit applied (set before any command runs)
};

/// Adds a subcommand to `app`; the returned callback runs it and returns the process exit code.
using CommandSetup = std::function<std::function<int()>(CLI::App& app, const GlobalOptions& global)>;

/// Registers a command at static-initialisation time. Use: `static Registrar reg("info", setup_info);`
struct Registrar {
  Registrar(const std::string& name, CommandSetup setup);
};

}  // namespace flowfold::cli
