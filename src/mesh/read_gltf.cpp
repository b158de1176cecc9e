// glTF 2.0 (.gltf JSON and .glb) through tinygltf, with our own file access and our own checks of what
// tinygltf accepts silently: external references outside the model's folder, accessor bounds, index range,
// node cycles, compression extensions we cannot read. Images are never decoded here (only kept as bytes or
// a path for the print stage).
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/read_file.h"
#include "mesh/readers.h"
#include "mesh/safe_path.h"
#include "mesh/text_scan.h"

namespace flowfold::io {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The ceilings of ResourceLimits this reader checks: triangles after instancing by nodes (more is a hostile
// file, or one we could never unfold anyway); node instances visited (a node listed many times as a child of
// a node listed many times multiplies); elements of accessors without a bufferView (zeros a sparse part may
// override), which have no bytes behind them, so a tiny file could claim billions: all of them together,
// over every instance that reads them, may number at most `sparse` or 16 per byte of the file, whichever
// is larger.
constexpr int kMaxNodeDepth = 256;
constexpr size_t kUnbackedElementsPerByte = 16;

struct Access {
  const ReadContext* context;
  std::string root;  // canonical model folder, empty when no external files are allowed
  std::set<std::string> buffer_files;  // canonical paths of the external buffers (check_json)
};

bool fs_file_exists(const std::string& path, void* user) {
  const Access& a = *static_cast<Access*>(user);
  if (a.root.empty()) return false;
  std::error_code ec;
  fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  std::string s = p.string();
  if (s.compare(0, a.root.size(), a.root) != 0) return false;
  return fs::is_regular_file(p, ec);
}

std::string fs_expand(const std::string& path, void*) { return path; }

bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  if (!fs_file_exists(path, user)) {
    if (err) *err += "file not found or outside the model's folder: " + path + "\n";
    return false;
  }
  // Only buffers are read here. An external image is read (once, and only if a face shows it) by the print
  // stage from Material::texture_path; tinygltf keeps its uri when this read fails.
  std::error_code ec;
  const Access& a = *static_cast<Access*>(user);
  if (!a.buffer_files.count(fs::weakly_canonical(path, ec).string())) return false;
  FileRead r = read_regular_file(path, a.context->limits.file_bytes());
  if (r.too_large) r.error += " " + raise_hint("file");
  if (!r.error.empty()) {
    if (err) *err += "cannot read " + path + ": " + r.error + "\n";
    return false;
  }
  out->assign(r.bytes.begin(), r.bytes.end());
  return true;
}

bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "flowfold never writes while reading a model\n";
  return false;
}

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

// What embedded images may keep: the bytes of the images a material's base colour shows, in all no more than
// the file and its buffers hold (several image entries on one large bufferView would each copy it).
struct ImageBudget {
  std::vector<char> used;  // per image index: a material's base-colour texture shows it
  uint64_t left = 0;
};

// Keeps the encoded bytes; decoding untrusted images is the print stage's business (and only if it needs them).
bool keep_image_bytes(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                      const unsigned char* bytes, int size, void* user) {
  ImageBudget& budget = *static_cast<ImageBudget*>(user);
  image->as_is = true;
  if (index < 0 || index >= static_cast<int>(budget.used.size()) || !budget.used[index] || size <= 0) return true;
  // An external image is printed from its path (a file that is also a buffer does reach here): no copy.
  if (!image->uri.empty() && !is_data_uri(image->uri)) return true;
  if (static_cast<uint64_t>(size) > budget.left) {
    if (err) *err += "embedded images copy more bytes than the file and its buffers hold\n";
    return false;
  }
  budget.left -= static_cast<uint64_t>(size);
  image->image.assign(bytes, bytes + size);
  return true;
}

