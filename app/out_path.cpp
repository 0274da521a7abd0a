#include "app/out_path.h"

#include <cctype>
#include <cstdio>
#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#endif

namespace bl::app {

namespace {
bool endsWithNoCase(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i)
    if (std::tolower((unsigned char)s[s.size() - tail.size() + i]) !=
        std::tolower((unsigned char)tail[i]))
      return false;
  return true;
}
}  // namespace

std::string outPathError(const std::string& flag, const std::string& path,
                         const std::vector<std::string>& extensions) {
  if (path == "/dev/null" || path == "NUL") return "";  // discarded: any format will do
  for (const std::string& e : extensions)
    if (endsWithNoCase(path, e)) return "";
  std::string list;
  for (size_t i = 0; i < extensions.size(); ++i)
    list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  return flag + ": " + path + ": only " + list + " is written";
}

Status writeStdout(const std::string& bytes) {
#ifdef _WIN32
  _setmode(_fileno(stdout), _O_BINARY);  // no CR before each LF byte of the atlas
#endif
  if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() || std::fflush(stdout))
    return Error{"stdout: cannot write the atlas"};
  return Ok{};
}

}  // namespace bl::app
