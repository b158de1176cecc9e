#include "core/temp_files.h"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <pthread.h>
#include <unistd.h>
#include <vector>

namespace flowfold {

namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Heap copies of the paths, read by the handler with only unlink(): async-signal-safe. Never destroyed: a
// signal may arrive while the process exits, after static destructors ran (under ASan that read of a freed
// vector deadlocked the run in LeakSanitizer's exit check).
std::vector<char*>& registry() {
  static std::vector<char*>* paths = new std::vector<char*>();
  return *paths;
}

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

void remove_and_die(int sig) {
  for (char* p : registry())
    if (p != nullptr) ::unlink(p);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_once() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = remove_and_die;
    sigemptyset(&action.sa_mask);
    for (int s : kSignals) sigaddset(&action.sa_mask, s);
    for (int s : kSignals) {
      struct sigaction old {};
      sigaction(s, nullptr, &old);
      // A shell may start us with a signal ignored (nohup, background jobs): keep it ignored.
      if (old.sa_handler != SIG_IGN) sigaction(s, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace

// Also serialises registry changes against the handler: it cannot run in this thread while they are held.
CleanupSignalsHeld::CleanupSignalsHeld() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kSignals) sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, &old_);
}

CleanupSignalsHeld::~CleanupSignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

void register_temp_file(const std::string& path) {
  install_once();
  char* copy = ::strdup(path.c_str());
  if (copy == nullptr) return;
  CleanupSignalsHeld blocked;
  std::lock_guard<std::mutex> lock(registry_mutex());
  for (char*& slot : registry())
    if (slot == nullptr) {
      slot = copy;
      return;
    }
  registry().push_back(copy);
}

void unregister_temp_file(const std::string& path) {
  char* gone = nullptr;
  {
    CleanupSignalsHeld blocked;
    std::lock_guard<std::mutex> lock(registry_mutex());
    for (char*& slot : registry())
      if (slot != nullptr && path == slot) {
        gone = slot;
        slot = nullptr;
        break;
      }
  }
  std::free(gone);
}

int registered_temp_files() {
  CleanupSignalsHeld blocked;
  std::lock_guard<std::mutex> lock(registry_mutex());
  int n = 0;
  for (char* p : registry()) n += p != nullptr;
  return n;
}

}  // namespace flowfold
