// system_memory.h — how much more memory this process can take, and what limits it: the
// figure a CPU build's estimate (core/build_memory.h) is compared with before it allocates.
#pragma once
#include <cstdint>
#include <string>

namespace bl {

struct MemoryLimit {
  uint64_t bytes = UINT64_MAX;  // UINT64_MAX: no limit found
  // What sets it, for the user: "available memory (MemAvailable + SwapFree, /proc/meminfo)",
  // "address-space limit (ulimit -v) 4.10 GB less 0.09 GB in use", "cgroup memory limit ...".
  std::string source;
};

// The smallest of: available physical memory plus free swap; the address-space and data
// limits (RLIMIT_AS, RLIMIT_DATA) less what the process already maps; the cgroup's memory limit
// less its usage. Windows: the smaller of the free commit charge and free virtual space.
MemoryLimit availableMemory();

// "1.23 GB (1234567890 bytes)", "3.20 MB (3200000 bytes)" (decimal units), "1812 bytes";
// without `exact`, "1.23 GB".
std::string bytesText(uint64_t bytes, bool exact = true);

}  // namespace bl