// Which images a material's base-colour texture shows (the only ones whose bytes are kept).
std::vector<char> base_color_images(const Json& j) {
  std::vector<char> used(j.contains("images") && j["images"].is_array() ? j["images"].size() : 0, 0);
  if (!j.contains("materials") || !j["materials"].is_array() || !j.contains("textures") || !j["textures"].is_array())
    return used;
  const Json& textures = j["textures"];
  for (const Json& m : j["materials"]) {
    if (!m.is_object() || !m.contains("pbrMetallicRoughness")) continue;
    const Json& pbr = m["pbrMetallicRoughness"];
    if (!pbr.is_object() || !pbr.contains("baseColorTexture") || !pbr["baseColorTexture"].is_object()) continue;
    const Json& info = pbr["baseColorTexture"];
    if (!info.contains("index") || !info["index"].is_number_integer()) continue;
    const int64_t t = info["index"].get<int64_t>();
    if (t < 0 || t >= static_cast<int64_t>(textures.size()) || !textures[t].is_object()) continue;
    const Json& tex = textures[t];
    if (!tex.contains("source") || !tex["source"].is_number_integer()) continue;
    const int64_t src = tex["source"].get<int64_t>();
    if (src >= 0 && src < static_cast<int64_t>(used.size())) used[src] = 1;
  }
  return used;
}

// The JSON chunk of a GLB (for our checks before tinygltf sees the file).
std::string_view glb_json(std::string_view bytes, const std::string& path) {
  if (bytes.size() < 20) throw InputError(path, "truncated GLB: shorter than its header");
  uint32_t version, length, chunk_length, chunk_type;
  std::memcpy(&version, bytes.data() + 4, 4);
  if (version != 2)
    throw InputError(path, "GLB version " + std::to_string(version) +
                               " is not supported, only glTF 2.0 (convert it, e.g. with Blender or gltf-pipeline)");
  std::memcpy(&length, bytes.data() + 8, 4);
  std::memcpy(&chunk_length, bytes.data() + 12, 4);
  std::memcpy(&chunk_type, bytes.data() + 16, 4);
  if (length > bytes.size()) throw InputError(path, "truncated GLB: header claims " + std::to_string(length) +
                                                       " bytes, the file has " + std::to_string(bytes.size()));
  if (chunk_type != 0x4E4F534Au) throw InputError(path, "GLB whose first chunk is not JSON");
  if (uint64_t{chunk_length} + 20 > length) throw InputError(path, "truncated GLB: JSON chunk longer than the file");
  return bytes.substr(20, chunk_length);
}


// Extensions a file may require that we honour (texture transform, quantized attributes read as any
// component type) or that only change shading a paper model cannot show (unlit).
const std::set<std::string>& understood_extensions() {
  static const std::set<std::string> kUnderstood = {"KHR_texture_transform", "KHR_mesh_quantization",
                                                     "KHR_materials_unlit"};
  return kUnderstood;
}

uint64_t json_size(const Json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return 0;
  const Json& v = object[key];
  return v.is_number_unsigned() ? v.get<uint64_t>() : v.is_number_integer() && v.get<int64_t>() >= 0 ? v.get<uint64_t>() : 0;
}

// tinygltf hands an image's bufferView to the image callback without checking it against its buffer; the
// declared byteLength is what tinygltf makes the buffer hold, so the check can be made on the JSON.
void check_image_views(const Json& j, const ReadContext& context) {
  if (!j.contains("images") || !j["images"].is_array()) return;
  const Json empty = Json::array();
  const Json& views = j.contains("bufferViews") && j["bufferViews"].is_array() ? j["bufferViews"] : empty;
  const Json& buffers = j.contains("buffers") && j["buffers"].is_array() ? j["buffers"] : empty;
  for (size_t i = 0; i < j["images"].size(); ++i) {
    const Json& image = j["images"][i];
    if (!image.is_object() || !image.contains("bufferView") || !image["bufferView"].is_number_integer()) continue;
    const int64_t v = image["bufferView"].get<int64_t>();
    if (v < 0 || v >= static_cast<int64_t>(views.size()) || !views[v].is_object()) continue;  // tinygltf refuses
    const Json& view = views[v];
    const int64_t b = view.contains("buffer") && view["buffer"].is_number_integer() ? view["buffer"].get<int64_t>() : -1;
    if (b < 0 || b >= static_cast<int64_t>(buffers.size())) continue;  // tinygltf refuses
    const uint64_t offset = json_size(view, "byteOffset"), length = json_size(view, "byteLength");
    const uint64_t room = json_size(buffers[b], "byteLength");
    if (offset > room || length > room - offset)
      throw InputError(context.path, "image " + std::to_string(i) + ": bufferView " + std::to_string(v) +
                                         " (" + std::to_string(offset) + " + " + std::to_string(length) +
                                         " bytes) lies outside buffer " + std::to_string(b) + " (" +
                                         std::to_string(room) + " bytes)");
  }
}

