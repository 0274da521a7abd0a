// file_watch.h — notices that a file changed on disk by polling its modification time and size
// (at most once per interval; the viewer asks every frame). No inotify: one stat per second is
// cheap and works on every file system.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>

namespace bl::app::viewer {

class FileWatch {
 public:
  explicit FileWatch(std::string path = {});
  const std::string& path() const { return m_path; }
  // True once per change: the file's mtime or size differs from the last look (a missing file
  // is not a change; its reappearance is).
  bool changed();
  static constexpr std::chrono::milliseconds kInterval{1000};

 private:
  struct Stamp {
    bool exists = false;
    int64_t mtimeNs = 0, size = 0;  // mtime in std::filesystem's clock (its epoch is the
                                    // library's: libstdc++'s makes today's times negative)
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::string& path);
  std::string m_path;
  Stamp m_last;
  std::chrono::steady_clock::time_point m_nextCheck;
};

}  // namespace bl::app::viewer
