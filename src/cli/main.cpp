// The `flowfold` command: wires the registered subcommands, catches every error once, prints
// `flowfold: FILE: reason` and exits with the documented code (docs/cli.md).
#include <cstring>
#include <iostream>
#include <map>
#include <vector>

#include "cli/command.h"
#include "core/error.h"

namespace flowfold::cli {

namespace {
std::map<std::string, CommandSetup>& registry() {
  static std::map<std::string, CommandSetup> commands;
  return commands;
}
}  // namespace

Registrar::Registrar(const std::string& name, CommandSetup setup) { registry()[name] = std::move(setup); }

}  // namespace flowfold::cli

int main(int argc, char** argv) {
  using namespace flowfold;
  using namespace flowfold::cli;
  CLI::App app{"flowfold: unfold a 3D model into one-piece papercraft cutting sheets.\n"
               "  flowfold MODEL -o OUT.pdf   is the same as   flowfold unfold MODEL -o OUT.pdf"};
  app.set_version_flag("--version", "flowfold 0.1.0");
  app.require_subcommand(1);
  app.fallthrough();  // global options (-q) may also come after the subcommand
  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "Nothing on stderr but errors");
  app.add_flag("-v,--verbose", global.verbose, "Also print what each route tried on each piece");

  std::map<std::string, std::function<int()>> runners;
  for (auto& [name, setup] : registry()) runners[name] = setup(app, global);

  // `flowfold MODEL ...` without a subcommand name is the main job, `flowfold unfold MODEL ...`.
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args[0].rfind("-", 0) != 0 && !registry().count(args[0]) && registry().count("unfold"))
    args.insert(args.begin(), "unfold");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector

  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "flowfold: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    for (auto* sub : app.get_subcommands())
      if (runners.count(sub->get_name())) return runners[sub->get_name()]();
    return kExitUsage;
  } catch (const Error& e) {
    std::cerr << "flowfold: " << e.message() << "\n";
    return e.code();
  } catch (const std::bad_alloc&) {
    std::cerr << "flowfold: out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "flowfold: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