// Our checks on the raw JSON. Fills `buffer_files` with the canonical paths of the external buffers (the only
// external files read while loading: images are the print stage's). `text_bytes`: the whole file's size.
void check_json(std::string_view text, uint64_t text_bytes, const ReadContext& context,
                std::set<std::string>& buffer_files, ImageBudget& images) {
  if (size_t at = json_too_deep_at(text); at != std::string_view::npos)
    throw InputError(context.path, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (at byte " +
                                       std::to_string(at) + ")");
  Json j = Json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(context.path, "not valid glTF JSON");
  if (!j.contains("asset")) throw InputError(context.path, "glTF without \"asset\" (not a glTF 2.0 file)");
  if (j["asset"].is_object() && j["asset"].contains("version")) {
    const Json& v = j["asset"]["version"];
    std::string version = v.is_string() ? v.get<std::string>() : v.dump();
    if (version.empty() || version[0] != '2')
      throw InputError(context.path, "glTF version " + printable(version) + " is not supported, only glTF 2.0 (convert it, "
                                     "e.g. with Blender or gltf-pipeline)");
  }
  static const std::set<std::string> kUnreadable = {"KHR_draco_mesh_compression", "EXT_meshopt_compression",
                                                     "KHR_meshopt_compression"};
  if (j.contains("extensionsRequired") && j["extensionsRequired"].is_array())
    for (const Json& e : j["extensionsRequired"]) {
      if (!e.is_string()) continue;
      const std::string name = e.get<std::string>();
      if (kUnreadable.count(name))
        throw InputError(context.path, "uses the compression extension " + name +
                                           ", which flowfold cannot read; export the model uncompressed");
      // The glTF specification: a loader must refuse a file requiring an extension it does not support.
      if (!understood_extensions().count(name))
        throw InputError(context.path, "requires the glTF extension " + printable(name) +
                                           ", which flowfold does not support");
    }
  check_image_views(j, context);
  // tinygltf skips a mesh whose primitives are not an array, which left only "without any triangles".
  if (j.contains("meshes") && j["meshes"].is_array())
    for (size_t m = 0; m < j["meshes"].size(); ++m) {
      const Json& mesh = j["meshes"][m];
      if (mesh.is_object() && mesh.contains("primitives") && !mesh["primitives"].is_array())
        throw InputError(context.path, "invalid glTF: mesh " + std::to_string(m) + ": \"primitives\" must be an array (found: " +
                                           mesh["primitives"].type_name() + ")");
    }
  uint64_t claimed = 0, held = text_bytes;
  for (const char* key : {"buffers", "images"}) {
    if (!j.contains(key) || !j[key].is_array()) continue;
    int index = 0;
    for (const Json& b : j[key]) {
      ++index;
      if (std::string(key) == "buffers") claimed += json_size(b, "byteLength");
      if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
      const std::string uri = b["uri"].get<std::string>();
      if (is_data_uri(uri)) continue;
      const std::string file = resolve_reference(context.path, context.folder, uri, true);  // throws when it escapes
      if (std::string(key) == "images") continue;
      // A missing image is a warning later (the face gets its base colour); a missing buffer is the geometry.
      std::error_code ec;
      if (!std::filesystem::exists(file, ec))
        throw InputError(context.path, "buffer " + std::to_string(index - 1) + " refers to \"" + printable(uri) +
                                           "\", which is not in the model's folder");
      const std::string identity = fs::weakly_canonical(file, ec).string();
      if (buffer_files.insert(identity).second) held += fs::file_size(identity, ec);
    }
  }
  // Each buffer is held in memory as long as it says it is; honest files list each source once, so all of them
  // together never claim more than the file and its distinct buffer files hold (a file naming itself as a
  // buffer thousands of times does).
  if (claimed > held)
    throw InputError(context.path, "buffers claim " + std::to_string(claimed) + " bytes, more than the file and its " +
                                       std::to_string(buffer_files.size()) + " distinct buffer files hold (" +
                                       std::to_string(held) + " bytes)");
  images.used = base_color_images(j);
  images.left = held;
}

// ---- accessors ----

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v; std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v; std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v; std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v; std::memcpy(&v, p, 4);
      return normalized ? std::max(v / 2147483647.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v; std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: { double v; std::memcpy(&v, p, 8); return v; }
    default: return 0;
  }
}

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
    default: return 0;
  }
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& path, size_t file_bytes, const ResourceLimits& limits)
      : model_(model), path_(path), limits_(limits),
        unbacked_left_(std::max(limits.sparse, kUnbackedElementsPerByte * file_bytes)) {}

  const ResourceLimits& limits() const { return limits_; }

  [[noreturn]] void fail(const std::string& why) const { throw InputError(path_, why); }

  // The bytes of a buffer view holding `count` elements of `elem` bytes at `offset` with `stride`
  // (0 = tightly packed), all bounds-checked.
  const unsigned char* view_data(int view_index, size_t offset, size_t count, size_t elem, size_t& stride,
                                 const std::string& what) const {
    if (view_index < 0 || view_index >= static_cast<int>(model_.bufferViews.size()))
      fail(what + ": bufferView " + std::to_string(view_index) + " does not exist");
    const tinygltf::BufferView& view = model_.bufferViews[view_index];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size()))
      fail(what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const std::vector<unsigned char>& data = model_.buffers[view.buffer].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(what + ": bufferView " + std::to_string(view_index) + " lies outside its buffer (" +
           std::to_string(data.size()) + " bytes)");
    stride = view.byteStride != 0 ? view.byteStride : elem;
    if (stride < elem) fail(what + ": byteStride smaller than the element");
    if (count > 0) {
      // Checked in 128 bits-free form: (count-1)*stride + elem <= length - offset.
      if (offset > view.byteLength) fail(what + ": byteOffset outside its bufferView");
      size_t room = view.byteLength - offset;
      if (elem > room || (count - 1) > (room - elem) / stride)
        fail(what + ": " + std::to_string(count) + " elements do not fit in bufferView " +
             std::to_string(view_index) + " (" + std::to_string(view.byteLength) + " bytes)");
    }
    return data.data() + view.byteOffset + offset;
  }

  /// All values of accessor `index` as doubles, `ncomp` per element (sparse substitution applied).
  std::vector<double> read(int index, int expect_type, const std::string& what, size_t& count) const {
    if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
      fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& acc = model_.accessors[index];
    const int ncomp = tinygltf::GetNumComponentsInType(acc.type);
    if (expect_type >= 0 && acc.type != expect_type)
      fail(what + ": accessor " + std::to_string(index) + " has the wrong type");
    const int csize = component_size(acc.componentType);
    if (ncomp <= 0 || csize <= 0) fail(what + ": accessor " + std::to_string(index) + " has an invalid type");
    count = acc.count;
    const size_t elem = static_cast<size_t>(ncomp) * csize;
    std::vector<double> out;
    if (acc.bufferView >= 0) {
      size_t stride = 0;
      const unsigned char* p = view_data(acc.bufferView, acc.byteOffset, count, elem, stride, what);
      out.resize(count * ncomp);  // bounded by the buffer size just checked
      for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < ncomp; ++c)
          out[i * ncomp + c] = component(p + i * stride + c * csize, acc.componentType, acc.normalized);
    } else {
      // No buffer view: zeros, possibly overridden by a sparse part. Bound the allocation by the file.
      if (!acc.sparse.isSparse) fail(what + ": accessor " + std::to_string(index) + " has no data");
      // Nothing in the file backs these elements, so a small file could claim billions: keep it modest.
      if (count > unbacked_left_)
        fail(what + ": accessor " + std::to_string(index) + " without a bufferView claims " + std::to_string(count) +
             " elements, more than the " + std::to_string(unbacked_left_) +
             " this file may still decode without data behind them " + raise_hint("sparse"));
      unbacked_left_ -= count;
      out.assign(count * ncomp, 0.0);
    }
    if (acc.sparse.isSparse) {
      const size_t n = static_cast<size_t>(std::max(acc.sparse.count, 0));
      const int itype = acc.sparse.indices.componentType;
      const int isize = component_size(itype);
      if (n > count || isize <= 0 || itype == TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(what + ": bad sparse part of accessor " + std::to_string(index));
      size_t istride = 0, vstride = 0;
      const unsigned char* ip =
          view_data(acc.sparse.indices.bufferView, acc.sparse.indices.byteOffset, n, isize, istride, what);
      const unsigned char* vp =
          view_data(acc.sparse.values.bufferView, acc.sparse.values.byteOffset, n, elem, vstride, what);
      for (size_t i = 0; i < n; ++i) {
        double target = component(ip + i * isize, itype, false);
        if (!(target >= 0) || target >= static_cast<double>(count))
          fail(what + ": sparse index " + std::to_string(static_cast<int64_t>(target)) + " out of range");
        size_t t = static_cast<size_t>(target);
        for (int c = 0; c < ncomp; ++c)
          out[t * ncomp + c] = component(vp + i * elem + c * csize, acc.componentType, acc.normalized);
      }
    }
    return out;
  }

 private:
  const tinygltf::Model& model_;
  const std::string& path_;
  ResourceLimits limits_;
  mutable size_t unbacked_left_;
};

