#include "bench/bench.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "approx/policy.h"
#include "bench/corpus.h"
#include "core/atomic_file.h"
#include "core/clock.h"
#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/metrics.h"
#include "unfold/net_check.h"

namespace flowfold::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// The options a results folder was made with; resume and merge compare them.
ordered_json manifest(const BenchOptions& o, const std::string& corpus_dir, long runs_total) {
  ordered_json j;
  j["format"] = "flowfold-bench";
  j["version"] = 1;
  j["corpus"] = corpus_dir;
  j["methods"] = o.methods;
  j["resolutions"] = o.resolutions;
  j["seeds"] = o.seeds;
  j["time_limit"] = o.time_limit;
  j["iterations"] = o.iterations;
  if (o.any_genus) j["any_genus"] = true;  // absent otherwise: older results folders still resume
  j["shard"] = std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count);
  j["runs_total"] = runs_total;
  return j;
}

// The fields that must agree between a folder and the run continuing or joining it.
ordered_json comparable(ordered_json j, bool with_shard) {
  j.erase("corpus");  // the same corpus may sit at another path on another machine
  if (!with_shard) j.erase("shard");
  return j;
}

ordered_json read_manifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / "bench.json").string();
  std::ifstream in(path);
  if (!in) throw InputError(path, "no bench manifest (not a bench results folder?)");
  try {
    return ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("not JSON: ") + e.what());
  }
}

void validate_options(const BenchOptions& o) {
  if (o.methods.empty()) throw UsageError("--methods is empty");
  std::set<std::string> seen;
  for (const std::string& m : o.methods) {
    if (std::find(bench_methods().begin(), bench_methods().end(), m) == bench_methods().end())
      throw UsageError("unknown bench method '" + m + "' (tabu, tabu-plain, ccf0, ccf1, ccf2, cmcf, iif, enaf, aef)");
    if (!seen.insert(m).second) throw UsageError("method '" + m + "' listed twice");
  }
  if (o.resolutions.empty()) throw UsageError("--faces is empty");
  for (int r : o.resolutions)
    if (r < 4) throw UsageError("--faces wants face counts >= 4, got " + std::to_string(r));
  if (o.seeds.empty()) throw UsageError("no seeds");
  if (o.jobs < 1) throw UsageError("-j wants at least 1");
  if (o.iterations < 0) throw UsageError("--iterations must not be negative");
  if (!(o.time_limit <= 0.0 || o.time_limit < 1e7)) throw UsageError("--time-limit is absurd");
  if (o.time_limit <= 0.0 && o.iterations == 0) throw UsageError("give a --time-limit or an --iterations budget");
  if (o.out_dir.empty()) throw UsageError("no results folder (-o)");
}

// One run: unfold, then count the net only when the independent checker agrees.
BenchRow evaluate(const Mesh& mesh, const Topology& topo, const RunSpec& spec, const BenchOptions& o, BenchRow row) {
  UnfoldPolicyOptions p;
  p.method = spec.method;
  if (spec.method == "tabu-plain") {  // the paper's Tabu Unfolding, as `--method tabu-plain --flat-faces cut --no-polish`
    p.method = "tabu";
    p.tabu = TabuOptions{};
    p.keep_flat_faces = false;
    p.polish_seams = false;
  }
  p.tabu.seed = spec.seed;
  p.tabu.time_limit = o.time_limit;
  p.approx_time_limit = o.time_limit;
  p.tabu.max_iterations = o.iterations;
  p.step_max_iterations = o.iterations;
  const auto t0 = Clock::now();
  UnfoldOutcome out;
  try {
    out = unfold_mesh(mesh, topo, p);
  } catch (const Error& e) {
    row.seconds = seconds_since(t0);
    row.reason = e.what();
    return row;
  } catch (const std::bad_alloc&) {
    row.reason = "out of memory";
    return row;
  }
  row.seconds = out.seconds;
  row.iterations = out.iterations;
  row.accumulated_overlaps = out.accumulated_overlaps;
  row.step = out.step;
  row.steps = out.steps;
  row.hausdorff = out.approximated ? out.hausdorff : 0.0;
  const Net& net = out.net;
  if (!out.overlap_free) {
    row.reason = net.overlaps > 0 ? std::to_string(net.overlaps) + " overlaps left" : "no net";
    for (const std::string& note : out.notes) row.reason += "; " + note;  // every route's own reason
    return row;
  }
  if (net.pieces.size() != 1) {
    row.reason = "net in " + std::to_string(net.pieces.size()) + " pieces";
    return row;
  }
  if (net.positions.size() != mesh.positions.size() || net.num_faces() != mesh.num_faces()) {
    row.reason = "net does not match the mesh";
    return row;
  }
  Mesh shape = mesh;  // the checker measures against the shape that was unfolded (the approximation's)
  shape.positions = net.positions;
  const NetCheck check = check_net(shape, topo, net);
  if (!check.ok || check.overlaps != 0) {
    row.reason = "net check: " + (check.problems.empty() ? std::to_string(check.overlaps) + " overlaps" : check.problems[0]);
    return row;
  }
  const NetMetrics m = net_metrics(net);
  row.coverage = m.coverage;
  row.aspect_ratio = m.aspect_ratio;
  row.branching = m.branching;
  row.height = m.height;
  row.outcome = out.approximated ? Outcome::kApproximation : Outcome::kNet;
  if (out.approximated && !out.notes.empty()) row.reason = out.notes.back();
  return row;
}

