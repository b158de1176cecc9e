#include "render/guide_draw.h"

#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>

#include "layout/labels.h"
#include "render/text_shaping.h"

namespace flowfold {

namespace {


void set_rgb(cairo_t* cr, const Rgba& c, double k = 1) { cairo_set_source_rgb(cr, c.r * k, c.g * k, c.b * k); }

// One label as render.cpp draws labels: cap box centred on `center`, shrunk to `max_width`; unhinted.
// `left`: the text starts where the label's estimated box starts (lines of a list read from one margin).
void draw_text(cairo_t* cr, const Label& l, const std::string& family, bool left = false) {
  PangoContext* context = pango_cairo_create_context(cr);
  set_unhinted_font_options(context);
  const ShapedText shaped = shape_text(context, family, l.text);
  g_object_unref(context);  // the layout keeps its own reference
  PangoLayout* layout = shaped.layout;
  const double width = shaped.width, baseline = shaped.baseline;
  double k = l.height / (kShapeEm * kCapHeightEm);
  if (l.max_width > 0 && width * k > l.max_width) k = l.max_width / width;
  cairo_save(cr);
  cairo_translate(cr, l.center.x(), l.center.y());
  cairo_rotate(cr, l.angle_rad);
  cairo_scale(cr, k, k);
  double x = -width / 2;
  if (left) {
    const double estimated = l.max_width > 0 ? std::min(estimate_text_width(l.text, l.height), l.max_width)
                                             : estimate_text_width(l.text, l.height);
    x = -estimated / 2 / k;
  }
  cairo_move_to(cr, x, -(baseline - kShapeEm * kCapHeightEm / 2));
  pango_cairo_show_layout(cr, layout);
  cairo_restore(cr);
  g_object_unref(layout);
}

void triangle_path(cairo_t* cr, const std::array<Vec2, 3>& p) {
  cairo_move_to(cr, p[0].x(), p[0].y());
  cairo_line_to(cr, p[1].x(), p[1].y());
  cairo_line_to(cr, p[2].x(), p[2].y());
  cairo_close_path(cr);
}

const Rgba kGrey{0.88, 0.88, 0.88, 1};
const Rgba kSeam{0.15, 0.15, 0.15, 1};

void draw_view(cairo_t* cr, const AssemblyGuide& g, const GuideView& v, const Profile& prof) {
  cairo_save(cr);
  cairo_rectangle(cr, v.box.x0, v.box.y0 - 4, v.box.width(), v.box.height() + 4);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const GuideTriangle& t : v.triangles) {
    const bool known = t.piece >= 0 && t.piece < static_cast<int>(g.pieces.size());
    Rgba c = known && !t.grey ? g.pieces[t.piece].color : kGrey;
    if (t.faded && !t.grey) c = {0.5 + 0.5 * c.r, 0.5 + 0.5 * c.g, 0.5 + 0.5 * c.b, 1};
    // Filled and outlined in its own colour: no hairline gaps between neighbouring faces in a viewer.
    set_rgb(cr, c, t.shade);
    triangle_path(cr, t.p);
    cairo_set_line_width(cr, 0.08);
    cairo_fill_preserve(cr);
    cairo_stroke(cr);
    // Seams right after their face, so nearer faces drawn later cover them where they are hidden.
    bool any = false;
    for (int k = 0; k < 3; ++k)
      if (t.seam[k]) {
        cairo_move_to(cr, t.p[k].x(), t.p[k].y());
        cairo_line_to(cr, t.p[(k + 1) % 3].x(), t.p[(k + 1) % 3].y());
        any = true;
      }
    if (any) {
      set_rgb(cr, kSeam);
      cairo_set_line_width(cr, 0.25);
      cairo_stroke(cr);
    }
  }
  if (v.ring_radius > 0) {
    cairo_new_path(cr);
    cairo_arc(cr, v.ring_center.x(), v.ring_center.y(), v.ring_radius, 0, 2 * M_PI);
    cairo_set_source_rgb(cr, 0.85, 0.1, 0.1);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  for (const Label& l : v.names) draw_text(cr, l, prof.font);
  cairo_restore(cr);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  const double cap = 2.0;
  const double w = std::min(estimate_text_width(v.caption, cap), v.box.width());
  draw_text(cr, {v.caption, Vec2(v.box.x0 + w / 2, v.box.y0 - 1.2 - cap / 2), 0, cap, v.box.width(), LabelKind::Note},
            prof.font, true);
}

}  // namespace

void draw_guide_page(cairo_t* cr, const AssemblyGuide& g, const GuidePage& page, const Profile& prof) {
  for (const GuideView& v : page.views) draw_view(cr, g, v, prof);
  for (const GuideSwatch& s : page.swatches) {
    if (s.piece < 0 || s.piece >= static_cast<int>(g.pieces.size())) continue;
    cairo_rectangle(cr, s.box.x0, s.box.y0, s.box.width(), s.box.height());
    set_rgb(cr, g.pieces[s.piece].color);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 0.1);
    cairo_stroke(cr);
  }
  for (const Label& l : page.labels) {
    const TextStyle& style = l.kind == LabelKind::Title ? prof.title
                             : l.kind == LabelKind::PageNumber ? prof.page_number
                                                                : prof.note;
    cairo_set_source_rgba(cr, style.color.r, style.color.g, style.color.b, style.color.a);
    draw_text(cr, l, style.font.empty() ? prof.font : style.font, l.kind != LabelKind::PageNumber);
  }
}

void draw_name_tag(cairo_t* cr, const Label& l, const Rgba& color) {
  const double w = std::min(estimate_text_width(l.text, l.height), l.max_width > 0 ? l.max_width : 1e9);
  const double pad = 0.35 * l.height, hw = w / 2 + pad, hh = l.height / 2 + pad, r = std::min(hh, hw) * 0.6;
  cairo_save(cr);
  cairo_translate(cr, l.center.x(), l.center.y());
  cairo_rotate(cr, l.angle_rad);
  cairo_new_sub_path(cr);
  cairo_arc(cr, hw - r, -hh + r, r, -M_PI / 2, 0);
  cairo_arc(cr, hw - r, hh - r, r, 0, M_PI / 2);
  cairo_arc(cr, -hw + r, hh - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, -hw + r, -hh + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
  set_rgb(cr, color);
  cairo_fill(cr);
  cairo_restore(cr);
}

}  // namespace flowfold
