// A small scanner for the SVG our writers make, for tests: tags and attributes found with string searches.
// std::regex recurses once per character matched, so a path's d attribute of a few hundred kilobytes
// overflowed the stack under ASan; these loops do not.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace flowfold::test {

struct SvgTag {
  std::string name;   ///< element name, e.g. "path"
  bool closing = false;  ///< "</g>"
  std::string attrs;  ///< everything between the name and '>'
};

/// Every tag of an SVG document in order (comments, declarations and processing instructions skipped).
inline std::vector<SvgTag> svg_tags(std::string_view svg) {
  std::vector<SvgTag> tags;
  size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string_view::npos) {
    const size_t end = svg.find('>', pos);
    if (end == std::string_view::npos) break;
    std::string_view body = svg.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (body.empty() || body[0] == '!' || body[0] == '?') continue;
    SvgTag tag;
    if (body[0] == '/') {
      tag.closing = true;
      body.remove_prefix(1);
    }
    size_t name_end = 0;
    while (name_end < body.size() && body[name_end] != ' ' && body[name_end] != '\n' && body[name_end] != '\t' &&
           body[name_end] != '/')
      ++name_end;
    tag.name = std::string(body.substr(0, name_end));
    tag.attrs = std::string(body.substr(name_end));
    tags.push_back(std::move(tag));
  }
  return tags;
}

/// The value of attribute `key` in a tag's attribute text ("" when absent); `key` must start a word.
inline std::string svg_attr(std::string_view attrs, std::string_view key) {
  const std::string needle = std::string(key) + "=\"";
  for (size_t pos = attrs.find(needle); pos != std::string_view::npos; pos = attrs.find(needle, pos + 1)) {
    if (pos > 0 && attrs[pos - 1] != ' ' && attrs[pos - 1] != '\n' && attrs[pos - 1] != '\t') continue;
    const size_t begin = pos + needle.size(), end = attrs.find('"', begin);
    if (end == std::string_view::npos) return {};
    return std::string(attrs.substr(begin, end - begin));
  }
  return {};
}

}  // namespace flowfold::test
