// The bench on a tiny corpus with iteration budgets (no time limit), so rows are reproducible but for time.
#include <doctest/doctest.h>

#include <cmath>
#include <chrono>
#include <csignal>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <set>

#include "bench/bench.h"
#include "approx/policy.h"
#include "bench/corpus.h"
#include "bench/report.h"
#include "bench_test_util.h"
#include "core/error.h"
#include "mesh/decimate.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/metrics.h"

using namespace flowfold;
using namespace flowfold::bench;
using namespace flowfold::bench::test;

namespace {

BenchOptions tiny_options(const std::string& out) {
  BenchOptions o;
  o.methods = {"tabu", "cmcf"};
  o.resolutions = {100, 200};
  o.time_limit = 0.0;  // budgets only: reproducible rows
  o.iterations = 300;
  o.out_dir = out;
  return o;
}

// One full run of the tiny study, made once and shared by the tests below.
const std::vector<BenchRow>& reference_rows() {
  static const std::vector<BenchRow> rows = [] {
    const std::string corpus = tiny_corpus();
    BenchOptions o = tiny_options(fresh_dir("single"));
    o.jobs = 2;
    run_bench(corpus, o);
    return read_results(o.out_dir).rows;
  }();
  return rows;
}

}  // namespace

TEST_CASE("corpus filter keeps closed genus-0 single components and names the reason for the rest") {
  const std::string corpus = tiny_corpus();
  std::ofstream(corpus + "/garbage.stl") << "solid x\nthis is not stl\n";
  write_obj(corpus + "/open.obj", make_open_cylinder(1.0, 1.0, 8, 2));
  const CorpusScan scan = scan_corpus(corpus);
  REQUIRE(scan.accepted.size() == 2);
  CHECK(scan.accepted[0].name == "ellipsoid.obj");
  CHECK(scan.accepted[1].name == "sphere.obj");
  CHECK(scan.accepted[1].faces == 320);
  REQUIRE(scan.rejected.size() == 3);
  for (const RejectedModel& r : scan.rejected) {
    if (r.name == "torus.obj") CHECK(r.reason == "genus 1");
    if (r.name == "open.obj") CHECK(r.reason.rfind("open:", 0) == 0);
    CHECK(!r.reason.empty());
  }
  CHECK_THROWS_AS(scan_corpus(corpus + "/missing"), InputError);
  // In parallel: the same lists in the same order.
  const CorpusScan parallel = scan_corpus(corpus, {}, 3);
  REQUIRE(parallel.accepted.size() == scan.accepted.size());
  REQUIRE(parallel.rejected.size() == scan.rejected.size());
  for (std::size_t i = 0; i < scan.accepted.size(); ++i) CHECK(parallel.accepted[i].name == scan.accepted[i].name);
  for (std::size_t i = 0; i < scan.rejected.size(); ++i) CHECK(parallel.rejected[i].reason == scan.rejected[i].reason);
}

TEST_CASE("--any-genus keeps the closed torus the paper's filter leaves out; Tabu unfolds it, cMCF names why not") {
  const std::string corpus = tiny_corpus();
  const CorpusScan scan = scan_corpus(corpus, {}, 1, true);
  std::set<std::string> kept;
  for (const CorpusModel& m : scan.accepted) kept.insert(m.name);
  CHECK(kept.count("torus.obj") == 1);
  CHECK(kept.count("sphere.obj") == 1);
  CHECK(scan.accepted.size() == scan_corpus(corpus).accepted.size() + 1);
  BenchOptions o = tiny_options(fresh_dir("any-genus"));
  o.resolutions = {100};
  o.any_genus = true;
  run_bench(corpus, o);
  int torus_rows = 0;
  for (const BenchRow& r : read_results(o.out_dir).rows) {
    if (r.model != "torus.obj") continue;
    ++torus_rows;
    CAPTURE(r.method);
    CAPTURE(r.reason);
    if (r.method == "tabu") CHECK(r.outcome == Outcome::kNet);
    if (r.method == "cmcf") {
      CHECK(r.outcome == Outcome::kFailed);
      CHECK(r.reason.find("genus") != std::string::npos);
    }
  }
  CHECK(torus_rows == 2);
}

