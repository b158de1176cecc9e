#pragma once
// A layout option out of range, said without naming any front end's flag: the library names the option in
// words ("the margin must be ..."); a front end maps `option` to its own flag and prefixes it to `detail`.
#include <string>

#include "core/error.h"

namespace flowfold {

struct LayoutOptionError : UsageError {
  /// `option`: the LayoutOptions field at fault ("margin", "tab_width", "tab_angle", "flat_angle", "min_font",
  /// "paper"); the message is `subject` + `detail`, e.g. "the margin" + " must be at least 6.35 mm ...".
  LayoutOptionError(std::string option, const std::string& subject, std::string detail)
      : UsageError(subject + detail), option(std::move(option)), detail(std::move(detail)) {}
  std::string option;
  std::string detail;  ///< the message without its subject: " must be in (0, 50] mm", ": expected a4, ..."
};

}  // namespace flowfold