Eigen::Matrix4d node_matrix(const tinygltf::Node& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[4 * c + r];  // column-major
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3) t.translate(Vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4) {
    Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.norm() > 0) t.rotate(q.normalized());
  }
  if (node.scale.size() == 3) t.scale(Vec3(node.scale[0], node.scale[1], node.scale[2]));
  return t.matrix();
}

/// Which TEXCOORD_n set a material's base-colour texture reads, and the KHR_texture_transform affine map of
/// those UVs (identity without the extension), applied when the faces are read.
struct UvMapping {
  int set = 0;
  Eigen::Matrix<double, 2, 3> transform = Eigen::Matrix<double, 2, 3>::Identity();
};

UvMapping base_color_uv_mapping(const tinygltf::Material& m) {
  const tinygltf::TextureInfo& info = m.pbrMetallicRoughness.baseColorTexture;
  UvMapping u;
  u.set = std::max(0, info.texCoord);
  auto it = info.extensions.find("KHR_texture_transform");
  if (it == info.extensions.end() || !it->second.IsObject()) return u;
  const tinygltf::Value& t = it->second;
  auto pair = [&](const char* key, double x, double y) -> Eigen::Vector2d {
    if (!t.Has(key)) return {x, y};
    const tinygltf::Value& a = t.Get(key);
    if (!a.IsArray() || a.ArrayLen() != 2 || !a.Get(0).IsNumber() || !a.Get(1).IsNumber()) return {x, y};
    return {a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble()};
  };
  const Eigen::Vector2d offset = pair("offset", 0, 0), scale = pair("scale", 1, 1);
  const double rotation = t.Has("rotation") && t.Get("rotation").IsNumber() ? t.Get("rotation").GetNumberAsDouble() : 0;
  if (t.Has("texCoord") && t.Get("texCoord").IsInt()) u.set = std::max(0, t.Get("texCoord").GetNumberAsInt());
  // The extension's T·R·S with the ratified rotation (v points down): u' = cos·u + sin·v, v' = −sin·u + cos·v.
  const double c = std::cos(rotation), s = std::sin(rotation);
  u.transform << c * scale.x(), s * scale.y(), offset.x(), -s * scale.x(), c * scale.y(), offset.y();
  if (!u.transform.allFinite()) u.transform = Eigen::Matrix<double, 2, 3>::Identity();
  return u;
}

