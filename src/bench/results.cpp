#include "bench/results.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flowfold::bench {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string jsonl_path(const std::string& dir) { return (fs::path(dir) / "results.jsonl").string(); }
std::string csv_path(const std::string& dir) { return (fs::path(dir) / "results.csv").string(); }

// Shortest text that reads back to the same double, so CSV and JSON agree and merges compare exactly.
std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out + "\"";
}

template <class T>
T get(const json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw InputError("", std::string("results row without \"") + name + "\"");
  return it->get<T>();
}

// One line per row: a reason never spans lines, whatever a solver put into it.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::FILE* open_append(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw OutputError(path, "cannot open for appending");
  return f;
}

void write_or_throw(std::FILE* f, const std::string& text, const std::string& path) {
  if (std::fwrite(text.data(), 1, text.size(), f) != text.size() || std::fflush(f) != 0)
    throw OutputError(path, "write failed");
}

}  // namespace

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kNet: return "net";
    case Outcome::kApproximation: return "approximation";
    case Outcome::kFailed: return "failed";
  }
  return "failed";
}

Outcome outcome_from_name(const std::string& name) {
  if (name == "net") return Outcome::kNet;
  if (name == "approximation") return Outcome::kApproximation;
  if (name == "failed") return Outcome::kFailed;
  throw InputError("", "unknown outcome '" + name + "'");
}

std::string BenchRow::key() const {
  return model + "|" + std::to_string(resolution) + "|" + method + "|" + std::to_string(seed);
}

namespace {

// Every field of a row with its column name, in column order: the one list that the JSON writer, the JSON
// reader, the CSV header and the CSV writer all walk, so the formats cannot drift apart.
template <class Row, class Visit>
void for_each_field(Row& r, Visit&& visit) {
  visit("run", r.run);
  visit("model", r.model);
  visit("resolution", r.resolution);
  visit("faces", r.faces);
  visit("method", r.method);
  visit("seed", r.seed);
  visit("outcome", r.outcome);
  visit("seconds", r.seconds);
  visit("iterations", r.iterations);
  visit("accumulated_overlaps", r.accumulated_overlaps);
  visit("coverage", r.coverage);
  visit("aspect_ratio", r.aspect_ratio);
  visit("branching", r.branching);
  visit("height", r.height);
  visit("hausdorff", r.hausdorff);
  visit("step", r.step);
  visit("steps", r.steps);
  visit("reason", r.reason);
}

template <class T>
constexpr bool is_outcome = std::is_same_v<std::remove_cvref_t<T>, Outcome>;

}  // namespace

std::string to_json_line(const BenchRow& r) {
  // Field order fixed by ordered_json so identical rows are identical bytes.
  nlohmann::ordered_json j;
  for_each_field(r, [&](const char* name, const auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    if constexpr (is_outcome<T>) j[name] = outcome_name(value);
    else if constexpr (std::is_same_v<T, std::string>) j[name] = one_line(value);
    else j[name] = value;
  });
  return j.dump();
}

BenchRow from_json_line(const std::string& line) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {
    throw InputError("", std::string("results line is not JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError("", "results line is not a JSON object");
  BenchRow r;
  try {
    for_each_field(r, [&](const char* name, auto& value) {
      using T = std::remove_cvref_t<decltype(value)>;
      if constexpr (is_outcome<T>) value = outcome_from_name(get<std::string>(j, name));
      else value = get<T>(j, name);
    });
  } catch (const json::exception& e) {
    throw InputError("", std::string("results row has a field of the wrong type: ") + e.what());
  }
  return r;
}

std::string csv_header() {
  std::string header;
  BenchRow names;
  for_each_field(names, [&](const char* name, const auto&) {
    if (!header.empty()) header += ',';
    header += name;
  });
  return header + "\n";
}

std::string to_csv_line(const BenchRow& r) {
  std::ostringstream s;
  bool first = true;
  for_each_field(r, [&](const char*, const auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    if (!first) s << ',';
    first = false;
    if constexpr (is_outcome<T>) s << outcome_name(value);
    else if constexpr (std::is_same_v<T, std::string>) s << csv_field(value);
    else if constexpr (std::is_floating_point_v<T>) s << number(value);
    else s << value;
  });
  s << '\n';
  return s.str();
}

ResultsRead read_results(const std::string& dir) {
  ResultsRead out;
  const std::string path = jsonl_path(dir);
  std::error_code ec;
  if (!fs::exists(path, ec)) return out;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot read");
  std::set<std::string> seen;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    BenchRow row;
    try {
      row = from_json_line(line);
    } catch (const InputError&) {
      ++out.bad_lines;
      continue;
    }
    if (!seen.insert(row.key()).second) {
      ++out.duplicates;
      continue;
    }
    out.rows.push_back(std::move(row));
  }
  if (in.bad()) throw InputError(path, "read error");
  return out;
}

void write_results(const std::string& dir, const std::vector<BenchRow>& rows) {
  std::string jsonl, csv = csv_header();
  for (const BenchRow& r : rows) {
    jsonl += to_json_line(r) + "\n";
    csv += to_csv_line(r);
  }
  write_file_atomically(jsonl_path(dir), jsonl);
  write_file_atomically(csv_path(dir), csv);
}

ResultsAppender::ResultsAppender(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  const bool new_csv = !fs::exists(csv_path(dir), ec) || fs::file_size(csv_path(dir), ec) == 0;
  jsonl_ = open_append(jsonl_path(dir));
  try {
    csv_ = open_append(csv_path(dir));
    if (new_csv) write_or_throw(csv_, csv_header(), csv_path(dir));
  } catch (...) {
    std::fclose(jsonl_);
    if (csv_) std::fclose(csv_);
    throw;
  }
}

ResultsAppender::~ResultsAppender() {
  std::fclose(jsonl_);
  std::fclose(csv_);
}

void ResultsAppender::append(const BenchRow& row) {
  const std::string line = to_json_line(row) + "\n";
  const std::string csv = to_csv_line(row);
  std::lock_guard<std::mutex> lock(mutex_);
  // The JSON line is the record resume reads; the CSV follows it.
  write_or_throw(jsonl_, line, jsonl_path(dir_));
  write_or_throw(csv_, csv, csv_path(dir_));
}

}  // namespace flowfold::bench
