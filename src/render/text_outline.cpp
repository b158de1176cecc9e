#include "render/text_outline.h"

#include <cairo.h>
#include <pango/pangocairo.h>

#include "render/text_shaping.h"

namespace flowfold {

std::vector<std::vector<Vec2>> label_outlines(const Label& label, const std::string& family, double tolerance) {
  std::vector<std::vector<Vec2>> out;
  if (label.text.empty()) return out;
  cairo_surface_t* surface = cairo_recording_surface_create(CAIRO_CONTENT_ALPHA, nullptr);
  cairo_t* cr = cairo_create(surface);
  PangoContext* context = pango_cairo_create_context(cr);
  set_unhinted_font_options(context);
  // Shaped and placed as render.cpp's draw_label does, so engraved ids sit where printed ones do.
  const ShapedText shaped = shape_text(context, family, label.text);
  PangoLayout* layout = shaped.layout;
  const double width = shaped.width, baseline = shaped.baseline;
  if (width > 0) {
    double k = label.height / (kShapeEm * kCapHeightEm);
    if (label.max_width > 0 && width * k > label.max_width) k = label.max_width / width;
    cairo_translate(cr, label.center.x(), label.center.y());
    cairo_rotate(cr, label.angle_rad);
    cairo_scale(cr, k, k);
    cairo_move_to(cr, -width / 2, -(baseline - kShapeEm * kCapHeightEm / 2));
    pango_cairo_layout_path(cr, layout);
    cairo_identity_matrix(cr);  // read the path back in page mm
    cairo_set_tolerance(cr, tolerance);
    cairo_path_t* path = cairo_copy_path_flat(cr);
    std::vector<Vec2> loop;
    auto flush = [&] {
      if (loop.size() > 1 && (loop.front() - loop.back()).norm() < 1e-9) loop.pop_back();
      if (loop.size() >= 3) out.push_back(loop);
      loop.clear();
    };
    for (int i = 0; path->status == CAIRO_STATUS_SUCCESS && i < path->num_data; i += path->data[i].header.length) {
      const cairo_path_data_t& d = path->data[i];
      switch (d.header.type) {
        case CAIRO_PATH_MOVE_TO:
          flush();
          loop.emplace_back(path->data[i + 1].point.x, path->data[i + 1].point.y);
          break;
        case CAIRO_PATH_LINE_TO:
          loop.emplace_back(path->data[i + 1].point.x, path->data[i + 1].point.y);
          break;
        case CAIRO_PATH_CLOSE_PATH:
          flush();
          break;
        case CAIRO_PATH_CURVE_TO:  // not produced by a flat copy
          break;
      }
    }
    flush();
    cairo_path_destroy(path);
  }
  g_object_unref(layout);
  g_object_unref(context);
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
  return out;
}

}  // namespace flowfold
