#include "cli/arguments.h"

#include <filesystem>

#include "cli/suggest.h"
#include "core/error.h"

namespace flowfold::cli {

namespace {

// The option `name` ("--paper", "-o") of `cmd` or of a command above it (global options fall through).
const CLI::Option* find_option(const CLI::App* cmd, const std::string& name) {
  for (const CLI::App* c = cmd; c != nullptr; c = c->get_parent())
    if (const CLI::Option* o = const_cast<CLI::App*>(c)->get_option_no_throw(name)) return o;
  return nullptr;
}

bool takes_value(const CLI::Option* o) { return o->get_items_expected_max() > 0; }

std::vector<std::string> option_names(const CLI::App* cmd) {
  std::vector<std::string> names;
  for (const CLI::App* c = cmd; c != nullptr; c = c->get_parent())
    for (const CLI::Option* o : c->get_options()) {
      for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
      for (const std::string& s : o->get_snames()) names.push_back("-" + s);
    }
  return names;
}

std::vector<std::string> command_names(const CLI::App* cmd) {
  std::vector<std::string> names;
  for (const CLI::App* sub : const_cast<CLI::App*>(cmd)->get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

const CLI::App* find_command(const CLI::App* cmd, const std::string& name) {
  for (const CLI::App* sub : const_cast<CLI::App*>(cmd)->get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return sub;
  return nullptr;
}

// Whether `word` (an option of `cmd`, or a cluster of short flags like -qv, or -ofile) is known; and when it
// takes its value from the next word.
bool known_option(const CLI::App* cmd, const std::string& word, bool& value_follows) {
  value_follows = false;
  const size_t eq = word.find('=');
  const std::string name = word.substr(0, eq);
  if (const CLI::Option* o = find_option(cmd, name)) {
    value_follows = eq == std::string::npos && takes_value(o);
    return true;
  }
  if (name.size() <= 2 || name[1] == '-') return false;
  // -qv (flags) or -oout.pdf (a short option and its value)
  for (size_t i = 1; i < name.size(); ++i) {
    const CLI::Option* o = find_option(cmd, std::string("-") + name[i]);
    if (o == nullptr) return false;
    if (takes_value(o)) return true;
  }
  return true;
}

}  // namespace

std::vector<std::string> normalise_arguments(const CLI::App& app, std::vector<std::string> args,
                                             const std::string& default_command) {
  const CLI::App* cmd = &app;
  bool chosen = false;  // the top-level command is known (named, or the default)
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& word = args[i];
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-') {
      // Before the command is known, an option may belong to the default command (options before the model).
      const CLI::App* scope = chosen ? cmd : find_command(&app, default_command);
      bool value_follows = false;
      if (!known_option(scope ? scope : cmd, word, value_follows) &&
          !(scope && known_option(cmd, word, value_follows))) {
        const std::string name = word.substr(0, word.find('='));
        throw UsageError("unknown option '" + name + "'" + did_you_mean(name, option_names(scope ? scope : cmd)));
      }
      if (value_follows) ++i;
      continue;
    }
    if (const CLI::App* sub = find_command(cmd, word)) {
      cmd = sub;
      chosen = true;
      continue;
    }
    if (chosen) continue;  // a positional of the command (the model, a folder)
    // Not a command: the model of the main job, unless it is no file and reads as a mistyped command.
    const std::string close = closest_word(word, command_names(&app));
    std::error_code ec;
    if (!close.empty() && !std::filesystem::exists(word, ec) && word.find('.') == std::string::npos &&
        word.find('/') == std::string::npos)
      throw UsageError("unknown command '" + word + "'; did you mean '" + close + "'?");
    args.insert(args.begin(), default_command);
    cmd = find_command(&app, default_command);
    chosen = true;
    ++i;
    if (cmd == nullptr) break;
  }
  return args;
}

}  // namespace flowfold::cli
