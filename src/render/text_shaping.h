#pragma once
// Label text as every renderer shapes it (print pages, the assembly guide, DXF engraving): Pango layouts at
// one fixed size with hinting off, so that scaling them to each label is exact and all outputs agree.
#include <pango/pangocairo.h>

#include <string>

namespace flowfold {

constexpr double kCapHeightEm = 0.729;  // DejaVu Sans cap height per em; labels give their cap height in mm
constexpr double kShapeEm = 10.0;       // text is shaped once at this size (mm) and scaled per label
/// A halo's reach around a label's glyphs (TextStyle::halo), per mm of its cap height: a stroke's width of clear
/// texture round each digit, narrow enough that neighbouring ids' halos seldom meet.
constexpr double kHaloPerCapHeight = 0.2;

/// Hinting of outlines and metrics off on `context`; `gray_antialias` for raster output.
void set_unhinted_font_options(PangoContext* context, bool gray_antialias = false);

struct ShapedText {
  PangoLayout* layout;  ///< owned by the caller (g_object_unref)
  double width;         ///< logical width, mm at kShapeEm
  double baseline;      ///< from the layout's top, mm at kShapeEm
};

/// `text` in font `family` at kShapeEm on `context`.
ShapedText shape_text(PangoContext* context, const std::string& family, const std::string& text);

}  // namespace flowfold