struct Builder {
  const tinygltf::Model& model;
  const Reader& reader;
  ReadResult& result;
  std::set<std::string> warned;
  bool uv_started = false;
  size_t node_visits = 0;

  void warn_once(const std::string& w) {
    if (warned.insert(w).second) result.warnings.push_back(w);
  }

  /// Adds a skipped POINTS or LINE* primitive's elements to result.points / line_segments (for the message).
  void count_points_and_lines(const tinygltf::Primitive& prim, int mode) {
    size_t n = 0;
    auto count_of = [&](int accessor) {
      return accessor >= 0 && accessor < static_cast<int>(model.accessors.size()) ? model.accessors[accessor].count : 0;
    };
    if (prim.indices >= 0) n = count_of(prim.indices);
    else if (auto it = prim.attributes.find("POSITION"); it != prim.attributes.end()) n = count_of(it->second);
    const int64_t c = static_cast<int64_t>(std::min<size_t>(n, size_t{1} << 32));  // counts are 32-bit in glTF
    if (mode == TINYGLTF_MODE_POINTS) result.points += c;
    else if (mode == TINYGLTF_MODE_LINE) result.line_segments += c / 2;
    else if (mode == TINYGLTF_MODE_LINE_LOOP) result.line_segments += c >= 2 ? c : 0;
    else if (mode == TINYGLTF_MODE_LINE_STRIP) result.line_segments += std::max<int64_t>(0, c - 1);
  }

