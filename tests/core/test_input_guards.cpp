// The guards every untrusted input passes before a parser or an allocation: the JSON depth scan
// (core/json_depth.h) and the bounded whole-file read (core/read_file.h).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "core/json_depth.h"
#include "core/read_file.h"

using flowfold::json_too_deep_at;
using flowfold::read_regular_file;

TEST_CASE("json depth: the first bracket past the limit, brackets inside strings and escapes not counted") {
  const size_t npos = std::string::npos;
  CHECK(json_too_deep_at("{}", 1) == npos);
  CHECK(json_too_deep_at("[[]]", 1) == 1);
  CHECK(json_too_deep_at("[[]]", 2) == npos);
  CHECK(json_too_deep_at(R"({"a":[{"b":1}]})", 3) == npos);
  CHECK(json_too_deep_at(R"({"a":[{"b":1}]})", 2) == 6);
  CHECK(json_too_deep_at(R"(["[[[[", "{{{{"])", 1) == npos);          // inside strings
  CHECK(json_too_deep_at(R"(["\"[[[[", "\\", [1]])", 1) == 17);       // \" does not end a string, \\ does
  CHECK(json_too_deep_at(std::string(100000, '[') + std::string(100000, ']'), 128) == 128);
  CHECK(json_too_deep_at(std::string(128, '[') + std::string(128, ']'), 128) == npos);
  // Unbalanced closers never make the depth negative (a later opener counts from 0).
  CHECK(json_too_deep_at("]]]][[", 2) == npos);
  CHECK(json_too_deep_at("]]]][[[", 2) == 6);
}

TEST_CASE("read_regular_file: bytes of a regular file; directories, devices, FIFOs and oversized files refused") {
  const auto dir = std::filesystem::temp_directory_path() / ("flowfold-guards-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "f.txt").string();
  std::ofstream(file) << "hello";
  const auto ok = read_regular_file(file, 5);
  CHECK(ok.error.empty());
  CHECK(ok.bytes == "hello");
  const auto big = read_regular_file(file, 4);
  CHECK(big.bytes.empty());
  CHECK(big.error.find("larger than") != std::string::npos);
  CHECK(read_regular_file(dir.string(), 1000).error.find("directory") != std::string::npos);
  CHECK(read_regular_file("/dev/zero", 1000).error.find("not a regular file") != std::string::npos);
  CHECK(read_regular_file((dir / "missing").string(), 1000).error == "no such file");
  const std::string fifo = (dir / "fifo").string();
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK(read_regular_file(fifo, 1000).error.find("not a regular file") != std::string::npos);  // and did not block
  std::filesystem::remove_all(dir);
}
