#pragma once
// Outputs are never left half-written and never replace what is not ours to replace. Each file is written to
// a temporary beside its target (registered for removal on SIGINT/SIGTERM, temp_files.h), then renamed onto
// it. Before anything is written the target is checked: an existing symbolic link, directory, device or
// other non-regular file is refused, and so is a read-only file (kept as it is); a missing folder or one we
// may not write in is reported with the system's reason. A multi-page output is an OutputSet: every page is
// written first, then all are renamed, so a failure or a signal leaves the earlier set (or nothing) in place.
#include <functional>
#include <string>
#include <vector>

namespace flowfold {

/// Refuses `path` as an output target unless it is absent or a writable regular file (see above).
/// \throw OutputError naming `path` and the reason.
void check_output_target(const std::string& path);

/// Files written together: add() writes each to its temporary, commit() renames them all. Destroyed without
/// commit() (an exception on the way), it removes every temporary and leaves the targets as they were.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Checks `path` (check_output_target), creates its temporary and calls `write(tmp_path)`, which must
  /// write the whole file there. \throw OutputError (or whatever `write` throws); the temporary is removed.
  void add(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);
  /// add() of a file holding `contents`.
  void add_contents(const std::string& path, const std::string& contents);
  /// Renames every temporary onto its target. \throw OutputError when a rename fails (the rest are removed).
  void commit();

 private:
  struct Member {
    std::string path, tmp;
  };
  void discard();
  std::vector<Member> members_;
};

/// Calls `write(tmp_path)` with a temporary path in the target's folder, then renames it onto `path`
/// (a one-file OutputSet). If `write` throws, the temporary is removed and the exception propagates.
/// \throw OutputError when the target is refused or the file cannot be written.
void write_atomically(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);

/// Writes `contents` into `file` (an OutputSet's temporary). \throw OutputError naming `report_as`.
void write_bytes_to(const std::string& file, const std::string& contents, const std::string& report_as);

/// Writes `contents` to `path` atomically. \throw OutputError when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace flowfold
