#pragma once
// `flowfold bench`: the paper's study (§5) on any corpus. Filters the corpus, makes every model at every
// resolution (OpenMesh quadric decimation), runs every method with every seed, checks every net it counts
// with check_net, and appends one row per run to the results folder as the run ends (resumable).
#include <cstdint>
#include <string>
#include <vector>

#include "bench/results.h"
#include "bench/run_list.h"
#include "core/progress.h"

namespace flowfold::bench {

struct BenchOptions {
  std::vector<std::string> methods = study_methods();
  std::vector<int> resolutions = default_resolutions();
  std::vector<std::uint64_t> seeds = {1};
  /// Seconds per run: Tabu's time limit for "tabu", the whole approximation pipeline's for a flow. <= 0: none.
  double time_limit = 5.0;
  /// Tabu iterations per run ("tabu") and per reverse step (flows); 0: none. With a budget and no time limit
  /// hit, rows are reproducible to the byte except `seconds`.
  long iterations = 0;
  int jobs = 1;                 ///< runs at the same time (threads); each run is single-threaded
  /// Also keep closed one-piece models of genus > 0 (the paper's filter keeps genus 0 only): Tabu runs on them,
  /// cMCF and IIF fail with "needs genus 0". Recorded in bench.json only when set.
  bool any_genus = false;
  Shard shard;                  ///< this process's slice of the run list
  bool resume = false;          ///< continue the results already in out_dir (same options required)
  std::string out_dir;          ///< results folder: results.jsonl, results.csv, corpus.csv, bench.json
  ProgressCallback progress;    ///< called from worker threads, serialised
};

struct BenchSummary {
  int models = 0, rejected = 0;  ///< corpus models kept and left out
  long runs_total = 0;           ///< the full run list
  long runs_shard = 0;           ///< this shard's runs
  long runs_resumed = 0;         ///< already in the results, skipped
  long nets = 0, approximations = 0, failures = 0;  ///< outcomes of the runs made now
  int bad_lines = 0;             ///< unreadable lines dropped on resume (a run killed mid-write)
};

/// Runs this shard of the study. Creates out_dir. The manifest bench.json records the options; --resume
/// requires the same methods, resolutions, seeds, budgets and shard.
/// \throw UsageError for bad options, or results already in out_dir without `resume`;
///        InputError when the corpus folder cannot be read; OutputError when results cannot be written.
BenchSummary run_bench(const std::string& corpus_dir, const BenchOptions& options);

struct MergeSummary {
  long rows = 0;
  int inputs = 0;
};

/// Joins the results folders of shards into `out_dir`: the rows of all inputs sorted by run index, the
/// corpus list of the first input, the manifest without the shard. Unreadable lines are dropped.
/// \throw UsageError when manifests disagree (other options) or a run appears in two inputs;
///        InputError when an input has no results.
MergeSummary merge_results(const std::vector<std::string>& inputs, const std::string& out_dir);

}  // namespace flowfold::bench
