// file_watch.cpp — see file_watch.h.
#include "file_watch.h"

#include <sys/stat.h>

namespace bl::app::viewer {

FileWatch::FileWatch(std::string path)
    : m_path(std::move(path)),
      m_last(stamp(m_path)),
      m_nextCheck(std::chrono::steady_clock::now() + kInterval) {}

FileWatch::Stamp FileWatch::stamp(const std::string& path) {
  struct stat st {};
  if (path.empty() || stat(path.c_str(), &st) != 0) return {};
  return {int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec, int64_t(st.st_size)};
}

bool FileWatch::changed() {
  const auto now = std::chrono::steady_clock::now();
  if (now < m_nextCheck) return false;
  m_nextCheck = now + kInterval;
  const Stamp s = stamp(m_path);
  if (s.mtimeNs < 0 || s == m_last) return false;
  m_last = s;
  return true;
}

}  // namespace bl::app::viewer
