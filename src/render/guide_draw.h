#pragma once
// Draws the pages of an assembly guide (render/guide.h) with Cairo, in mm (the caller sets the transform):
// every view's faces back to front in their piece's colour, lit, seams between pieces dark, the names over
// them; colour swatches and text of the list. Vector in PDF and SVG.
#include <cairo.h>

#include "render/guide.h"
#include "render/profile.h"

namespace flowfold {

void draw_guide_page(cairo_t* cr, const AssemblyGuide& guide, const GuidePage& page, const Profile& profile);

/// The coloured tag behind piece label `l` on a sheet (sized from its cap height and text), in `color`.
void draw_name_tag(cairo_t* cr, const Label& l, const Rgba& color);

}  // namespace flowfold
