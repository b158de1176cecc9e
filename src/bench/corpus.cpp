#include "bench/corpus.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/validate.h"

namespace flowfold::bench {

namespace {

namespace fs = std::filesystem;

bool is_mesh_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj" || ext == ".stl" || ext == ".ply" || ext == ".off" || ext == ".gltf" || ext == ".glb";
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return out + "\"";
}

}  // namespace

std::string corpus_rejection(const MeshReport& r, bool any_genus) {
  if (!r.unfoldable()) return r.problem();
  if (r.boundary_edges > 0)
    return "open: " + std::to_string(r.boundary_edges) + " boundary edges in " + std::to_string(r.boundary_loops) +
           " loops";
  if (r.components.size() != 1) return std::to_string(r.components.size()) + " components";
  if (r.components[0].genus != 0 && !any_genus) return "genus " + std::to_string(r.components[0].genus);
  return {};
}

CorpusScan scan_corpus(const std::string& dir, const ProgressCallback& progress, int jobs, bool any_genus) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "not a folder");
  std::vector<std::pair<std::string, std::string>> files;  // name, path
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!it->is_regular_file(ec) || !is_mesh_file(it->path())) continue;
    files.emplace_back(fs::relative(it->path(), dir, ec).generic_string(), it->path().string());
  }
  if (ec) throw InputError(dir, "cannot list: " + ec.message());
  std::sort(files.begin(), files.end());

  // Each file's verdict in its own slot, so the lists come out in name order whatever the thread timing.
  struct Verdict {
    int faces = 0;
    std::string reason;  // empty: accepted
  };
  std::vector<Verdict> verdicts(files.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < files.size();) {
      Verdict& v = verdicts[i];
      try {
        Mesh mesh = load_mesh(files[i].second);
        const MeshReport report = validate_mesh(mesh);
        v.reason = corpus_rejection(report, any_genus);
        v.faces = mesh.num_faces();
      } catch (const Error& e) {
        v.reason = e.what();
      } catch (const std::bad_alloc&) {
        v.reason = "out of memory while loading";
      }
      if (v.reason.empty() && v.faces == 0) v.reason = "no faces";
      const std::size_t finished = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress("corpus", double(finished) / double(files.size()), files[i].first);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(jobs, static_cast<int>(files.size())); ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  CorpusScan scan;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (verdicts[i].reason.empty())
      scan.accepted.push_back({files[i].first, files[i].second, verdicts[i].faces});
    else
      scan.rejected.push_back({files[i].first, verdicts[i].reason});
  }
  return scan;
}

void write_corpus_csv(const std::string& path, const CorpusScan& scan) {
  std::map<std::string, std::string> lines;
  for (const CorpusModel& m : scan.accepted)
    lines[m.name] = csv_field(m.name) + "," + std::to_string(m.faces) + ",accepted,\n";
  for (const RejectedModel& m : scan.rejected) lines[m.name] = csv_field(m.name) + ",,rejected," + csv_field(m.reason) + "\n";
  std::string text = "model,faces,status,reason\n";
  for (const auto& [name, line] : lines) text += line;
  write_file_atomically(path, text);
}

}  // namespace flowfold::bench
