// system_memory.cpp — see system_memory.h. Linux reads /proc and /sys; Windows asks
// GlobalMemoryStatusEx; other systems report no limit.
#include "system_memory.h"

#include <cstdio>
#include <cstring>

#ifdef _WIN32
#include <windows.h>
#elif defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace bl {

namespace {
void lower(MemoryLimit& m, uint64_t bytes, const std::string& source) {
  if (bytes < m.bytes) m = {bytes, source};
}

#if defined(__linux__)
// One "Key:   N kB" value of /proc/meminfo, in bytes; false if absent.
bool meminfo(const char* key, uint64_t& bytes) {
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (!f) return false;
  char line[256];
  bool found = false;
  const size_t n = std::strlen(key);
  while (!found && std::fgets(line, sizeof line, f)) {
    unsigned long long kb = 0;
    if (!std::strncmp(line, key, n) && line[n] == ':' &&
        std::sscanf(line + n + 1, "%llu", &kb) == 1) {
      bytes = uint64_t(kb) * 1024;
      found = true;
    }
  }
  std::fclose(f);
  return found;
}

// A file holding one number (cgroup limits); false if absent or "max".
bool fileNumber(const char* path, uint64_t& value) {
  std::FILE* f = std::fopen(path, "r");
  if (!f) return false;
  unsigned long long v = 0;
  const bool ok = std::fscanf(f, "%llu", &v) == 1;
  std::fclose(f);
  value = v;
  return ok;
}

// Bytes the process maps now (/proc/self/statm: total, and data + stack).
void mapped(uint64_t& total, uint64_t& data) {
  total = data = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return;
  unsigned long long size = 0, resident = 0, shared = 0, text = 0, lib = 0, dataPages = 0;
  if (std::fscanf(f, "%llu %llu %llu %llu %llu %llu", &size, &resident, &shared, &text, &lib,
                  &dataPages) == 6) {
    const uint64_t page = uint64_t(sysconf(_SC_PAGESIZE));
    total = size * page;
    data = dataPages * page;
  }
  std::fclose(f);
}

uint64_t less(uint64_t limit, uint64_t used) {
  return limit > used ? limit - used : 0;
}

void rlimitHeadroom(MemoryLimit& m, int resource, uint64_t used, const char* what) {
  rlimit rl{};
  if (getrlimit(resource, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return;
  lower(m, less(uint64_t(rl.rlim_cur), used),
        std::string(what) + " " + bytesText(uint64_t(rl.rlim_cur), false) + " less " +
            bytesText(used, false) + " in use");
}
#endif
}  // namespace

std::string bytesText(uint64_t bytes, bool exact) {
  char buf[80];
  if (bytes < 1000000) {
    std::snprintf(buf, sizeof buf, "%llu bytes", (unsigned long long)bytes);
    return buf;
  }
  const bool gb = bytes >= 1000000000;
  const int n =
      std::snprintf(buf, sizeof buf, "%.2f %s", double(bytes) / (gb ? 1e9 : 1e6), gb ? "GB" : "MB");
  if (exact)
    std::snprintf(buf + n, sizeof buf - size_t(n), " (%llu bytes)", (unsigned long long)bytes);
  return buf;
}

MemoryLimit availableMemory() {
  MemoryLimit m;
#if defined(_WIN32)
  MEMORYSTATUSEX s{};
  s.dwLength = sizeof s;
  if (GlobalMemoryStatusEx(&s)) {
    lower(m, s.ullAvailPageFile, "free commit charge (GlobalMemoryStatusEx)");
    lower(m, s.ullAvailVirtual, "free virtual address space (GlobalMemoryStatusEx)");
  }
#elif defined(__linux__)
  uint64_t avail = 0, swap = 0;
  if (meminfo("MemAvailable", avail)) {
    meminfo("SwapFree", swap);
    lower(m, avail + swap, "available memory (MemAvailable + SwapFree, /proc/meminfo)");
  }
  uint64_t total = 0, data = 0;
  mapped(total, data);
  rlimitHeadroom(m, RLIMIT_AS, total, "address-space limit (ulimit -v)");
  rlimitHeadroom(m, RLIMIT_DATA, data, "data-segment limit (ulimit -d)");
  uint64_t limit = 0, usage = 0;
  if (fileNumber("/sys/fs/cgroup/memory.max", limit) &&
      fileNumber("/sys/fs/cgroup/memory.current", usage))
    lower(m, less(limit, usage),
          "cgroup memory.max " + bytesText(limit, false) + " less " + bytesText(usage, false) +
              " in use");
  if (fileNumber("/sys/fs/cgroup/memory/memory.limit_in_bytes", limit) &&
      fileNumber("/sys/fs/cgroup/memory/memory.usage_in_bytes", usage))
    lower(m, less(limit, usage),
          "cgroup memory.limit_in_bytes " + bytesText(limit, false) + " less " +
              bytesText(usage, false) + " in use");
#endif
  return m;
}

}  // namespace bl
