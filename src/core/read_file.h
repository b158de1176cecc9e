#pragma once
// Reading a whole input file with its size checked first: a device (/dev/zero), a FIFO or a directory is
// refused instead of read forever, and nothing larger than the caller's ceiling is allocated.
#include <cstdint>
#include <string>

namespace flowfold {

struct FileRead {
  std::string bytes;
  std::string error;  ///< empty on success, else the reason ("no such file", "is a directory", ...)
  bool too_large = false;  ///< the error is the size ceiling (the caller may say how to raise it)
};

/// The bytes of the regular file `path` (symbolic links followed) when it holds at most `max_bytes`.
FileRead read_regular_file(const std::string& path, uintmax_t max_bytes);

}  // namespace flowfold
