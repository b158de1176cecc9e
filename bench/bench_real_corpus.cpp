// Prepares a real-model corpus for `flowfold bench` (the paper's study, §5) from the fetched test models
// (tests/fetch-test-models.sh): every mesh file under SOURCE that passes the study's filter (closed, manifold, one
// component, genus 0; bench/corpus.h), and the scans that pass it once cleaned as a builder would (debris
// dropped, pinholes closed: mesh/scan_cleanup.h), written as OBJ into OUT. Models below the smallest resolution
// (--min-faces) are left out (no resolution of the study applies to them), copies of a model already kept are
// left out (the test packages hold one cube in 27 files), and models above --max-faces are decimated once to
// --max-faces (a "decimated copy", so the bench does not decimate a 100 000-face scan at every resolution).
// OUT/prepared.csv lists every file with what was done and why. Deterministic: same SOURCE, same OUT.
// Usage: bench_real_corpus SOURCE OUT [--min-faces 100] [--max-faces 20000] [--no-cleanup] [--fill-holes EDGES]
//                          [--parts] [--any-genus]
//   --fill-holes EDGES: the cleanup also closes boundary loops of up to EDGES edges whatever their size (a scan's
//   open base); without it only pinholes (mesh/scan_cleanup.h's defaults).
//   --parts: a model of several pieces (a spider's legs, an engine's parts) gives each of its pieces that passes
//   the filter on its own as a model of the corpus (OUT/<name>_partK.obj, K in face order of the piece's first
//   face), where it would otherwise be left out as "N components".
//   --any-genus: also keep closed models (and pieces) of genus > 0, noted "genus G", for `flowfold bench
//   --any-genus` (the Stanford dragon res3 is genus 1 once its holes are closed; Tabu unfolds it, cMCF and IIF
//   need genus 0).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "bench/corpus.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/obj_writer.h"
#include "mesh/operators.h"
#include "mesh/scan_cleanup.h"
#include "mesh/sub_mesh.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

using namespace flowfold;
namespace fs = std::filesystem;

namespace {

bool is_mesh_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off" || ext == ".gltf" || ext == ".glb";
}

// Same shape, same key: the face count, the total area and the bounding box's size to 5 digits, so copies of
// one model in other formats (STL's float coordinates, another vertex order) and a scene's copies of one part
// at other places (ClearCoatTest's 18 equal spheres) count once.
std::string surface_key(const Mesh& m) {
  const BoundingBox box = bounding_box(m.positions);
  const Vec3 size = box.max - box.min;
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d:%.5g:%.5g,%.5g,%.5g", m.num_faces(), total_area(m.positions, m.faces), size.x(),
                size.y(), size.z());
  return buf;
}

