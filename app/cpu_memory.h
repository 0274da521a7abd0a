// cpu_memory.h — before a CPU reference build: its estimated memory (core/build_memory.h)
// against what the machine has (core/system_memory.h) and `--max-memory N`.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "app/cli.h"
#include "core/grid.h"
#include "core/scene.h"

namespace bl::app {

// Declares `--max-memory N`: bytes, > 0; nullopt when absent.
const std::optional<uint64_t>& maxMemoryOption(CommandLine& cl);

// Ok if a CPU build of `scene` with `options` fits. Else "<scenePath>: <refusal>" (one line:
// the estimate, the limit and its source, budgets that would fit), of kind Input when
// --max-memory is the limit that binds, Machine when the machine's is. `writesFile`: the
// command then encodes the atlas as a .brk next to it (build --out).
Status checkOverMemory(const std::string& scenePath, const Scene& scene,
                       const BuildOptions& options, bool writesFile,
                       std::optional<uint64_t> maxMemory);

// 0 if it fits; else prints checkOverMemory's line and returns kExitInput (2) or
// kExitMachine (3) as its kind says.
int refuseOverMemory(const std::string& scenePath, const Scene& scene, const BuildOptions& options,
                     bool writesFile, std::optional<uint64_t> maxMemory);

}  // namespace bl::app
