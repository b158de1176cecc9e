#include "core/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "core/temp_files.h"

namespace flowfold {

namespace {

namespace fs = std::filesystem;

std::string folder_of(const std::string& path) {
  const std::string folder = fs::path(path).parent_path().string();
  return folder.empty() ? "." : folder;
}

std::string temp_path_for(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
}

// Creates the temporary (so an unwritable folder is reported with its reason, not as a drawing error later).
void create_temp(const std::string& path, const std::string& tmp) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return;
    }
    if (errno != EEXIST || attempt == 1) {
      const std::string folder = folder_of(path);
      std::error_code ec;
      if (errno == ENOENT && !fs::exists(folder, ec)) throw OutputError(path, "folder " + folder + " does not exist");
      throw OutputError(path, "cannot write in folder " + folder + ": " + std::strerror(errno));
    }
    ::unlink(tmp.c_str());  // left by an earlier run of ours with the same process id, killed by SIGKILL
  }
}

}  // namespace

void check_output_target(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return;  // a missing folder is reported when writing
    throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
  }
  if (S_ISLNK(st.st_mode)) throw OutputError(path, "is a symbolic link; flowfold replaces only regular files");
  if (S_ISDIR(st.st_mode)) throw OutputError(path, "is a directory");
  if (!S_ISREG(st.st_mode))
    throw OutputError(path, "is not a regular file (a device, FIFO or socket); flowfold replaces only regular files");
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
    throw OutputError(path, "is read-only; not replaced (make it writable or choose another name)");
}

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() {
  for (const Member& m : members_) {
    ::unlink(m.tmp.c_str());
    unregister_temp_file(m.tmp);
  }
  members_.clear();
}

void OutputSet::add(const std::string& path, const std::function<void(const std::string&)>& write) {
  check_output_target(path);
  const std::string tmp = temp_path_for(path);
  register_temp_file(tmp);
  try {
    create_temp(path, tmp);
  } catch (...) {
    unregister_temp_file(tmp);
    throw;
  }
  members_.push_back({path, tmp});
  try {
    write(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    unregister_temp_file(tmp);
    members_.pop_back();
    throw;
  }
}

void OutputSet::commit() {
  // The renames take milliseconds; a signal waits for them, so the set is never left half renamed.
  const CleanupSignalsHeld held;
  for (size_t i = 0; i < members_.size(); ++i) {
    const Member m = members_[i];
    if (std::rename(m.tmp.c_str(), m.path.c_str()) != 0) {
      const int err = errno;
      members_.erase(members_.begin(), members_.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      throw OutputError(m.path, std::string("cannot write: ") + std::strerror(err));
    }
    unregister_temp_file(m.tmp);
  }
  members_.clear();
}

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  OutputSet set;
  set.add(path, write);
  set.commit();
}

void write_bytes_to(const std::string& file, const std::string& contents, const std::string& report_as) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw OutputError(report_as, std::string("cannot open for writing: ") + std::strerror(errno));
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw OutputError(report_as, "write failed (disk full?)");
}

void OutputSet::add_contents(const std::string& path, const std::string& contents) {
  add(path, [&](const std::string& tmp) { write_bytes_to(tmp, contents, path); });
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  OutputSet set;
  set.add_contents(path, contents);
  set.commit();
}

}  // namespace flowfold
