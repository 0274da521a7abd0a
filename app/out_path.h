// out_path.h — where a command writes: an output path checked against the extensions the
// command writes (so `render --out x.jpg` is an error, not PNG bytes in a .jpg), and `-`
// (stdout) for a binary output.
#pragma once
#include <string>
#include <vector>

#include "core/result.h"

namespace bl::app {

// "" when `path` ends in one of `extensions` (case-insensitive, e.g. {".png"}); else the
// one-line error "FLAG: x.jpg: only .png is written". The null device (/dev/null, NUL) is fine.
std::string outPathError(const std::string& flag, const std::string& path,
                         const std::vector<std::string>& extensions);

// Writes `bytes` to stdout (binary); the error names "stdout".
Status writeStdout(const std::string& bytes);

}  // namespace bl::app