  void add_primitive(const tinygltf::Primitive& prim, const Eigen::Matrix4d& world, int mesh_index, int prim_index) {
    const std::string what = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(prim_index);
    for (const auto& [name, ext] : prim.extensions)
      if (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression")
        reader.fail(what + " uses the compression extension " + name +
                    ", which flowfold cannot read; export the model uncompressed");
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      warn_once("primitives that are points or lines skipped");
      count_points_and_lines(prim, mode);
      return;
    }
    auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) {
      warn_once("primitives without POSITION skipped");
      return;
    }
    size_t nv = 0;
    std::vector<double> pos = reader.read(pos_it->second, TINYGLTF_TYPE_VEC3, what + " POSITION", nv);
    std::vector<double> uv;
    size_t nuv = 0;
    const int material = prim.material >= 0 && prim.material < static_cast<int>(model.materials.size()) ? prim.material : -1;
    const UvMapping mapping = material >= 0 ? base_color_uv_mapping(model.materials[material]) : UvMapping{};
    const std::string uv_name = "TEXCOORD_" + std::to_string(mapping.set);
    if (auto it = prim.attributes.find(uv_name); it != prim.attributes.end()) {
      uv = reader.read(it->second, TINYGLTF_TYPE_VEC2, what + " " + uv_name, nuv);
      if (nuv != nv) reader.fail(what + ": " + uv_name + " and POSITION counts differ");
      for (size_t i = 0; i < nuv; ++i) {
        const Eigen::Vector2d t = mapping.transform * Eigen::Vector3d(uv[2 * i], uv[2 * i + 1], 1.0);
        uv[2 * i] = t.x(), uv[2 * i + 1] = t.y();
      }
    } else if (mapping.set > 0 && material >= 0 && model.materials[material].pbrMetallicRoughness.baseColorTexture.index >= 0) {
      warn_once("a base-colour texture reads " + uv_name + ", which its primitive lacks; painted flat");
    }
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
      size_t ni = 0;
      std::vector<double> raw = reader.read(prim.indices, TINYGLTF_TYPE_SCALAR, what + " indices", ni);
      const int ct = model.accessors[prim.indices].componentType;
      if (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        reader.fail(what + ": indices must be unsigned integers");
      idx.reserve(ni);
      for (size_t i = 0; i < ni; ++i) {
        if (raw[i] >= static_cast<double>(nv))
          reader.fail(what + ": index " + std::to_string(static_cast<uint64_t>(raw[i])) + " at position " +
                      std::to_string(i) + " out of range (" + std::to_string(nv) + " vertices)");
        idx.push_back(static_cast<uint32_t>(raw[i]));
      }
    } else {
      idx.resize(nv);
      for (size_t i = 0; i < nv; ++i) idx[i] = static_cast<uint32_t>(i);
    }
    std::vector<std::array<uint32_t, 3>> tris;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (idx.size() % 3 != 0) warn_once("a TRIANGLES primitive whose index count is not a multiple of 3");
      for (size_t i = 0; i + 2 < idx.size(); i += 3) tris.push_back({idx[i], idx[i + 1], idx[i + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < idx.size(); ++i)
        tris.push_back(i % 2 == 0 ? std::array<uint32_t, 3>{idx[i], idx[i + 1], idx[i + 2]}
                                  : std::array<uint32_t, 3>{idx[i + 1], idx[i], idx[i + 2]});
    } else {
      for (size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
    }
    Mesh& mesh = result.mesh;
    const size_t max_triangles = reader.limits().triangles;
    if (mesh.faces.size() + tris.size() > max_triangles || mesh.positions.size() + nv > 3 * max_triangles)
      reader.fail("more than " + std::to_string(max_triangles) + " triangles after instancing by nodes " +
                  raise_hint("triangles"));
    // A mirroring transform turns counter-clockwise into clockwise: swap two corners to keep the outside out.
    const bool mirror = world.topLeftCorner<3, 3>().determinant() < 0;
    const int base = mesh.num_vertices();
    for (size_t i = 0; i < nv; ++i) {
      Eigen::Vector4d p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0);
      mesh.positions.push_back((world * p).head<3>());
    }
    const bool want_uv = !uv.empty();
    if (want_uv && !uv_started) {
      // Faces read before the first primitive with UVs get zeros, so corner_uv stays one entry per face.
      uv_started = true;
      mesh.corner_uv.resize(mesh.faces.size(), {Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero(), Eigen::Vector2f::Zero()});
    }
    for (auto t : tris) {
      if (mirror) std::swap(t[1], t[2]);
      mesh.face_id.push_back(mesh.num_faces());
      mesh.face_polygon.push_back(mesh.num_faces());
      mesh.face_material.push_back(material);
      mesh.faces.push_back({base + static_cast<int>(t[0]), base + static_cast<int>(t[1]), base + static_cast<int>(t[2])});
      if (uv_started) {
        std::array<Eigen::Vector2f, 3> c;
        for (int k = 0; k < 3; ++k)
          c[k] = want_uv ? Eigen::Vector2f(static_cast<float>(uv[2 * t[k]]), static_cast<float>(uv[2 * t[k] + 1]))
                         : Eigen::Vector2f::Zero();
        mesh.corner_uv.push_back(c);
      }
    }
  }

