// file_watch.cpp — see file_watch.h.
#include "file_watch.h"

#include <filesystem>
#include <system_error>

namespace bl::app::viewer {

FileWatch::FileWatch(std::string path)
    : m_path(std::move(path)),
      m_last(stamp(m_path)),
      m_nextCheck(std::chrono::steady_clock::now() + kInterval) {}

FileWatch::Stamp FileWatch::stamp(const std::string& path) {
  // std::filesystem, not stat(): st_mtim is POSIX (the viewer also builds for Windows).
  if (path.empty()) return {};
  std::error_code e1, e2;
  const auto time = std::filesystem::last_write_time(path, e1);
  const auto size = std::filesystem::file_size(path, e2);
  if (e1 || e2) return {};
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
  return {true, int64_t(ns), int64_t(size)};
}

bool FileWatch::changed() {
  const auto now = std::chrono::steady_clock::now();
  if (now < m_nextCheck) return false;
  m_nextCheck = now + kInterval;
  const Stamp s = stamp(m_path);
  if (!s.exists || s == m_last) return false;
  m_last = s;
  return true;
}

}  // namespace bl::app::viewer
