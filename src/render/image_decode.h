#pragma once
// Texture images of untrusted models decoded into Cairo image surfaces: PNG through Cairo, JPEG through
// libjpeg(-turbo). A corrupt, truncated, oversized or unsupported image is never a crash: it gives no surface
// and a one-line reason.
#include <cairo.h>

#include <cstddef>
#include <string>
#include <vector>

namespace flowfold {

struct ImageDecodeOptions {
  /// Refuse images with more pixels than this before allocating anything for them (4 bytes each).
  size_t max_pixels = size_t{64} << 20;
};

struct DecodedImage {
  /// CAIRO_FORMAT_RGB24 (JPEG, opaque PNG) or CAIRO_FORMAT_ARGB32 (PNG with alpha); owned by the caller;
  /// null when the image could not be decoded.
  cairo_surface_t* surface = nullptr;
  /// Why there is no surface ("truncated JPEG (Premature end of JPEG file)", "not a PNG or JPEG image", ...).
  std::string error;
  /// Set when the image decoded but libjpeg reported corrupt data on the way (the picture may show it).
  std::string warning;
  /// True when `surface` holds the original JPEG as CAIRO_MIME_TYPE_JPEG (3- or 1-component baseline or
  /// progressive JPEG), so a PDF embeds the JPEG itself rather than re-compressed pixels.
  bool has_jpeg_mime = false;
  /// The image was refused by ImageDecodeOptions::max_pixels alone (a larger ceiling would decode it).
  bool too_large = false;
};

/// Decodes `bytes` (PNG or JPEG, told apart by their signature). Grayscale JPEGs become grey RGB; CMYK/YCCK
/// JPEGs are converted naively to RGB (Adobe's inverted CMYK when the Adobe marker says so).
/// With `attach_jpeg` a decoded 1- or 3-component JPEG keeps its encoded bytes as the surface's mime data.
DecodedImage decode_image(const std::vector<unsigned char>& bytes, bool attach_jpeg = true,
                          const ImageDecodeOptions& options = {});

bool is_png_signature(const std::vector<unsigned char>& bytes);
bool is_jpeg_signature(const std::vector<unsigned char>& bytes);

}  // namespace flowfold
