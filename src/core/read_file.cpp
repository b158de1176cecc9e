#include "core/read_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace flowfold {

namespace {

std::string size_text(uintmax_t bytes) {
  if (bytes >= (uintmax_t{1} << 30) && bytes % (uintmax_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (uintmax_t{1} << 20) && bytes % (uintmax_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

}  // namespace

FileRead read_regular_file(const std::string& path, uintmax_t max_bytes) {
  FileRead r;
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    r.error = errno == ENOENT ? std::string("no such file") : std::string("cannot open: ") + std::strerror(errno);
    return r;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    r.error = std::string("cannot read: ") + std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    r.error = "is a directory, not a file";
  } else if (!S_ISREG(st.st_mode)) {
    r.error = "is not a regular file (a device, FIFO or socket)";
  } else if (static_cast<uintmax_t>(st.st_size) > max_bytes) {
    r.too_large = true;
    r.error = "file of " + std::to_string(st.st_size) + " bytes is larger than the " + size_text(max_bytes) +
              " flowfold reads";
  } else {
    r.bytes.resize(static_cast<size_t>(st.st_size));
    size_t done = 0;
    while (done < r.bytes.size()) {
      const ssize_t n = ::read(fd, r.bytes.data() + done, r.bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        r.error = std::string("read error: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;  // the file shrank while we read it
      done += static_cast<size_t>(n);
    }
    if (r.error.empty() && done != r.bytes.size()) r.error = "read error: the file changed while being read";
    if (!r.error.empty()) r.bytes.clear();
  }
  ::close(fd);
  return r;
}

}  // namespace flowfold
