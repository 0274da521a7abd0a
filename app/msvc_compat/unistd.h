// unistd.h for MSVC only (app/CMakeLists.txt puts this folder on the include path with MSVC):
// the CLI's commands use isatty(2) to decide whether to draw progress on stderr. MinGW and
// POSIX systems have the real header; the UCRT spells the function _isatty (<io.h>).
#pragma once
#include <io.h>
inline int isatty(int fd) {
  return _isatty(fd);
}
