#include "render/profile.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/read_file.h"

namespace flowfold {

const std::map<std::string, std::string>& builtin_profiles();  // generated from templates/*.ini

namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

class Parser {
 public:
  Parser(std::string origin, int line) : origin_(std::move(origin)), line_(line) {}
  [[noreturn]] void fail(const std::string& why) const {
    throw UsageError("profile " + origin_ + ", line " + std::to_string(line_) + ": " + why);
  }
  double number(const std::string& v, double lo, double hi) const {
    double x = 0;
    const char* end = v.data() + v.size();
    auto [ptr, ec] = std::from_chars(v.data(), end, x);
    if (ec != std::errc() || ptr != end || !std::isfinite(x)) fail("expected a number, got '" + v + "'");
    if (x < lo || x > hi) fail("value " + v + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  bool boolean(const std::string& v) const {
    if (v == "yes" || v == "true" || v == "1") return true;
    if (v == "no" || v == "false" || v == "0") return false;
    fail("expected yes or no, got '" + v + "'");
  }
  Rgba color(const std::string& v) const {
    auto hex = [&](size_t i) {
      int x = 0;
      auto [ptr, ec] = std::from_chars(v.data() + i, v.data() + i + 2, x, 16);
      if (ec != std::errc() || ptr != v.data() + i + 2) fail("bad colour '" + v + "' (expected #RRGGBB or #RRGGBBAA)");
      return x / 255.0;
    };
    if (v.size() != 7 && v.size() != 9) fail("bad colour '" + v + "' (expected #RRGGBB or #RRGGBBAA)");
    if (v[0] != '#') fail("bad colour '" + v + "' (expected #RRGGBB or #RRGGBBAA)");
    return {hex(1), hex(3), hex(5), v.size() == 9 ? hex(7) : 1.0};
  }
  std::vector<double> dash(const std::string& v) const {
    std::vector<double> out;
    std::istringstream in(v);
    std::string item;
    while (in >> item) out.push_back(number(item, 0.01, 100));
    return out;
  }

 private:
  std::string origin_;
  int line_;
};

void set_line(LineStyle& s, const std::string& key, const std::string& v, const Parser& p) {
  if (key == "draw") s.draw = p.boolean(v);
  else if (key == "color") s.color = p.color(v);
  else if (key == "width") s.width = p.number(v, 0.001, 10);
  else if (key == "dash") s.dash = p.dash(v);
  else p.fail("unknown key '" + key + "' for a line (draw, color, width, dash)");
}
void set_fill(FillStyle& s, const std::string& key, const std::string& v, const Parser& p) {
  if (key == "draw") s.draw = p.boolean(v);
  else if (key == "color") s.color = p.color(v);
  else p.fail("unknown key '" + key + "' for a fill (draw, color)");
}
void set_text(TextStyle& s, const std::string& key, const std::string& v, const Parser& p) {
  if (key == "draw") s.draw = p.boolean(v);
  else if (key == "color") s.color = p.color(v);
  else if (key == "font") s.font = v;
  else if (key == "halo") s.halo = p.color(v);
  else p.fail("unknown key '" + key + "' for text (draw, color, font, halo)");
}

}  // namespace

Profile parse_profile(const std::string& text, const std::string& origin) {
  Profile prof;
  const std::map<std::string, LineStyle*> lines = {
      {"cut", &prof.cut},           {"mountain", &prof.mountain},   {"valley", &prof.valley},
      {"tab_fold", &prof.tab_fold}, {"frame", &prof.frame},         {"scale_bar", &prof.scale_bar},
      {"crop_mark", &prof.crop_mark}};
  const std::map<std::string, FillStyle*> fills = {{"tab", &prof.tab}, {"face", &prof.face}};
  const std::map<std::string, TextStyle*> texts = {{"edge_id", &prof.edge_id},         {"piece_label", &prof.piece_label},
                                                   {"title", &prof.title},             {"note", &prof.note},
                                                   {"page_number", &prof.page_number}};
  std::istringstream in(text);
  std::string raw, section;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const Parser p(origin, line_no);
    // '#' starts a comment, except at the start of a value (a colour): "color = #000000  # black".
    std::string line = raw;
    const size_t hash = raw.find('#');
    const size_t eq = raw.find('=');
    if (hash != std::string::npos && (eq == std::string::npos || hash < eq)) {
      line = raw.substr(0, hash);
    } else if (eq != std::string::npos) {
      const std::string value = trim(raw.substr(eq + 1));
      const size_t comment = value.find_first_of('#', value.empty() || value[0] != '#' ? 0 : 1);
      line = raw.substr(0, eq + 1) + (comment == std::string::npos ? value : value.substr(0, comment));
    }
    line = trim(line);
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']') p.fail("expected [section]");
      section = trim(line.substr(1, line.size() - 2));
      if (section != "page" && section != "layout" && section != "cutter" && !lines.count(section) && !fills.count(section) &&
          !texts.count(section))
        p.fail("unknown section [" + section + "]");
      continue;
    }
    const size_t e = line.find('=');
    if (e == std::string::npos) p.fail("expected key = value");
    const std::string key = trim(line.substr(0, e)), value = trim(line.substr(e + 1));
    if (section.empty()) p.fail("key '" + key + "' before any [section]");
    if (section == "page") {
      if (key == "background") prof.background = p.color(value);
      else if (key == "font") prof.font = value;
      else p.fail("unknown key '" + key + "' in [page] (background, font)");
    } else if (section == "layout") {
      if (key == "tabs") {
        if (value != "none" && value != "one" && value != "both" && value != "alternate")
          p.fail("tabs must be none, one, both or alternate");
        prof.tabs = value;
      } else if (key == "tab_width") prof.tab_width = p.number(value, 0.1, 50);
      else if (key == "tab_angle") prof.tab_angle = p.number(value, 5, 90);
      else if (key == "paper") prof.paper = value;
      else if (key == "margin") prof.margin = p.number(value, 6.35, 100);
      else p.fail("unknown key '" + key + "' in [layout] (tabs, tab_width, tab_angle, paper, margin)");
    } else if (section == "cutter") {
      if (key == "svg") {
        if (value != "plain" && value != "drawing") p.fail("svg must be plain or drawing");
        prof.cutter.plain_svg = value == "plain";
      } else if (key == "cut_file") prof.cutter.cut_file = p.boolean(value);
      else if (key == "marks") {
        if (value != "none" && value != "silhouette") p.fail("marks must be none or silhouette");
        prof.cutter.marks = value;
      } else if (key == "perforation") prof.cutter.perforation = p.dash(value);
      else if (key == "engrave") prof.cutter.engrave = p.boolean(value);
      else if (key == "order") {
        if (value != "travel" && value != "tools") p.fail("order must be travel or tools");
        prof.cutter.group_tools = value == "tools";
      } else if (key == "mountain" || key == "valley" || key == "tab_fold") {
        if (value != "score" && value != "perforate" && value != "skip")
          p.fail(key + " must be score, perforate or skip");
        (key == "mountain" ? prof.cutter.mountain : key == "valley" ? prof.cutter.valley : prof.cutter.tab_fold) = value;
      } else p.fail("unknown key '" + key + "' in [cutter] (svg, cut_file, marks, perforation, mountain, valley, tab_fold, order, engrave)");
    } else if (lines.count(section)) set_line(*lines.at(section), key, value, p);
    else if (fills.count(section)) set_fill(*fills.at(section), key, value, p);
    else set_text(*texts.at(section), key, value, p);
  }
  // Fold actions not given follow the perforation pattern; perforating needs one.
  for (std::string* action : {&prof.cutter.mountain, &prof.cutter.valley, &prof.cutter.tab_fold}) {
    if (action->empty()) *action = prof.cutter.perforation.empty() ? "score" : "perforate";
    if (*action == "perforate" && prof.cutter.perforation.empty())
      throw UsageError("profile " + origin + ": [cutter] perforate needs a pattern: perforation = ON OFF (mm)");
  }
  return prof;
}

std::vector<std::string> builtin_profile_names() {
  std::vector<std::string> names;
  for (const auto& [name, text] : builtin_profiles()) names.push_back(name);
  return names;
}

Profile load_profile(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 4 && name_or_path.compare(name_or_path.size() - 4, 4, ".ini") == 0);
  if (!is_path) {
    const auto& builtins = builtin_profiles();
    auto it = builtins.find(name_or_path);
    if (it == builtins.end()) {
      std::string known;
      for (const auto& n : builtin_profile_names()) known += (known.empty() ? "" : ", ") + n;
      throw UsageError("unknown profile '" + name_or_path + "' (built in: " + known + "; or give a .ini file)");
    }
    Profile p = parse_profile(it->second, name_or_path);
    p.name = name_or_path;
    return p;
  }
  // A profile is a few hundred bytes of text: a directory, a device (/dev/zero) or anything over 1 MiB is refused.
  FileRead file = read_regular_file(name_or_path, uintmax_t{1} << 20);
  if (!file.error.empty()) throw UsageError("profile " + name_or_path + ": " + file.error);
  Profile p = parse_profile(file.bytes, name_or_path);
  p.name = name_or_path;
  return p;
}

}  // namespace flowfold
