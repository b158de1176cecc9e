#include "cli/limit_option.h"

#include "cli/suggest.h"
#include "core/error.h"

namespace flowfold::cli {

namespace {

std::string known_names() {
  std::string out;
  for (const LimitInfo& i : limit_infos()) out += (out.empty() ? "" : ", ") + std::string(i.name);
  return out;
}

const LimitInfo* find_limit(const std::string& name) {
  for (const LimitInfo& i : limit_infos())
    if (name == i.name) return &i;
  return nullptr;
}

// Digits only: no sign, no exponent, no units, nothing past the range's 20 digits.
bool parse_count(const std::string& text, uint64_t& value) {
  if (text.empty() || text.size() > 19) return false;
  value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    value = value * 10 + static_cast<uint64_t>(c - '0');
  }
  return true;
}

}  // namespace

void add_limit_option(CLI::App& app, std::vector<std::string>& assignments) {
  app.add_option("--limit", assignments,
                 "Raise or lower a resource ceiling, NAME=VALUE, repeatable: " + known_names() +
                     " (docs/formats.md, Resource ceilings)")
      ->type_name("NAME=VALUE")
      ->expected(1)  // one word per --limit: `--limit pages=5000 model.obj` leaves the model alone
      ->take_all();
}

ResourceLimits parse_limits(const std::vector<std::string>& assignments) {
  ResourceLimits limits;
  for (const std::string& a : assignments) {
    const size_t eq = a.find('=');
    if (eq == std::string::npos)
      throw UsageError("--limit '" + a + "': expected NAME=VALUE, e.g. --limit pages=5000 (" + known_names() + ")");
    const std::string name = a.substr(0, eq), text = a.substr(eq + 1);
    const LimitInfo* info = find_limit(name);
    if (info == nullptr) {
      std::vector<std::string> names;
      for (const LimitInfo& i : limit_infos()) names.push_back(i.name);
      throw UsageError("--limit " + a + ": no ceiling '" + name + "' (" + known_names() + ")" + did_you_mean(name, names));
    }
    uint64_t value = 0;
    if (!parse_count(text, value) || !set_limit(limits, name, value))
      throw UsageError("--limit " + a + ": " + name + " must be a whole number from " + std::to_string(info->min) +
                       " to " + std::to_string(info->max) + " (" + info->what + ")");
  }
  return limits;
}

}  // namespace flowfold::cli