// A model at one resolution, made once by the first run that needs it and dropped after its last run.
struct Prepared {
  std::mutex mutex;
  bool ready = false;
  Mesh mesh;
  Topology topo;
  std::string error;
  int remaining = 0;  // runs of this shard still to use it
};

void prepare(Prepared& p, const CorpusModel& model, int resolution) {
  try {
    const Mesh full = load_valid_mesh(model.path);
    p.mesh = full.num_faces() > resolution ? decimate_mesh(full, {resolution}) : full;
    p.topo = build_topology(p.mesh.num_vertices(), p.mesh.faces);
  } catch (const Error& e) {
    p.error = std::string("decimation: ") + e.what();
  } catch (const std::bad_alloc&) {
    p.error = "decimation: out of memory";
  }
  p.ready = true;
}

}  // namespace

BenchSummary run_bench(const std::string& corpus_dir, const BenchOptions& o) {
  validate_options(o);
  BenchSummary summary;
  const CorpusScan scan = scan_corpus(corpus_dir, o.progress, o.jobs, o.any_genus);  // first: a bad corpus leaves no folder
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir, ec)) throw OutputError(o.out_dir, "cannot create the results folder");
  summary.models = static_cast<int>(scan.accepted.size());
  summary.rejected = static_cast<int>(scan.rejected.size());
  const std::vector<RunSpec> all = make_run_list(scan.accepted, o.resolutions, o.methods, o.seeds);
  summary.runs_total = static_cast<long>(all.size());
  const std::vector<RunSpec> mine = shard_runs(all, o.shard);
  summary.runs_shard = static_cast<long>(mine.size());

  const ordered_json man = manifest(o, corpus_dir, summary.runs_total);
  const ResultsRead previous = read_results(o.out_dir);
  const bool have_results = fs::exists(fs::path(o.out_dir) / "results.jsonl", ec);
  std::set<std::string> done;
  if (have_results) {
    if (!o.resume)
      throw UsageError(o.out_dir + " already holds bench results: pass --resume to continue them, or choose another -o");
    if (comparable(read_manifest(o.out_dir), true) != comparable(man, true))
      throw UsageError(o.out_dir + " holds results made with other options (see its bench.json); resume needs the same");
    // Rewrite both files from the readable rows: drops a line cut by a kill, and the CSV follows the JSON.
    write_results(o.out_dir, previous.rows);
    for (const BenchRow& r : previous.rows) done.insert(r.key());
    summary.bad_lines = previous.bad_lines;
  }
  write_file_atomically((fs::path(o.out_dir) / "bench.json").string(), man.dump(2) + "\n");
  write_corpus_csv((fs::path(o.out_dir) / "corpus.csv").string(), scan);

  std::vector<RunSpec> todo;
  for (const RunSpec& r : mine) {
    BenchRow probe;
    probe.model = scan.accepted[r.model].name;
    probe.resolution = r.resolution;
    probe.method = r.method;
    probe.seed = r.seed;
    if (done.count(probe.key()))
      ++summary.runs_resumed;
    else
      todo.push_back(r);
  }

  std::map<std::pair<int, int>, std::shared_ptr<Prepared>> prepared;
  for (const RunSpec& r : todo) {
    auto& p = prepared[{r.model, r.resolution}];
    if (!p) p = std::make_shared<Prepared>();
    ++p->remaining;
  }

  ResultsAppender appender(o.out_dir);
  std::atomic<std::size_t> next{0};
  std::mutex shared_mutex;  // guards `prepared` lookups, the summary and progress calls
  std::exception_ptr failure;
  long finished = 0;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const RunSpec& spec = todo[i];
      const CorpusModel& model = scan.accepted[spec.model];
      std::shared_ptr<Prepared> p;
      {
        std::lock_guard<std::mutex> lock(shared_mutex);
        if (failure) return;
        p = prepared.at({spec.model, spec.resolution});
      }
      BenchRow row;
      row.run = spec.index;
      row.model = model.name;
      row.resolution = spec.resolution;
      row.method = spec.method;
      row.seed = spec.seed;
      {
        std::lock_guard<std::mutex> lock(p->mutex);
        if (!p->ready) prepare(*p, model, spec.resolution);
      }
      // After `ready`, the mesh is read-only until the last user drops it.
      row.faces = p->mesh.num_faces();
      if (!p->error.empty())
        row.reason = p->error;
      else
        row = evaluate(p->mesh, p->topo, spec, o, row);
      try {
        appender.append(row);
      } catch (...) {
        std::lock_guard<std::mutex> lock(shared_mutex);
        if (!failure) failure = std::current_exception();
        return;
      }
      std::lock_guard<std::mutex> lock(shared_mutex);
      if (--p->remaining == 0) prepared.erase({spec.model, spec.resolution});
      ++finished;
      if (row.outcome == Outcome::kNet) ++summary.nets;
      else if (row.outcome == Outcome::kApproximation) ++summary.approximations;
      else ++summary.failures;
      if (o.progress)
        o.progress("bench", double(finished) / double(todo.size()),
                   model.name + " " + std::to_string(row.faces) + " " + spec.method + ": " + outcome_name(row.outcome));
    }
  };
  const int threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(o.jobs), std::max<std::size_t>(todo.size(), 1)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return summary;
}

