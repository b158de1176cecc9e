#include "cli/lengths.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "core/error.h"

namespace flowfold::cli {

double parse_length_mm(const std::string& text, const std::string& option) {
  static const std::pair<const char*, double> units[] = {{"mm", 1},    {"cm", 10},         {"m", 1000},
                                                         {"in", 25.4}, {"\"", 25.4},      {"pt", 25.4 / 72}};
  const std::string bad = option + " takes a length such as 150, 150mm, 15cm or 6in, got '" + text + "'";
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || !std::isfinite(value)) throw UsageError(bad);
  std::string unit(end);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front()))) unit.erase(unit.begin());
  for (char& c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (unit.empty()) return value;
  for (const auto& [name, mm] : units)
    if (unit == name) return value * mm;
  throw UsageError(bad);
}

CLI::Validator length_mm() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          std::ostringstream mm;
          mm.precision(17);
          mm << parse_length_mm(text, "");
          text = mm.str();
          return "";
        } catch (const UsageError&) {
          return "takes a length such as 150, 150mm, 15cm or 6in, got '" + text + "'";
        }
      },
      "LENGTH");
}

}  // namespace flowfold::cli
