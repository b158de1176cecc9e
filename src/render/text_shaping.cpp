#include "render/text_shaping.h"

namespace flowfold {

void set_unhinted_font_options(PangoContext* context, bool gray_antialias) {
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  if (gray_antialias) cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  pango_cairo_context_set_font_options(context, fo);
  cairo_font_options_destroy(fo);
}

ShapedText shape_text(PangoContext* context, const std::string& family, const std::string& text) {
  PangoLayout* layout = pango_layout_new(context);
  PangoFontDescription* desc = pango_font_description_from_string(family.c_str());
  pango_font_description_set_absolute_size(desc, kShapeEm * PANGO_SCALE);
  pango_layout_set_font_description(layout, desc);
  pango_font_description_free(desc);
  pango_layout_set_text(layout, text.c_str(), -1);
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  return {layout, logical.width / static_cast<double>(PANGO_SCALE),
          pango_layout_get_baseline(layout) / static_cast<double>(PANGO_SCALE)};
}

}  // namespace flowfold
