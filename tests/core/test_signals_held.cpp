// core/temp_files.h: a signal that arrives while an output set is renamed waits for the renames, so the set is
// all there or not renamed at all; the temporaries still go.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/temp_files.h"

namespace fs = std::filesystem;

TEST_CASE("a SIGTERM raised while an output set commits is delivered after every file is renamed") {
  const fs::path dir = fs::temp_directory_path() / ("flowfold-test-held-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // In the child: a set of 20 pages whose first write raises SIGTERM while the signals are held, as a
    // signal that lands during commit() would be; then a temporary outside the set, which the handler removes.
    flowfold::register_temp_file((dir / "stray.tmp").string());
    std::ofstream(dir / "stray.tmp") << "x";
    flowfold::OutputSet set;
    for (int i = 0; i < 20; ++i) set.add_contents((dir / ("p-" + std::to_string(i) + ".svg")).string(), "<svg/>");
    {
      const flowfold::CleanupSignalsHeld held;
      std::raise(SIGTERM);  // pending until `held` goes
      set.commit();         // takes its own hold: still pending when it returns
      std::ofstream(dir / "after-commit") << "reached";
    }
    ::_exit(0);  // not reached: SIGTERM ends the child when `held` goes
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(fs::exists(dir / "after-commit"));  // the signal waited for the hold
  int pages = 0, temporaries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    pages += e.path().extension() == ".svg";
    temporaries += e.path().filename().string().find(".tmp") != std::string::npos ||
                   e.path().filename().string().find("flowfold-tmp") != std::string::npos;
  }
  CHECK(pages == 20);
  CHECK(temporaries == 0);  // the stray temporary removed by the handler, the pages' renamed
  fs::remove_all(dir);
}
