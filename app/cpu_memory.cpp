#include "cpu_memory.h"

#include <cstdio>

#include "app/commands.h"
#include "core/build_memory.h"

namespace bl::app {

const std::optional<uint64_t>& maxMemoryOption(CommandLine& cl) {
  const auto& m = cl.count("--max-memory", "N",
                           "CPU backend: the most memory (bytes) the build may take (default:\n"
                           "what the machine has free, and ulimit / cgroup limits); a build\n"
                           "whose estimate (budgets, atlas) is larger is refused before it\n"
                           "starts with one line naming both figures and budgets that fit\n"
                           "(exit 2; exit 3 when the machine's own memory is what it exceeds)");
  cl.afterParse([&cl, &m] {
    if (m && *m == 0) cl.setError("--max-memory must be > 0 bytes");
  });
  return m;
}

Status checkOverMemory(const std::string& scenePath, const Scene& scene,
                       const BuildOptions& options, bool writesFile,
                       std::optional<uint64_t> maxMemory) {
  MemoryLimit limit = availableMemory();
  const bool userLimit = maxMemory && *maxMemory <= limit.bytes;
  if (userLimit) limit = {*maxMemory, "--max-memory"};
  Status s = checkCpuBuildMemory(scene, options, writesFile, limit);
  if (s) return s;
  return Error{scenePath + ": " + (userLimit ? "--max-memory: " : "") + s.error(),
               userLimit ? ErrorKind::Input : ErrorKind::Machine};
}

int refuseOverMemory(const std::string& scenePath, const Scene& scene, const BuildOptions& options,
                     bool writesFile, std::optional<uint64_t> maxMemory) {
  Status s = checkOverMemory(scenePath, scene, options, writesFile, maxMemory);
  if (s) return 0;
  std::fprintf(stderr, "%s\n", s.error().c_str());
  return exitCodeOf(s.failure());
}

}  // namespace bl::app
