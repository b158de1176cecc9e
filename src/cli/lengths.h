#pragma once
// Lengths on the command line: a number in millimetres, or with a unit as people write them on rulers:
// 150, 150mm, 15cm, 0.15m, 6in, 6", 425pt.
#include <CLI/CLI.hpp>
#include <string>

namespace flowfold::cli {

/// The length `text` in mm. \throw UsageError naming `option` for text that is not a finite number with an
/// optional unit (mm, cm, m, in, ", pt).
double parse_length_mm(const std::string& text, const std::string& option);

/// A CLI11 transform that turns the option's text into plain millimetres (so "15cm" reads as 150).
CLI::Validator length_mm();

}  // namespace flowfold::cli