// "assimp-testmodels/root/usr/share/assimp/models/OBJ/empty_mat.obj" -> "assimp-testmodels/empty_mat_obj.obj"
std::string output_name(const std::string& relative) {
  const fs::path p(relative);
  const std::string top = p.begin()->string();
  std::string ext = p.extension().string();
  if (!ext.empty()) ext = "_" + ext.substr(1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return top + "/" + p.stem().string() + ext + ".obj";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// "genus 1 (--any-genus: ...)" for a kept surface of genus > 0, else empty.
std::string genus_note(Mesh m) {  // a copy: validate_mesh applies its safe repairs
  const MeshReport r = validate_mesh(m);
  const int genus = r.components.empty() ? 0 : r.components[0].genus;
  if (genus == 0) return {};
  return "genus " + std::to_string(genus) + " (kept by --any-genus; cMCF and IIF need genus 0)";
}

struct Options {
  std::string source, out;
  int min_faces = 100, max_faces = 20000;
  bool cleanup = true;
  int fill_edges = 0;  ///< also close boundary loops of up to this many edges, of any perimeter (0: pinholes only)
  bool parts = false;  ///< each piece of a several-piece model that passes the filter becomes a model
  bool any_genus = false;  ///< keep closed models of genus > 0 too (bench --any-genus)
};

// The pieces (face components) of `mesh`, each as a mesh of its own, in the order of their first face.
std::vector<Mesh> pieces_of(const Mesh& mesh) {
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  std::vector<int> component;
  const int count = face_components(topo, component);
  std::vector<std::vector<int>> faces(static_cast<std::size_t>(count));
  for (int f = 0; f < mesh.num_faces(); ++f) faces[component[f]].push_back(f);
  std::sort(faces.begin(), faces.end());  // by first face: deterministic
  std::vector<Mesh> out;
  for (std::vector<int>& piece : faces) out.push_back(extract_faces(mesh, std::move(piece)).mesh);
  return out;
}

ScanCleanupOptions cleanup_options(const Options& o) {
  ScanCleanupOptions co;
  if (o.fill_edges > 0) {
    co.hole_edges = std::max(co.hole_edges, o.fill_edges);
    co.hole_perimeter = 1e9;  // any size: a scan's open base, a model's missing cap
  }
  return co;
}

// validate_mesh splits a vertex where two fans touch into copies at the same place; load_mesh's weld joins them
// again when the file is read, and on a scan the cleanup's hole fills over such copies then become duplicate
// faces and open the surface (the dragon res4 read back with 388 boundary edges). Each copy is moved by
// 1e-5 of the diagonal towards the centre of its own faces, 100x the weld's tolerance: they stay apart.
void separate_copies(Mesh& mesh) {
  std::vector<int> order(mesh.positions.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto less = [&](int a, int b) {
    const Vec3 &p = mesh.positions[a], &q = mesh.positions[b];
    return std::tie(p.x(), p.y(), p.z(), a) < std::tie(q.x(), q.y(), q.z(), b);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<Vec3> ring(mesh.positions.size(), Vec3::Zero());
  std::vector<int> count(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.faces) {
    const Vec3 c = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    for (int v : t) {
      ring[v] += c;
      ++count[v];
    }
  }
  const double step = 1e-5 * bounding_box(mesh.positions).diagonal();
  std::vector<Vec3> moved = mesh.positions;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i + 1;
    while (j < order.size() && mesh.positions[order[j]] == mesh.positions[order[i]]) ++j;
    for (std::size_t k = i; j - i > 1 && k < j; ++k) {
      const int v = order[k];
      if (count[v] == 0) continue;
      const Vec3 towards = ring[v] / count[v] - mesh.positions[v];
      if (towards.norm() > 0.0) moved[v] += step * towards.normalized();
    }
    i = j;
  }
  mesh.positions = std::move(moved);
}

// Writes `mesh` to `path` and reads it back as the bench will (load_mesh welds, validate_mesh repairs). On a
// scan, vertices the cleanup kept apart can weld on reading and open the surface again (the dragon res4:
// 112 faces duplicated once welded, 388 boundary edges); then the read mesh is cleaned and written again, up to
// three times. Returns the reason the file still fails the filter (the file is removed), or empty; `faces` is
// the written mesh's face count.
std::string write_as_read(const fs::path& path, Mesh mesh, const std::string& comment, const Options& o, int& faces) {
  std::string why;
  for (int round = 0; round < 3; ++round) {
    separate_copies(mesh);
    write_obj(path.string(), mesh, comment);
    faces = mesh.num_faces();
    Mesh read = load_mesh(path.string());
    const MeshReport report = validate_mesh(read);
    why = bench::corpus_rejection(report, o.any_genus);
    if (why.empty() || !o.cleanup || !report.unfoldable()) break;
    ScanCleanupReport cleaned;
    mesh = clean_scan(read, cleanup_options(o), cleaned);
    if (!cleaned.changed()) break;
  }
  if (!why.empty()) {
    std::error_code ec;
    fs::remove(path, ec);
  }
  return why;
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--min-faces" && i + 1 < argc) o.min_faces = std::atoi(argv[++i]);
    else if (a == "--max-faces" && i + 1 < argc) o.max_faces = std::atoi(argv[++i]);
    else if (a == "--no-cleanup") o.cleanup = false;
    else if (a == "--parts") o.parts = true;
    else if (a == "--any-genus") o.any_genus = true;
    else if (a == "--fill-holes" && i + 1 < argc) o.fill_edges = std::atoi(argv[++i]);
    else if (!a.empty() && a[0] != '-') positional.push_back(a);
    else {
      std::fprintf(stderr, "bench_real_corpus: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (positional.size() != 2 || o.min_faces < 4 || o.max_faces < o.min_faces) {
    std::fprintf(stderr, "usage: bench_real_corpus SOURCE OUT [--min-faces N] [--max-faces N] [--no-cleanup] [--fill-holes EDGES] [--parts] [--any-genus]\n");
    std::exit(2);
  }
  o.source = positional[0];
  o.out = positional[1];
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::vector<std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(o.source, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_mesh_file(it->path()))
      files.push_back(fs::relative(it->path(), o.source, ec).generic_string());
  if (ec || files.empty()) {
    std::fprintf(stderr, "bench_real_corpus: %s: no mesh files (%s)\n", o.source.c_str(), ec.message().c_str());
    return 3;
  }
  std::sort(files.begin(), files.end());
  fs::create_directories(o.out, ec);
  std::map<std::string, std::string> kept;  // surface key -> the file it was first read from
  std::string csv = "source,faces,status,output,output_faces,note\n";
  int written = 0;
  for (const std::string& rel : files) {
    std::string status, note, output;
    int faces = 0, out_faces = 0;
    try {
      Mesh mesh = load_mesh((fs::path(o.source) / rel).string());
      MeshReport report = validate_mesh(mesh);
      faces = mesh.num_faces();
      std::string why = bench::corpus_rejection(report, o.any_genus);
      if (!why.empty() && o.cleanup && report.unfoldable()) {
        ScanCleanupReport cleaned;
        Mesh clean = clean_scan(mesh, cleanup_options(o), cleaned);
        if (cleaned.changed()) {
          MeshReport again = validate_mesh(clean);
          const std::string after = bench::corpus_rejection(again, o.any_genus);
          note = "cleaned: " + cleaned.summary();
          if (after.empty()) {
            mesh = std::move(clean);
            why.clear();
          } else {
            why += "; cleaned: " + after;
            if (o.parts && after.find("components") != std::string::npos) mesh = std::move(clean);
          }
        }
      }
      if (!why.empty() && o.parts && why.find("components") != std::string::npos) {
        // Each piece that passes the filter on its own is a model; the others are left out.
        int part = 0, taken = 0;
        for (Mesh& piece : pieces_of(mesh)) {
          ++part;
          const std::string piece_why = bench::corpus_rejection(validate_mesh(piece), o.any_genus);
          if (!piece_why.empty() || piece.num_faces() < o.min_faces) continue;
          const std::string key = surface_key(piece);
          if (kept.count(key)) continue;
          kept.emplace(key, rel + " part " + std::to_string(part));
          if (piece.num_faces() > o.max_faces) piece = decimate_mesh(piece, {o.max_faces});
          const std::string name = output_name(rel);
          const std::string piece_out = name.substr(0, name.size() - 4) + "_part" + std::to_string(part) + ".obj";
          fs::create_directories((fs::path(o.out) / piece_out).parent_path(), ec);
          int piece_faces = 0;
          const std::string as_read =
              write_as_read(fs::path(o.out) / piece_out, piece,
                            "part " + std::to_string(part) + " of " + rel + " by bench_real_corpus --parts", o, piece_faces);
          if (!as_read.empty()) {
            why += "; part " + std::to_string(part) + " as read back: " + as_read;
            continue;
          }
          output += (output.empty() ? "" : " ") + piece_out;
          if (const std::string g = genus_note(piece); !g.empty()) why += "; part " + std::to_string(part) + ": " + g;
          out_faces += piece_faces;
          ++taken;
          ++written;
        }
        if (taken > 0) {
          status = "parts";
          why += "; " + std::to_string(taken) + " of " + std::to_string(part) +
                 " pieces kept (closed, " + (o.any_genus ? "any genus" : "genus 0") + ", at least " + std::to_string(o.min_faces) + " faces)";
        }
      }
      const std::string key = why.empty() ? surface_key(mesh) : std::string();
      if (!status.empty()) {
        note = note.empty() ? why : note + "; " + why;
      } else if (!why.empty()) {
        status = "rejected";
        note = note.empty() ? why : note + "; " + why;
      } else if (mesh.num_faces() < o.min_faces) {
        status = "too small";
        note = std::to_string(mesh.num_faces()) + " faces, below --min-faces " + std::to_string(o.min_faces);
      } else if (kept.count(key)) {
        status = "copy";
        note = "same surface as " + kept[key];
      } else {
        kept.emplace(key, rel);
        if (mesh.num_faces() > o.max_faces) {
          mesh = decimate_mesh(mesh, {o.max_faces});
          note += std::string(note.empty() ? "" : "; ") + "decimated once to " + std::to_string(o.max_faces);
        }
        if (const std::string g = genus_note(mesh); !g.empty()) note += std::string(note.empty() ? "" : "; ") + g;
        output = output_name(rel);
        fs::create_directories((fs::path(o.out) / output).parent_path(), ec);
        const std::string as_read =
            write_as_read(fs::path(o.out) / output, mesh, "from " + rel + " by bench_real_corpus", o, out_faces);
        if (as_read.empty()) {
          status = "kept";
          ++written;
        } else {
          status = "rejected";
          note += std::string(note.empty() ? "" : "; ") + "as read back: " + as_read;
          output.clear();
          out_faces = 0;
        }
      }
    } catch (const Error& e) {
      status = "rejected";
      note = e.what();
    }
    csv += csv_field(rel) + "," + (faces ? std::to_string(faces) : "") + "," + status + "," + output + "," +
           (out_faces ? std::to_string(out_faces) : "") + "," + csv_field(note) + "\n";
    std::fprintf(stderr, "%-10s %s%s%s\n", status.c_str(), rel.c_str(), note.empty() ? "" : ": ", note.c_str());
  }
  write_file_atomically((fs::path(o.out) / "prepared.csv").string(), csv);
  std::fprintf(stderr, "bench_real_corpus: %d models written to %s (list: prepared.csv)\n", written, o.out.c_str());
  return written > 0 ? 0 : 1;
}