  void add_mesh(int mesh_index, const Eigen::Matrix4d& world) {
    if (mesh_index < 0 || mesh_index >= static_cast<int>(model.meshes.size()))
      reader.fail("node refers to mesh " + std::to_string(mesh_index) + ", which does not exist");
    const tinygltf::Mesh& m = model.meshes[mesh_index];
    for (size_t p = 0; p < m.primitives.size(); ++p)
      add_primitive(m.primitives[p], world, mesh_index, static_cast<int>(p));
  }

  void add_node(int node, const Eigen::Matrix4d& parent, std::vector<int>& path) {
    if (node < 0 || node >= static_cast<int>(model.nodes.size()))
      reader.fail("node " + std::to_string(node) + " does not exist");
    for (int p : path)
      if (p == node) reader.fail("node hierarchy has a cycle through node " + std::to_string(node));
    if (static_cast<int>(path.size()) >= kMaxNodeDepth) reader.fail("node hierarchy deeper than 256 levels");
    if (++node_visits > reader.limits().instances)
      reader.fail("node hierarchy instances more than " + std::to_string(reader.limits().instances) + " nodes " +
                  raise_hint("instances"));
    const tinygltf::Node& n = model.nodes[node];
    const Eigen::Matrix4d world = parent * node_matrix(n);
    if (!world.allFinite()) reader.fail("node " + std::to_string(node) + " has a non-finite transform");
    if (n.mesh >= 0) add_mesh(n.mesh, world);
    path.push_back(node);
    for (int child : n.children) add_node(child, world, path);
    path.pop_back();
  }
};

