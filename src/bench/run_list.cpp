#include "bench/run_list.h"

#include <algorithm>
#include <charconv>

#include "core/error.h"

namespace flowfold::bench {

const std::vector<int>& default_resolutions() {
  static const std::vector<int> r = {100, 200, 400, 600, 800, 1000, 1250, 1500, 1750, 2000};
  return r;
}

const std::vector<std::string>& study_methods() {
  static const std::vector<std::string> m = {"tabu", "ccf0", "ccf1", "ccf2", "cmcf", "iif", "enaf", "aef"};
  return m;
}

const std::vector<std::string>& bench_methods() {
  static const std::vector<std::string> m = {"tabu", "tabu-plain", "ccf0", "ccf1", "ccf2", "cmcf", "iif", "enaf", "aef"};
  return m;
}

std::vector<RunSpec> make_run_list(const std::vector<CorpusModel>& models, const std::vector<int>& resolutions,
                                   const std::vector<std::string>& methods, const std::vector<std::uint64_t>& seeds) {
  std::vector<int> sorted = resolutions;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  std::vector<RunSpec> runs;
  long index = 0;
  for (int m = 0; m < static_cast<int>(models.size()); ++m)
    for (int res : sorted) {
      if (res > models[m].faces) continue;
      for (const std::string& method : methods)
        for (std::uint64_t seed : seeds) runs.push_back({index++, m, res, method, seed});
    }
  return runs;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  const auto parse = [&](std::string_view part, int& value) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !parse(all.substr(0, slash), s.index) || !parse(all.substr(slash + 1), s.count) ||
      s.count < 1 || s.index < 0 || s.index >= s.count)
    throw UsageError("--shard wants I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  return s;
}

std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& runs, const Shard& shard) {
  std::vector<RunSpec> out;
  for (const RunSpec& r : runs)
    if (r.index % shard.count == shard.index) out.push_back(r);
  return out;
}

}  // namespace flowfold::bench
