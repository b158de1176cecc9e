#pragma once
// The study's run list: model × resolution × method × seed, in that nesting order, and its shards.
// Every process of a distributed study computes the same list from the same corpus and options, so a shard
// is just a set of indices: no coordination needed.
#include <cstdint>
#include <string>
#include <vector>

namespace flowfold::bench {

/// The resolutions of the paper's study (§5), in faces.
const std::vector<int>& default_resolutions();
/// The eight methods of the study: Tabu Unfolding and the pipeline with each of the seven flows.
const std::vector<std::string>& study_methods();
/// Every method `flowfold bench` runs, in report order: the study's eight and "tabu-plain", the paper's Tabu
/// (Steepest Edge start, none of our additions, every triangle free, no seam polishing) beside "tabu", ours.
const std::vector<std::string>& bench_methods();

/// One accepted corpus model: its name (path relative to the corpus) and face count after validation.
struct CorpusModel {
  std::string name;
  std::string path;
  int faces = 0;
};

struct RunSpec {
  long index = 0;        ///< position in the full run list
  int model = 0;         ///< index into the model list
  int resolution = 0;    ///< target faces
  std::string method;
  std::uint64_t seed = 1;
};

/// For each model (in the given order), each resolution not above its face count (ascending), each
/// method (given order), each seed. A resolution above a model's face count is left out: decimation only
/// removes faces.
std::vector<RunSpec> make_run_list(const std::vector<CorpusModel>& models, const std::vector<int>& resolutions,
                                   const std::vector<std::string>& methods, const std::vector<std::uint64_t>& seeds);

/// Shard `index` of `count` (0 <= index < count): the runs whose index % count == index. Round-robin, so
/// each shard gets every model and method in about equal share and shards finish at about the same time.
struct Shard {
  int index = 0, count = 1;
};
/// Parses "i/n" (0-based i). \throw UsageError when malformed or i >= n.
Shard parse_shard(const std::string& text);
std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& runs, const Shard& shard);

}  // namespace flowfold::bench