void convert_materials(const tinygltf::Model& model, const ReadContext& context, ReadResult& result) {
  for (const tinygltf::Material& gm : model.materials) {
    Material m;
    m.name = gm.name;
    const auto& f = gm.pbrMetallicRoughness.baseColorFactor;
    for (int k = 0; k < 4 && k < static_cast<int>(f.size()); ++k) m.base_color[k] = f[k];
    // glTF: the base colour is texture × factor.
    for (int k = 0; k < 3; ++k) m.texture_factor[k] = m.base_color[k];
    int tex = gm.pbrMetallicRoughness.baseColorTexture.index;
    if (tex >= 0 && tex < static_cast<int>(model.textures.size())) {
      const int sampler = model.textures[tex].sampler;
      if (sampler >= 0 && sampler < static_cast<int>(model.samplers.size())) {
        auto wrap = [](int w) {
          return w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? TextureWrap::clamp_to_edge
                 : w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::mirrored_repeat
                                                              : TextureWrap::repeat;
        };
        m.wrap_u = wrap(model.samplers[sampler].wrapS);
        m.wrap_v = wrap(model.samplers[sampler].wrapT);
        m.nearest = model.samplers[sampler].magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
      }
      int src = model.textures[tex].source;
      if (src >= 0 && src < static_cast<int>(model.images.size())) {
        const tinygltf::Image& img = model.images[src];
        if (!img.uri.empty() && !is_data_uri(img.uri)) {
          std::string p = resolve_reference(context.path, context.folder, img.uri, true);
          std::error_code ec;
          if (fs::is_regular_file(p, ec)) m.texture_path = p;
          else result.warnings.push_back("texture \"" + img.uri + "\" not found; left out");
        } else if (!img.image.empty()) {
          m.texture_bytes = img.image;
          m.texture_mime = img.mimeType;
          if (m.texture_mime.empty() && img.image.size() >= 4)
            m.texture_mime = img.image[0] == 0x89 && img.image[1] == 'P' ? "image/png"
                             : img.image[0] == 0xFF && img.image[1] == 0xD8 ? "image/jpeg" : "";
        }
      }
    }
    result.mesh.materials.push_back(std::move(m));
  }
}

}  // namespace

ReadResult read_gltf(std::string_view bytes, bool binary, const ReadContext& context) {
  if (bytes.size() > 0xFFFFFFF0u) throw InputError(context.path, "glTF file too large");
  Access access{&context, {}, {}};
  ImageBudget images;
  check_json(binary ? glb_json(bytes, context.path) : bytes, bytes.size(), context, access.buffer_files, images);

  if (!context.folder.empty()) {
    std::error_code ec;
    access.root = fs::weakly_canonical(fs::absolute(context.folder, ec), ec).string();
    if (!access.root.empty() && access.root.back() != '/') access.root += '/';
  }
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fs_file_exists, &fs_expand, &fs_read, &fs_write, &access});
  loader.SetImageLoader(&keep_image_bytes, &images);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base = context.folder.empty() ? "" : access.root;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                 static_cast<unsigned int>(bytes.size()), base)
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                static_cast<unsigned int>(bytes.size()), base);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    std::replace(err.begin(), err.end(), '\n', ';');
    // One line of reasonable length, whatever tinygltf quoted from the file.
    if (err.size() > 300) err = err.substr(0, 300) + "...";
    throw InputError(context.path, "invalid glTF: " + (err.empty() ? std::string("tinygltf refused it") : err));
  }
  ReadResult result;
  Reader reader(model, context.path, bytes.size(), context.limits);
  convert_materials(model, context, result);
  Builder builder{model, reader, result, {}};
  std::vector<int> path;
  const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
  if (model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())) {
    for (int node : model.scenes[model.defaultScene].nodes) builder.add_node(node, identity, path);
  } else if (!model.nodes.empty()) {
    // No default scene: every root node (no parent), in index order.
    std::vector<char> is_child(model.nodes.size(), 0);
    for (const tinygltf::Node& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(model.nodes.size())) is_child[c] = 1;
    bool any_root = false;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) {
        any_root = true;
        builder.add_node(static_cast<int>(i), identity, path);
      }
    if (!any_root) reader.fail("node hierarchy has a cycle: no root node");
  } else {
    for (size_t m = 0; m < model.meshes.size(); ++m) builder.add_mesh(static_cast<int>(m), identity);
    if (!model.meshes.empty()) result.warnings.push_back("no nodes: every mesh placed untransformed");
  }
  return result;
}

}  // namespace flowfold::io
