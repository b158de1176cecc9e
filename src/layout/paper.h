#pragma once
// Paper sizes by name or as "WxH" in millimetres.
#include <string>

#include "layout/option_error.h"

namespace flowfold {

struct PaperSize {
  double width = 210, height = 297;  ///< mm, portrait as named (width <= height for the named sizes)
};

/// "a4", "a3", "letter", "legal" (any case) or "WxH" / "W×H" in mm (e.g. "300x200").
/// \throw LayoutOptionError (option "paper") for an unknown name or a size outside 50..5000 mm.
PaperSize parse_paper(const std::string& spec);

}  // namespace flowfold
