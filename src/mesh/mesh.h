#pragma once
// The triangle mesh every stage works on: welded vertex positions, triangles with stable face ids,
// and what the print stage needs to put textures on the sheets (UVs per corner, materials).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace flowfold {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

/// How a texture continues outside UV [0, 1] along one axis (glTF sampler wrapS/wrapT; OBJ `-clamp on`).
enum class TextureWrap { repeat, mirrored_repeat, clamp_to_edge };

/// A material as the input describes it: base colour and an optional base-colour texture.
struct Material {
  std::string name;
  std::array<double, 4> base_color{1.0, 1.0, 1.0, 1.0};  ///< linear RGBA in [0, 1]
  std::string texture_path;                              ///< resolved path inside the model's folder, or empty
  std::vector<unsigned char> texture_bytes;              ///< encoded image (PNG/JPEG) when embedded, else empty
  std::string texture_mime;                              ///< "image/png", "image/jpeg" or empty
  /// Linear RGB factor the texture is multiplied by (glTF baseColorFactor; 1 for OBJ, whose viewers show
  /// map_Kd as it is, without Kd).
  std::array<double, 3> texture_factor{1.0, 1.0, 1.0};
  TextureWrap wrap_u = TextureWrap::repeat;  ///< along the image's width
  TextureWrap wrap_v = TextureWrap::repeat;  ///< along the image's height
  bool nearest = false;  ///< texels drawn as sharp squares (glTF magFilter NEAREST: pixel art), else smoothed

  bool has_texture() const { return !texture_bytes.empty() || !texture_path.empty(); }
};

/// A triangle mesh. Faces are counter-clockwise seen from outside.
/// Invariants: every entry of `faces` indexes `positions`; `face_id`, `face_material`, `face_polygon` and
/// (when not empty) `corner_uv` have one entry per face.
struct Mesh {
  std::vector<Vec3> positions;      ///< #V welded vertex positions, model units
  std::vector<Triangle> faces;      ///< #F triangles, corner k is positions[faces[f][k]]
  std::vector<int> face_id;         ///< #F input face id: 0-based, input order after triangulation
  std::vector<int> face_polygon;    ///< #F input polygon the triangle came from (OBJ/OFF/PLY n-gons)
  std::vector<int> face_material;   ///< #F index into `materials`, -1 for none
  /// #F×3 texture coordinates per corner, or empty. glTF's convention for every format: (0, 0) is the image's
  /// top-left corner and v grows downwards (OBJ and PLY, whose v grows upwards, are flipped on reading).
  std::vector<std::array<Eigen::Vector2f, 3>> corner_uv;
  std::vector<Material> materials;
  std::string source_path;          ///< the file it was read from (for messages)

  int num_vertices() const { return static_cast<int>(positions.size()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
  bool has_uv() const { return !corner_uv.empty(); }

  Vec3 corner(int f, int k) const { return positions[faces[f][k]]; }
  /// Appends a face with the next input id and no material or UVs (for generated meshes).
  void add_face(int a, int b, int c);
};

/// Axis-aligned bounding box of the positions; min > max when empty.
struct BoundingBox {
  Vec3 min{Vec3::Constant(1e300)};
  Vec3 max{Vec3::Constant(-1e300)};
  bool empty() const { return min.x() > max.x(); }
  double diagonal() const { return empty() ? 0.0 : (max - min).norm(); }
  /// Size along each axis; zero when empty.
  Vec3 extent() const { return empty() ? Vec3(0, 0, 0) : Vec3(max - min); }
  Vec3 center() const { return 0.5 * (min + max); }
};
BoundingBox bounding_box(const std::vector<Vec3>& positions);

/// Mean 3D edge length over the faces' edges (each edge once per face using it); 0 without faces.
double mean_edge_length(const Mesh& mesh);

/// Twice the signed area vector (cross product of two edges) of face f with the given positions.
Vec3 face_area_vector(const std::vector<Vec3>& positions, const Triangle& t);
double face_area(const std::vector<Vec3>& positions, const Triangle& t);

}  // namespace flowfold