TEST_CASE("every run is recorded once, with metrics only from checked nets") {
  const auto& rows = reference_rows();
  REQUIRE(rows.size() == 2 * 2 * 2);  // models x resolutions x methods
  std::set<std::string> keys;
  for (const BenchRow& r : rows) {
    keys.insert(r.key());
    CHECK(std::abs(r.faces - r.resolution) <= r.resolution / 100 + 1);  // decimation within 1%
    if (r.outcome == Outcome::kFailed) {
      CHECK(!r.reason.empty());
      continue;
    }
    CHECK(r.coverage > 0.0);
    CHECK(r.coverage <= 1.0 + 1e-12);
    CHECK(r.aspect_ratio >= 1.0);
    CHECK(r.branching >= 1.0);
    CHECK(r.height >= 1);
    CHECK(r.height < r.faces);
    if (r.outcome == Outcome::kApproximation) CHECK(r.hausdorff > 0.0);
    if (r.method == "tabu") CHECK(r.accumulated_overlaps == 0);
  }
  CHECK(keys.size() == rows.size());
  int counted = 0;
  for (const BenchRow& r : rows) counted += r.outcome != Outcome::kFailed;
  CHECK(counted > 0);  // a sphere at 100 faces unfolds
}

TEST_CASE("shards merged equal the single run's rows") {
  const std::string corpus = tiny_corpus();
  std::vector<std::string> dirs;
  long total = 0;
  for (int i = 0; i < 3; ++i) {
    BenchOptions o = tiny_options(fresh_dir("shard" + std::to_string(i)));
    o.shard = {i, 3};
    const BenchSummary s = run_bench(corpus, o);
    total += s.runs_shard;
    CHECK(s.runs_total == 8);
    dirs.push_back(o.out_dir);
  }
  CHECK(total == 8);
  const std::string merged = fresh_dir("merged");
  const MergeSummary m = merge_results(dirs, merged);
  CHECK(m.rows == 8);
  const auto rows = read_results(merged).rows;
  for (std::size_t i = 1; i < rows.size(); ++i) CHECK(rows[i - 1].run < rows[i].run);  // sorted by run
  CHECK(rows_without_time(rows) == rows_without_time(reference_rows()));

  // A shard given twice would double rows: refused.
  CHECK_THROWS_AS(merge_results({dirs[0], dirs[0]}, fresh_dir("merged2")), UsageError);
}

TEST_CASE("resume after a kill: no duplicate and no missing row") {
  const std::string corpus = tiny_corpus();
  const std::string out = fresh_dir("resume");
  run_bench(corpus, tiny_options(out));
  // Simulate a kill in the middle of writing: cut results.jsonl inside its fourth line.
  const std::string path = out + "/results.jsonl";
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  std::size_t cut = 0;
  for (int line = 0; line < 3; ++line) cut = text.find('\n', cut) + 1;
  cut += 25;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text.substr(0, cut);
  CHECK(read_results(out).rows.size() == 3);
  CHECK(read_results(out).bad_lines == 1);

  // Without --resume the folder is protected.
  CHECK_THROWS_AS(run_bench(corpus, tiny_options(out)), UsageError);
  // With other options, resume is refused.
  BenchOptions other = tiny_options(out);
  other.iterations = 301;
  other.resume = true;
  CHECK_THROWS_AS(run_bench(corpus, other), UsageError);

  BenchOptions o = tiny_options(out);
  o.resume = true;
  const BenchSummary s = run_bench(corpus, o);
  CHECK(s.runs_resumed == 3);
  CHECK(s.bad_lines == 1);
  CHECK(s.nets + s.approximations + s.failures == 5);
  const ResultsRead after = read_results(out);
  CHECK(after.duplicates == 0);
  CHECK(after.bad_lines == 0);
  CHECK(rows_without_time(after.rows) == rows_without_time(reference_rows()));
  // The CSV follows: header plus one line per row.
  std::ifstream csv(out + "/results.csv");
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  CHECK(lines == 1 + 8);

  // Resuming a finished study runs nothing.
  const BenchSummary again = run_bench(corpus, o);
  CHECK(again.runs_resumed == 8);
  CHECK(again.nets + again.approximations + again.failures == 0);
}

