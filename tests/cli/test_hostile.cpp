// Issue 19: hostile and careless input. The corpus is made by tests/data/hostile/make_hostile.py (nothing
// committed but the script); each case runs the release binary under an address-space limit (setrlimit,
// as `ulimit -v`) and a time limit, and must end by the exit code it names with, on failure, exactly one
// stderr line naming the file; its peak resident memory (wait4's ru_maxrss) must stay under the limit.
// Then output safety: outputs that would replace an input or each other are refused and the input keeps its
// bytes; a run killed by SIGINT/SIGTERM leaves no temporary and no partial page set.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/cli_support.h"

namespace fs = std::filesystem;

namespace {

using flowfold::test::read_file;
using flowfold::test::run_command;
using flowfold::test::scratch_dir;
using Json = nlohmann::json;

struct Run {
  bool exited = false;   // ended by exit(), not by a signal
  int code = -1;
  bool timed_out = false;
  long peak_kb = 0;      // ru_maxrss
  std::string err;       // stderr
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// Runs flowfold with `args` under `mb` MiB of address space; kills it after `seconds`, or after `signal_after`
// seconds with `signal` when that is given (for the interruption tests).
// With `file_kb` > 0, no file may grow past that many KiB (RLIMIT_FSIZE, SIGXFSZ ignored): writes then fail
// with EFBIG, as on a full disk.
Run run_limited(const std::vector<std::string>& args, long mb, double seconds, const fs::path& err_file,
                int signal = 0, double signal_after = 0, long file_kb = 0) {
  Run r;
  const pid_t pid = fork();
  if (pid == 0) {
    if (mb > 0) {
      struct rlimit lim {static_cast<rlim_t>(mb) << 20, static_cast<rlim_t>(mb) << 20};
      setrlimit(RLIMIT_AS, &lim);
    }
    if (file_kb > 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      struct rlimit lim {static_cast<rlim_t>(file_kb) << 10, static_cast<rlim_t>(file_kb) << 10};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    const int out = open("/dev/null", O_WRONLY);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    std::vector<char*> argv;
    static std::string binary = FLOWFOLD_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool signalled = false;
  int status = 0;
  struct rusage usage {};
  while (true) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (signal != 0 && !signalled && t >= signal_after) {
      kill(pid, signal);
      signalled = true;
    }
    if (t > seconds) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.exited = WIFEXITED(status);
  r.code = r.exited ? WEXITSTATUS(status) : -WTERMSIG(status);
  r.peak_kb = usage.ru_maxrss;
  r.err = read_file(err_file);
  return r;
}

int lines_of(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string file_hash(const fs::path& p) {
  return run_command("sha256sum < '" + p.string() + "'").out;
}

// Temporaries our writers leave when something goes wrong: ".NAME.tmpPID".
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 1 && name[0] == '.' && name.find(".tmp") != std::string::npos) found.push_back(name);
  }
  return found;
}

fs::path make_corpus(const std::string& name) {
  const fs::path dir = scratch_dir(name);
  const std::string script = std::string(FLOWFOLD_SOURCE_DIR) + "/tests/data/hostile/make_hostile.py";
  const auto made = run_command("python3 '" + script + "' '" + dir.string() + "'");
  REQUIRE_MESSAGE(made.code == 0, made.out);
  return dir;
}

// Under AddressSanitizer the binary reserves terabytes of shadow address space and runs several times
// slower: no address-space limit (so no peak check, and no case that relies on the limit), longer time limits.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

const char* kCube = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

}  // namespace

TEST_CASE("hostile corpus: every case ends by its exit code, one line naming the file, within memory and time") {
  const fs::path dir = make_corpus("hostile");
  std::ifstream list(dir / "cases.json");
  std::string line;
  int cases = 0;
  while (std::getline(list, line)) {
    const Json c = Json::parse(line);
    std::vector<std::string> args;
    std::vector<std::string> paths;  // the files the one error line may name
    for (const Json& a : c["args"]) {
      args.push_back(replace_all(a.get<std::string>(), "{dir}", dir.string()));
      if (args.back().find('/') != std::string::npos) paths.push_back(args.back());
    }
    const long mb = c["mb"].get<long>();
    if (kSanitized && c.value("needs_limit", false)) continue;
    const Run r = run_limited(args, kSanitized ? 0 : mb, c["seconds"].get<double>() * (kSanitized ? 6 : 1),
                              dir / "stderr.txt");
    const std::string name = c["name"].get<std::string>();
    INFO(name << ": exit " << r.code << ", peak " << r.peak_kb / 1024 << " MiB, stderr: " << r.err);
    CHECK_FALSE(r.timed_out);
    CHECK(r.exited);
    CHECK(r.code == c["exit"].get<int>());
    if (!kSanitized) CHECK(r.peak_kb < mb * 1024);
    if (c["exit"].get<int>() != 0) {
      CHECK(lines_of(r.err) == 1);
      CHECK(r.err.rfind("flowfold: ", 0) == 0);
      bool names_a_file = false;
      for (const std::string& p : paths) names_a_file = names_a_file || r.err.find(p) != std::string::npos;
      if (c.value("names_file", true)) CHECK(names_a_file);
      CHECK(r.err.find(c["mentions"].get<std::string>()) != std::string::npos);
    }
    CHECK(r.err.size() < 400);  // never a value echoed whole
    ++cases;
  }
  CHECK(cases >= (kSanitized ? 29 : 30));
  CHECK(temporaries_in(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("outputs never replace the input or each other; refused before any work, the input keeps its bytes") {
  const fs::path dir = scratch_dir("hostile-outputs");
  const fs::path in = dir / "in.obj";
  std::ofstream(in) << kCube;
  const std::string hash = file_hash(in);
  fs::create_hard_link(in, dir / "hard.obj");
  fs::create_symlink(in, dir / "soft.obj");
  const std::string d = dir.string();
  struct Case {
    std::vector<std::string> args;
    int exit;
  };
  const std::vector<Case> cases = {
      {{d + "/in.obj", "--net-json", d + "/in.obj"}, 2},
      {{d + "/in.obj", "--approx-mesh", d + "/in.obj"}, 2},
      {{d + "/in.obj", "--net-json", d + "/./in.obj"}, 2},
      {{d + "/in.obj", "--net-json", d + "/hard.obj"}, 2},
      {{d + "/in.obj", "--approx-mesh", d + "/soft.obj"}, 2},
      {{"decimate", d + "/in.obj", "--faces", "8", "-o", d + "/in.obj"}, 2},
      {{"transform", d + "/in.obj", "--out", d + "/in.obj"}, 2},
      {{d + "/in.obj", "-o", d + "/x.pdf", "--net-json", d + "/x.pdf"}, 2},
      {{d + "/in.obj", "--net-json", d + "/n.json", "--approx-mesh", d + "/./n.json"}, 2},
  };
  for (const Case& c : cases) {
    std::string shown;
    for (const auto& a : c.args) shown += a + " ";
    const Run r = run_limited(c.args, 0, 60, dir / "stderr.txt");
    INFO(shown << "-> exit " << r.code << ": " << r.err);
    CHECK(r.code == c.exit);
    CHECK(lines_of(r.err) == 1);
    CHECK(file_hash(in) == hash);
    CHECK_FALSE(fs::exists(dir / "x.pdf"));
    CHECK_FALSE(fs::exists(dir / "n.json"));
  }
  CHECK(fs::is_symlink(dir / "soft.obj"));
  CHECK(temporaries_in(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("a read-only file, a symlink or a device at the output path is refused and left as it was (exit 6)") {
  const fs::path dir = scratch_dir("hostile-targets");
  const std::string d = dir.string();
  std::ofstream(dir / "in.obj") << kCube;
  std::ofstream(dir / "ro.json") << "keep me";
  fs::permissions(dir / "ro.json", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  std::ofstream(dir / "target.json") << "link target";
  fs::create_symlink(dir / "target.json", dir / "link.json");
  for (const std::string& out : {d + "/ro.json", d + "/link.json", std::string("/dev/null")}) {
    const Run r = run_limited({d + "/in.obj", "--net-json", out}, 0, 60, dir / "stderr.txt");
    INFO(out << " -> " << r.code << ": " << r.err);
    CHECK(r.code == 6);
    CHECK(lines_of(r.err) == 1);
    CHECK(r.err.find(out) != std::string::npos);
  }
  CHECK(read_file(dir / "ro.json") == "keep me");
  CHECK((fs::status(dir / "ro.json").permissions() & fs::perms::owner_write) == fs::perms::none);
  CHECK(fs::is_symlink(dir / "link.json"));
  CHECK(read_file(dir / "target.json") == "link target");
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(temporaries_in(dir).empty());
  fs::permissions(dir / "ro.json", fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST_CASE("stale pages of an earlier run are removed only when they are ours; a user's file stays") {
  const fs::path dir = scratch_dir("hostile-stale");
  const std::string d = dir.string();
  std::ofstream(dir / "in.obj") << kCube;
  // A first run "left" five pages; the second (one page) must remove s-1..s-5 but not s-7 (not contiguous)
  // nor a file of the user's that only has our naming.
  for (int k = 1; k <= 5; ++k) std::ofstream(dir / ("s-" + std::to_string(k) + ".svg")) << "<?xml version=\"1.0\"?><svg/>";
  std::ofstream(dir / "s-3.svg") << "my notes, not an SVG";
  std::ofstream(dir / "s-7.svg") << "<?xml version=\"1.0\"?><svg/>";
  // One page: the sheet alone, without the assembly guide's page.
  const Run r = run_limited({d + "/in.obj", "-o", d + "/s.svg", "--guide", "none"}, 0, 120, dir / "stderr.txt");
  REQUIRE_MESSAGE(r.code == 0, r.err);
  CHECK(fs::exists(dir / "s.svg"));
  CHECK_FALSE(fs::exists(dir / "s-1.svg"));
  CHECK_FALSE(fs::exists(dir / "s-2.svg"));
  CHECK(read_file(dir / "s-3.svg") == "my notes, not an SVG");
  CHECK_FALSE(fs::exists(dir / "s-4.svg"));
  CHECK_FALSE(fs::exists(dir / "s-5.svg"));
  CHECK(fs::exists(dir / "s-7.svg"));
  fs::remove_all(dir);
}

TEST_CASE("a run killed by SIGINT or SIGTERM while it writes leaves no temporary and no partial page set") {
  const fs::path dir = scratch_dir("hostile-signals");
  const std::string d = dir.string();
  // Many separate tetrahedra at a large scale: quick to unfold, hundreds of SVG pages to write.
  {
    std::ofstream obj(dir / "tets.obj");
    for (int i = 0; i < 600; ++i) {
      const double x = (i % 30) * 3.0, y = (i / 30) * 3.0;
      obj << "v " << x << " " << y << " 0\nv " << x + 1 << " " << y << " 0\nv " << x << " " << y + 1 << " 0\nv " << x
          << " " << y << " 1\n";
      const int b = 4 * i;
      obj << "f " << b + 1 << " " << b + 3 << " " << b + 2 << "\nf " << b + 1 << " " << b + 2 << " " << b + 4 << "\nf "
          << b + 2 << " " << b + 3 << " " << b + 4 << "\nf " << b + 3 << " " << b + 1 << " " << b + 4 << "\n";
    }
  }
  const std::vector<std::string> args = {d + "/tets.obj", "--quiet", "--scale", "40", "-o", d + "/out/p.svg",
                                         "--net-json", d + "/out/net.json"};
  fs::create_directories(dir / "out");
  // How long a whole run takes, then signals at fractions of it (during unfolding, layout and writing).
  const auto t0 = std::chrono::steady_clock::now();
  const Run full = run_limited(args, 0, 300, dir / "stderr.txt");
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE_MESSAGE(full.code == 0, full.err);
  int pages = 0;
  for (const auto& e : fs::directory_iterator(dir / "out")) pages += e.path().extension() == ".svg";
  REQUIRE(pages > 20);
  int interrupted = 0, while_writing = 0;  // runs the signal ended; of them, after the first temporary existed
  for (int sig : {SIGINT, SIGTERM})
    for (double fraction : {0.1, 0.5, 0.8, 0.9, 0.95}) {
      fs::remove_all(dir / "out");
      fs::create_directories(dir / "out");
      const Run r = run_limited(args, 0, 300, dir / "stderr.txt", sig, fraction * total);
      int now = 0;
      for (const auto& e : fs::directory_iterator(dir / "out")) now += e.path().extension() == ".svg";
      INFO("signal " << sig << " at " << fraction << " of " << total << " s: exit " << r.code << ", " << now
                     << " pages of " << pages);
      CHECK(temporaries_in(dir).empty());
      CHECK((now == 0 || now == pages));
      interrupted += r.code == -sig;
      while_writing += r.code == -sig && fs::exists(dir / "out" / "net.json");  // written before the pages
    }
  MESSAGE("interrupted " << interrupted << " of 10 runs, " << while_writing << " of them while writing pages");
  // Timing on a loaded machine varies; most runs must still have been cut off, some while writing.
  CHECK(interrupted >= 4);
  CHECK(while_writing >= 1);
  fs::remove_all(dir);
}

TEST_CASE("a write that fails part-way (a full disk) leaves the earlier page set whole and no temporary") {
  const fs::path dir = scratch_dir("hostile-full-disk");
  const std::string d = dir.string();
  {
    std::ofstream obj(dir / "tets.obj");
    for (int i = 0; i < 200; ++i) {
      const double x = (i % 20) * 3.0, y = (i / 20) * 3.0;
      obj << "v " << x << " " << y << " 0\nv " << x + 1 << " " << y << " 0\nv " << x << " " << y + 1 << " 0\nv " << x
          << " " << y << " 1\n";
      const int b = 4 * i;
      obj << "f " << b + 1 << " " << b + 3 << " " << b + 2 << "\nf " << b + 1 << " " << b + 2 << " " << b + 4 << "\nf "
          << b + 2 << " " << b + 3 << " " << b + 4 << "\nf " << b + 3 << " " << b + 1 << " " << b + 4 << "\n";
    }
  }
  const std::vector<std::string> args = {d + "/tets.obj", "--quiet", "--scale", "40", "-o", d + "/p.svg"};
  const Run first = run_limited(args, 0, 300, dir / "stderr.txt");
  REQUIRE_MESSAGE(first.code == 0, first.err);
  std::vector<std::pair<std::string, std::string>> before;  // the first run's pages and their hashes
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".svg") before.emplace_back(e.path().filename().string(), file_hash(e.path()));
  REQUIRE(before.size() > 5);
  // The same run again, each file limited to a size the largest page passes: some page write fails.
  uintmax_t largest = 0;
  for (const auto& [name, hash] : before) largest = std::max(largest, fs::file_size(dir / name));
  const Run failed = run_limited({d + "/tets.obj", "--quiet", "--scale", "41", "-o", d + "/p.svg"}, 0, 300,
                                 dir / "stderr.txt", 0, 0, static_cast<long>(largest / 1024 / 2));
  INFO("exit " << failed.code << ": " << failed.err);
  CHECK(failed.code == 6);
  CHECK(lines_of(failed.err) == 1);
  CHECK(temporaries_in(dir).empty());
  for (const auto& [name, hash] : before) CHECK(file_hash(dir / name) == hash);
  fs::remove_all(dir);
}
