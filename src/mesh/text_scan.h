#pragma once
// Small, locale-independent helpers for the text formats (OBJ, MTL, ASCII STL/PLY, OFF): split into lines and
// whitespace tokens, parse numbers with std::from_chars (never strtod, whose result depends on the locale).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flowfold::io {

/// Splits `line` into tokens separated by spaces, tabs, '\r', '\f' or '\v'. Views into `line`.
void split_tokens(std::string_view line, std::vector<std::string_view>& tokens);

/// The next line of `text` starting at `pos` (without the '\n' or "\r\n"); advances `pos`. False at the end.
bool next_line(std::string_view text, size_t& pos, std::string_view& line);

/// Whole-token number parsing: nullopt unless all of `s` is the number. Doubles accept "nan"/"inf" and
/// a leading '+'.
std::optional<double> parse_double(std::string_view s);
std::optional<int64_t> parse_int(std::string_view s);

/// A number read from a file, for an error message: whole numbers as digits, anything a 64-bit integer cannot
/// hold (1e308, nan, inf) as "%g" would print it. Converting those to an integer is undefined behaviour.
std::string number_text(double v);

/// `s` cut to 40 characters with control and non-ASCII bytes shown as '?', for error messages.
std::string printable(std::string_view s);

}  // namespace flowfold::io