TEST_CASE("resume after killing the process that runs the bench") {
  const std::string corpus = tiny_corpus();
  const std::string out = fresh_dir("killed");
  const std::string path = out + "/results.jsonl";
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // the bench, killed from outside at an arbitrary point
    try {
      run_bench(corpus, tiny_options(out));
    } catch (...) {
    }
    _exit(0);
  }
  // Kill it as soon as its first row is written (or when it is done, on a fast machine).
  int status = 0;
  std::size_t rows_at_kill = 0;
  for (int waited = 0; waited < 60000; ++waited) {
    if (waitpid(child, &status, WNOHANG) == child) break;
    std::ifstream in(path);
    std::string line;
    rows_at_kill = 0;
    while (std::getline(in, line)) ++rows_at_kill;
    if (rows_at_kill >= 1) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  MESSAGE("rows written when killed: " << rows_at_kill);
  BenchOptions o = tiny_options(out);
  o.resume = true;
  const BenchSummary s = run_bench(corpus, o);
  CHECK(s.runs_resumed + s.nets + s.approximations + s.failures == 8);
  const ResultsRead after = read_results(out);
  CHECK(after.duplicates == 0);
  CHECK(after.bad_lines == 0);
  CHECK(rows_without_time(after.rows) == rows_without_time(reference_rows()));
}

TEST_CASE("tabu-plain runs the paper's Tabu beside ours: the row is what that unfolding gives") {
  const std::string corpus = tiny_corpus();
  BenchOptions o = tiny_options(fresh_dir("plain"));
  o.methods = {"tabu", "tabu-plain"};
  o.resolutions = {100};
  run_bench(corpus, o);
  const auto rows = read_results(o.out_dir).rows;
  REQUIRE(rows.size() == 2 * 2);
  for (const BenchRow& r : rows) {
    if (r.method != "tabu-plain") continue;
    // The same unfolding made directly: the paper's Tabu (TabuOptions{}: Steepest Edge start, none of our
    // additions), every triangle free, no polishing, on the model decimated as the bench does.
    const Mesh full = load_valid_mesh(corpus + "/" + r.model);
    const Mesh mesh = decimate_mesh(full, {100});
    UnfoldPolicyOptions p;
    p.method = "tabu";
    p.tabu = TabuOptions{};
    p.tabu.seed = r.seed;
    p.tabu.time_limit = 0.0;
    p.tabu.max_iterations = o.iterations;
    p.keep_flat_faces = false;
    p.polish_seams = false;
    const UnfoldOutcome direct = unfold_mesh(mesh, build_topology(mesh.num_vertices(), mesh.faces), p);
    CHECK(r.faces == mesh.num_faces());
    CHECK(r.iterations == direct.iterations);
    CHECK(r.outcome == (direct.overlap_free ? Outcome::kNet : Outcome::kFailed));
    CHECK(r.accumulated_overlaps == 0);
    if (r.outcome == Outcome::kNet) CHECK(r.coverage == doctest::Approx(net_metrics(direct.net).coverage));
  }
  // The report keeps the two Tabus apart, tabu-plain right after tabu.
  const std::vector<CellStats> stats = aggregate(rows);
  REQUIRE(stats.size() == 4);  // per method: resolution 100 and "all"
  CHECK(stats[0].method == "tabu");
  CHECK(stats[2].method == "tabu-plain");
  CHECK(std::isnan(stats[2].overlaps_median));  // no reverse walk
}

TEST_CASE("bad bench options are usage errors") {
  const std::string corpus = tiny_corpus();
  BenchOptions o = tiny_options(fresh_dir("bad"));
  o.methods = {"tabu", "nope"};
  CHECK_THROWS_AS(run_bench(corpus, o), UsageError);
  o = tiny_options(fresh_dir("bad"));
  o.methods = {"auto"};  // the policy's route, not a study method
  CHECK_THROWS_AS(run_bench(corpus, o), UsageError);
  o = tiny_options(fresh_dir("bad"));
  o.resolutions = {2};
  CHECK_THROWS_AS(run_bench(corpus, o), UsageError);
  o = tiny_options(fresh_dir("bad"));
  o.jobs = 0;
  CHECK_THROWS_AS(run_bench(corpus, o), UsageError);
  o = tiny_options(fresh_dir("bad"));
  o.iterations = 0;  // with no time limit: unbounded
  CHECK_THROWS_AS(run_bench(corpus, o), UsageError);
}
