#pragma once
// The model's own look on the sheets: each face filled with its material's base-colour texture mapped by
// the face's UVs (an affine image pattern per triangle, clipped to the triangle grown by a small bleed so no
// white seam shows where the blade wanders), or with the material's flat base colour when it has no
// texture. The texture is multiplied by the material's texture_factor (glTF baseColorFactor) in linear light,
// texel by texel, as a glTF viewer does. Each distinct image (and factor) is decoded once, PNG or JPEG, into one
// Cairo surface shared by all materials using it, so a PDF embeds it once (an untinted JPEG as the JPEG itself).
// UVs follow glTF (origin at the image's top-left, v down); OBJ's v (up) is flipped when read. Outside
// [0, 1] the image repeats, mirrors or clamps as the material's wrap modes say.
#include <cairo.h>

#include <array>
#include <string>
#include <vector>

#include "core/resource_limits.h"
#include "mesh/mesh.h"

namespace flowfold {

class TexturePainter {
 public:
  /// Decodes the texture of every material a face uses (PNG or JPEG, embedded bytes or file), each image once. A texture that cannot be decoded
  /// (corrupt, truncated, too large, unreadable file) falls back to the base colour, with a one-line warning
  /// naming the file (or the material, for an embedded image).
  /// One image holds at most `limits.image_pixels()`, all decoded and tinted images of this painter together
  /// at most `limits.texture_pixels()` (4 bytes each; 1 GiB by default): a texture past either is painted
  /// in its material's base colour, with a warning naming the ceiling.
  explicit TexturePainter(const Mesh& mesh, const ResourceLimits& limits = {});
  ~TexturePainter();
  TexturePainter(const TexturePainter&) = delete;
  TexturePainter& operator=(const TexturePainter&) = delete;

  /// Whether face `f` has anything to paint: a texture with UVs, or a material (flat colour).
  bool paints(int f) const;
  /// Whether any face does.
  bool any() const;

  /// Fills mesh face `f` drawn at `corners` (page mm, same corner order as mesh.faces[f], cairo's user space
  /// in mm), grown outward by `bleed` mm (corners sharper than about 29° bevelled at that distance).
  void paint_face(cairo_t* cr, int f, const std::array<Vec2, 3>& corners, double bleed = 0.15) const;

  /// Fills `polygon` (a glue tab) with face `f`'s texture continued across the plane: `corners` place `f`
  /// on the page as seen through the tab (the face the tab is glued under, unfolded next to it).
  void paint_polygon(cairo_t* cr, int f, const std::array<Vec2, 3>& corners, const std::vector<Vec2>& polygon) const;

  const std::vector<std::string>& warnings() const { return warnings_; }
  const Mesh& mesh() const { return mesh_; }

 private:
  void set_source(cairo_t* cr, int f, const std::array<Vec2, 3>& corners) const;
  const Mesh& mesh_;
  std::vector<cairo_surface_t*> images_;          ///< distinct decoded images, owned
  std::vector<cairo_surface_t*> surfaces_;        ///< per material, into images_, null without a usable texture
  std::vector<cairo_extend_t> face_extend_;       ///< per face: how its material's image continues past [0, 1]
  std::vector<std::string> warnings_;
};

/// A linear colour component in [0, 1] as sRGB (glTF base colours are linear; images and pages are sRGB).
double linear_to_srgb(double c);
/// The inverse: an sRGB component in [0, 1] as linear light.
double srgb_to_linear(double c);

}  // namespace flowfold
