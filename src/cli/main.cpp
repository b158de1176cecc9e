// The `flowfold` command: wires the registered subcommands, catches every error once, prints
// `flowfold: FILE: reason` and exits with the documented code (docs/cli.md).
#include <cstring>
#include <iostream>
#include <map>
#include <vector>

#include "cli/arguments.h"
#include "cli/command.h"
#include "cli/limit_option.h"
#include "cli/suggest.h"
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
               "  flowfold MODEL -o OUT.pdf   is the same as   flowfold unfold MODEL -o OUT.pdf\n"
               "  flowfold help COMMAND       every option of a command",
               "flowfold"};
  app.set_version_flag("--version", "flowfold 0.1.0");
  app.require_subcommand(1);
  app.fallthrough();  // global options (-q) may also come after the subcommand
  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "Nothing on stderr but errors");
  app.add_flag("-v,--verbose", global.verbose, "Also print what each route tried on each piece");
  add_limit_option(app, global.limit_assignments);

  std::map<std::string, std::function<int()>> runners;
  for (auto& [name, setup] : registry()) runners[name] = setup(app, global);

  // `flowfold help [COMMAND]`: the same text as --help.
  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Show the help of flowfold or of one command: flowfold help unfold");
  help->add_option("COMMAND", help_topic, "The command to explain");
  runners["help"] = [&]() -> int {
    // Not app.help(): that would explain the `help` command itself, the one parsed.
    if (help_topic.empty()) {
      std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
      return kExitOk;
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_name() == help_topic) {
        std::cout << sub->help(app.get_name());
        return kExitOk;
      }
    std::vector<std::string> names;
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
    throw UsageError("no command '" + help_topic + "'" + did_you_mean(help_topic, names));
  };

  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << app.help();
    return kExitUsage;
  }
  try {
    // `flowfold MODEL ...` without a command name is the main job, `flowfold unfold MODEL ...`, with its
    // options before or after the model.
    args = normalise_arguments(app, std::move(args), "unfold");
  } catch (const Error& e) {
    std::cerr << "flowfold: " << e.message() << "\n";
    return e.code();
  }
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector

  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "flowfold: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    global.limits = parse_limits(global.limit_assignments);  // a bad --limit costs no work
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
