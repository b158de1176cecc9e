#pragma once
// Reading back pixels of a rendered Cairo image surface (ARGB32/RGB24, native-endian words).
#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "layout/sheets.h"
#include "render/text_shaping.h"

namespace flowfold::testing {

struct Rgb {
  int r, g, b;
};

inline Rgb pixel(cairo_surface_t* s, int x, int y) {
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const std::uint32_t p =
      *reinterpret_cast<const std::uint32_t*>(data + y * cairo_image_surface_get_stride(s) + 4 * x);
  return {static_cast<int>((p >> 16) & 0xFF), static_cast<int>((p >> 8) & 0xFF), static_cast<int>(p & 0xFF)};
}

/// Every channel within `tol` of the other's.
inline bool close(const Rgb& a, const Rgb& b, int tol) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

/// True when page point `p` (mm) lies in an edge id's box grown by the reach of its halo (kHaloPerCapHeight of
/// its cap height) and `slack` mm of antialiasing: where its digits and halo may cover what is under them.
inline bool under_edge_id(const Page& page, const Vec2& p, double slack = 0.1) {
  for (const Label& l : page.labels) {
    if (l.kind != LabelKind::EdgeId) continue;
    const Vec2 u(std::cos(l.angle_rad), std::sin(l.angle_rad)), n(-u.y(), u.x());
    const double reach = kHaloPerCapHeight * l.height + slack;
    const Vec2 d = p - l.center;
    if (std::abs(d.dot(u)) <= l.max_width / 2 + reach && std::abs(d.dot(n)) <= l.height / 2 + reach) return true;
  }
  return false;
}

}  // namespace flowfold::testing
