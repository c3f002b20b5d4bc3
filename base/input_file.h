// Input files are regular files: a FIFO, a device or a directory given where a file is read
// would block the command (a FIFO waits for a writer) or fail late with an unclear message, so
// it is refused at once, before the file is opened.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "base/input_error.h"

namespace biped {

/// What `path` is when it is not a regular file ("a directory", "a FIFO (named pipe)", ...);
/// empty for a regular file (or a link to one). `exists` is false when nothing is there.
inline std::string non_regular_kind(const std::string& path, bool* exists = nullptr) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (exists) *exists = false;
    return "";
  }
  if (exists) *exists = true;
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

/// Throws InputError "PATH: cannot open WHAT: no such file" / "...: it is a FIFO (named pipe),
/// expected a regular file" before anything opens the file.
inline void require_regular_input_file(const std::string& path, const std::string& what) {
  bool exists = false;
  const std::string kind = non_regular_kind(path, &exists);
  if (!exists) {
    const int e = errno;
    throw InputError(path + ": cannot open " + what + ": " + std::strerror(e));
  }
  if (!kind.empty()) {
    throw InputError(path + ": cannot open " + what + ": it is " + kind + ", expected a regular file");
  }
}

/// Throws InputError when `path` exists and is not a regular file (an output file would be
/// written into a FIFO or a device, or replace a directory).
inline void require_regular_output_file(const std::string& path, const std::string& what) {
  const std::string kind = non_regular_kind(path);
  if (!kind.empty()) {
    throw InputError(path + ": cannot write " + what + ": it is " + kind + ", expected a regular file");
  }
}

}  // namespace biped
