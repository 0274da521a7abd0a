// build_report.h — what a construction reports, whichever backend ran it (build --json).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "atlas.h"
#include "grid.h"

namespace bl {

struct EditsPerBrick {
  uint32_t min = 0, max = 0;
  double mean = 0;
  uint64_t total = 0;  // sum over leaf bricks
};

struct BuildReport {
  std::string backend;                        // "cpu", "vulkan"
  std::string device;                         // device name ("cpu: N threads")
  std::vector<uint64_t> bricksPerLevel;       // index = level (0 = the single top brick)
  std::vector<uint64_t> listEntriesPerLevel;  // edit indices stored per level
  std::vector<std::pair<std::string, double>> timingsMs;      // per pass, summed over levels
  std::vector<std::pair<std::string, uint64_t>> memoryBytes;  // per resource
  EditsPerBrick editsPerBrick;
  void addTiming(const std::string& pass, double ms);
};

// Adds `ms` to `pass`'s entry of `timings` (a new entry, in first-seen order, if none).
void addTiming(std::vector<std::pair<std::string, double>>& timings, const std::string& pass,
               double ms);

struct BuildOutput {
  Grid grid;
  BrickAtlas atlas;
  BuildReport report;
};

// Called after each level with (level, leafLevel, bricks at that level).
using ProgressFn = std::function<void(uint32_t, uint32_t, uint64_t)>;

}  // namespace bl
