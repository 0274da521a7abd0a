// build_report.h — what a construction reports, whichever backend ran it (build --json).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "atlas.h"
#include "grid.h"
#include "mesh/mesh.h"

namespace bl {

struct EditsPerBrick {
  uint32_t min = 0, max = 0;
  double mean = 0;
  uint64_t total = 0;  // sum over leaf bricks
};

// One copy from the GPU to the CPU after the last pass: bytes delivered and host wall time
// (recording, the copy, the wait and unpacking into the CPU layout).
struct Readback {
  uint64_t bytes = 0;
  double ms = 0;
  double gbPerSecond() const { return ms > 0 ? double(bytes) / (ms * 1e6) : 0; }  // 1 GB = 1e9 B
};

struct BuildReport {
  std::string backend;                        // "cpu", "vulkan"
  std::string device;                         // device name ("cpu: N threads")
  std::vector<uint64_t> bricksPerLevel;       // index = level (0 = the single top brick)
  std::vector<uint64_t> listEntriesPerLevel;  // edit indices stored per level
  std::vector<std::pair<std::string, double>> timingsMs;      // per pass, summed over levels
  std::vector<std::pair<std::string, uint64_t>> memoryBytes;  // per resource
  EditsPerBrick editsPerBrick;
  // GPU builds read back the leaf bricks (coordinates and edit lists: the report and the
  // atlas's coordinates need them), and with AtlasReadback::Samples the atlas in the same
  // submission. The CPU reference reads nothing back: both absent.
  // Without the samples: bytes = the leaf bricks (32 a brick).
  std::optional<Readback> leafReadback;
  // With the samples: bytes = BrickAtlas::samples; ms includes the leaf bricks.
  std::optional<Readback> atlasReadback;
  // GPU builds: bytes of each resource actually holding data after the build (pools are
  // allocated with headroom: memoryBytes), same keys as memoryBytes.
  std::vector<std::pair<std::string, uint64_t>> memoryUsedBytes;
  // LOD (BuildOptions::lod; absent without): the coarse bricks (level leafLevel - 1,
  // BrickAtlas::coarser[0]) and the bytes their samples and colours take, which is what LOD
  // adds to the atlas and the colours (512 samples x (1 or 2 bytes + 4 with colour) a brick).
  std::optional<uint64_t> coarseBricks;
  std::optional<uint64_t> coarseMemoryBytes;
  void addTiming(const std::string& pass, double ms);
};

// Adds `ms` to `pass`'s entry of `timings` (a new entry, in first-seen order, if none).
void addTiming(std::vector<std::pair<std::string, double>>& timings, const std::string& pass,
               double ms);

struct BuildOutput {
  Grid grid;
  BrickAtlas atlas;
  BuildReport report;
  mesh::MeshSoup mesh;  // with BuildOptions::mesh: every leaf brick's vertices and triangles
};

// Called after each level with (level, leafLevel, bricks at that level).
using ProgressFn = std::function<void(uint32_t, uint32_t, uint64_t)>;

}  // namespace bl