MergeSummary merge_results(const std::vector<std::string>& inputs, const std::string& out_dir) {
  if (inputs.empty()) throw UsageError("bench merge needs at least one results folder");
  MergeSummary summary;
  ordered_json first;
  std::map<std::string, std::string> owner;  // run key -> input folder
  std::vector<BenchRow> rows;
  for (const std::string& dir : inputs) {
    const ordered_json man = read_manifest(dir);
    if (summary.inputs == 0)
      first = man;
    else if (comparable(man, false) != comparable(first, false))
      throw UsageError(dir + " was made with other options than " + inputs.front() + " (compare their bench.json)");
    ++summary.inputs;
    if (!fs::exists(fs::path(dir) / "results.jsonl")) throw InputError(dir, "no results.jsonl");
    for (BenchRow& r : read_results(dir).rows) {
      const auto [it, fresh] = owner.emplace(r.key(), dir);
      if (!fresh) throw UsageError("run " + r.key() + " is in both " + it->second + " and " + dir);
      rows.push_back(std::move(r));
    }
  }
  std::sort(rows.begin(), rows.end(), [](const BenchRow& a, const BenchRow& b) {
    return a.run != b.run ? a.run < b.run : a.key() < b.key();
  });
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir, ec)) throw OutputError(out_dir, "cannot create the results folder");
  write_results(out_dir, rows);
  first["shard"] = "0/1";
  write_file_atomically((fs::path(out_dir) / "bench.json").string(), first.dump(2) + "\n");
  const fs::path corpus = fs::path(inputs.front()) / "corpus.csv";
  if (fs::exists(corpus, ec)) {
    std::ifstream in(corpus, std::ios::binary);
    write_file_atomically((fs::path(out_dir) / "corpus.csv").string(),
                          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  summary.rows = static_cast<long>(rows.size());
  return summary;
}

}  // namespace flowfold::bench
