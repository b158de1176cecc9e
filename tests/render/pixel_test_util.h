#pragma once
// Reading back pixels of a rendered Cairo image surface (ARGB32/RGB24, native-endian words).
#include <cairo.h>

#include <cstdint>
#include <cstdlib>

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

}  // namespace flowfold::testing
