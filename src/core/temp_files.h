#pragma once
// Temporary output files that must not outlive an interrupted run: registered while they exist, unlinked by
// a SIGINT/SIGTERM/SIGHUP handler (which then ends the process as the signal would have) and by the normal
// error paths of their owners (see atomic_file.h).
#include <csignal>
#include <string>

namespace flowfold {

/// While one exists, SIGINT, SIGTERM and SIGHUP wait in this thread (they are delivered when the last one
/// goes): a set of outputs renamed onto their targets under one is either all there or, when the signal came
/// first, not renamed at all (a SIGTERM during the renames of 104 SVG pages left 39 of them).
class CleanupSignalsHeld {
 public:
  CleanupSignalsHeld();
  ~CleanupSignalsHeld();
  CleanupSignalsHeld(const CleanupSignalsHeld&) = delete;
  CleanupSignalsHeld& operator=(const CleanupSignalsHeld&) = delete;

 private:
  sigset_t old_;
};

/// Remembers `path` for removal on a signal (installing the handler on first use). Signals are blocked
/// while the list changes, so the handler never sees it half-updated.
void register_temp_file(const std::string& path);

/// Forgets `path` (renamed onto its target, or removed by its owner).
void unregister_temp_file(const std::string& path);

/// How many temporaries are registered now (for tests).
int registered_temp_files();

}  // namespace flowfold
