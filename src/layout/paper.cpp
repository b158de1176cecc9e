#include "layout/paper.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/error.h"
#include "layout/option_error.h"

namespace flowfold {

namespace {
bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  return ec == std::errc() && ptr == end && std::isfinite(v);
}
}  // namespace

PaperSize parse_paper(const std::string& spec) {
  std::string s;
  for (char c : spec) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "a4") return {210, 297};
  if (s == "a3") return {297, 420};
  if (s == "letter") return {215.9, 279.4};
  if (s == "legal") return {215.9, 355.6};
  // "WxH", also with the multiplication sign (UTF-8 C3 97) and an optional "mm" suffix.
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "mm") == 0) s.resize(s.size() - 2);
  size_t sep = s.find("\xc3\x97");
  size_t sep_len = 2;
  if (sep == std::string::npos) sep = s.find('x'), sep_len = 1;
  PaperSize p;
  if (sep == std::string::npos || !parse_number(s.substr(0, sep), p.width) ||
      !parse_number(s.substr(sep + sep_len), p.height))
    throw LayoutOptionError("paper", "paper size", ": expected a4, a3, letter, legal or WxH in mm, got '" + spec + "'");
  if (p.width < 50 || p.height < 50 || p.width > 5000 || p.height > 5000)
    throw LayoutOptionError("paper", "paper size", ": each side must be between 50 and 5000 mm, got '" + spec + "'");
  return p;
}

}  // namespace flowfold
