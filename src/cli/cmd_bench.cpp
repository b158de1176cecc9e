// `flowfold bench CORPUS -o results/`: the paper's study (§5) on a corpus, resumable and sharded;
// `flowfold bench merge SHARD_DIR... -o results/` joins shards; `flowfold bench report results/ -o report/`.
#include <iostream>
#include <mutex>
#include <sstream>
#include <unistd.h>

#include "bench/bench.h"
#include "bench/report.h"
#include "cli/command.h"
#include "core/error.h"

namespace flowfold::cli {

namespace {

struct BenchArgs {
  std::string corpus, out, methods = "tabu,ccf0,ccf1,ccf2,cmcf,iif,enaf,aef", faces, shard = "0/1";
  double time_limit = 5.0;
  long iterations = 0;
  int jobs = 1, seeds = 1;
  std::uint64_t seed = 1;
  bool resume = false;
  bool any_genus = false;
  std::vector<std::string> merge_inputs;
  std::string merge_out, report_in, report_out;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<int> parse_faces(const std::string& s) {
  std::vector<int> out;
  for (const std::string& item : split(s)) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || v < 4) throw UsageError("--faces wants face counts >= 4 separated by commas, got '" + s + "'");
    out.push_back(v);
  }
  return out;
}

std::function<int()> setup_bench(CLI::App& app, const GlobalOptions& global) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Run the paper's evaluation on a corpus folder (see docs/bench.md)");
  cmd->add_option("corpus", a->corpus, "Folder of models (searched recursively)");
  cmd->add_option("-o,--out", a->out, "Results folder (results.jsonl, results.csv, corpus.csv, bench.json)");
  cmd->add_option("--methods", a->methods, "Comma-separated: tabu,ccf0,ccf1,ccf2,cmcf,iif,enaf,aef; also tabu-plain (the paper's Tabu)")->capture_default_str();
  cmd->add_option("--faces", a->faces, "Resolutions, comma-separated (default 100,200,400,600,800,1000,1250,1500,1750,2000)");
  cmd->add_option("--time-limit", a->time_limit, "Seconds per run (Tabu, or the whole approximation pipeline)")
      ->capture_default_str();
  cmd->add_option("--iterations", a->iterations,
                  "Tabu iterations per run / per reverse step (0: none); makes rows reproducible")
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "First seed")->capture_default_str();
  cmd->add_option("--seeds", a->seeds, "Seeds per model, resolution and method (seed, seed+1, ...)")->capture_default_str();
  cmd->add_option("-j,--jobs", a->jobs, "Runs at the same time (each single-threaded)")->capture_default_str();
  cmd->add_option("--shard", a->shard, "Run only slice I of N of the run list (0-based, e.g. 3/16)")->capture_default_str();
  cmd->add_flag("--any-genus", a->any_genus,
               "Also keep closed one-piece models of genus > 0 (Tabu runs; cMCF and IIF need genus 0)");
  cmd->add_flag("--resume", a->resume, "Continue the results already in the folder, skipping finished runs");

  CLI::App* merge = cmd->add_subcommand("merge", "Join the results folders of shards");
  merge->add_option("inputs", a->merge_inputs, "Shard results folders")->required();
  merge->add_option("-o,--out", a->merge_out, "Merged results folder")->required();
  CLI::App* report = cmd->add_subcommand("report", "Draw the figures and the table of a results folder");
  report->add_option("results", a->report_in, "Results folder")->required();
  report->add_option("-o,--out", a->report_out, "Report folder (SVG, PDF, table.md, index.html)")->required();

  return [a, cmd, merge, report, &global]() -> int {
    if (merge->parsed()) {
      const bench::MergeSummary s = bench::merge_results(a->merge_inputs, a->merge_out);
      if (!global.quiet)
        std::cerr << "flowfold: merged " << s.rows << " runs from " << s.inputs << " folders into " << a->merge_out << "\n";
      return 0;
    }
    if (report->parsed()) {
      const bench::ReportSummary s = bench::write_report(a->report_in, a->report_out);
      if (!global.quiet)
        std::cerr << "flowfold: wrote " << s.files.size() << " files to " << a->report_out << " (open index.html)\n";
      return 0;
    }
    if (a->corpus.empty()) throw UsageError("bench wants a corpus folder (or the subcommand merge / report)");
    if (a->out.empty()) throw UsageError("bench wants a results folder: -o results/");
    bench::BenchOptions o;
    o.methods = split(a->methods);
    if (!a->faces.empty()) o.resolutions = parse_faces(a->faces);
    if (a->seeds < 1 || a->seeds > 1000) throw UsageError("--seeds wants 1..1000");
    o.seeds.clear();
    for (int i = 0; i < a->seeds; ++i) o.seeds.push_back(a->seed + static_cast<std::uint64_t>(i));
    o.time_limit = a->time_limit;
    o.iterations = a->iterations;
    o.jobs = a->jobs;
    o.shard = bench::parse_shard(a->shard);
    o.resume = a->resume;
    o.any_genus = a->any_genus;
    o.out_dir = a->out;
    const bool tty = isatty(STDERR_FILENO);
    if (!global.quiet && tty) {
      auto mutex = std::make_shared<std::mutex>();
      o.progress = [mutex](const std::string& stage, double fraction, const std::string& detail) {
        std::lock_guard<std::mutex> lock(*mutex);
        std::cerr << "\r\033[K" << stage << " " << (fraction >= 0 ? std::to_string(int(fraction * 100)) + "% " : "")
                  << detail << std::flush;
      };
    }
    const bench::BenchSummary s = bench::run_bench(a->corpus, o);
    if (!global.quiet) {
      if (tty) std::cerr << "\r\033[K";
      std::cerr << "flowfold: " << a->corpus << ": " << s.models << " models kept, " << s.rejected
                << " left out (see corpus.csv); " << s.runs_shard << " of " << s.runs_total << " runs in this shard, "
                << s.runs_resumed << " resumed, now " << s.nets << " nets, " << s.approximations << " approximations, "
                << s.failures << " failed";
      if (s.bad_lines) std::cerr << "; dropped " << s.bad_lines << " unreadable result lines";
      std::cerr << "\n";
    }
    return 0;
  };
}

Registrar registrar("bench", setup_bench);

}  // namespace

}  // namespace flowfold::cli
