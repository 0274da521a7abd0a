// backend.h — what the CLI asks of a construction backend ("cpu", "vulkan", "d3d12").
// The CPU reference implements it in core/reference; GPU backends in backends/<api>/.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "build_report.h"
#include "result.h"
#include "scene.h"

namespace bl {

// What a GPU build copies back to the CPU as BuildOutput::atlas. The report (bricks per level,
// edits per brick, timings, memory) is the same either way: it needs only the counters and the
// leaf bricks, which are always read back (32 bytes a brick, 1/16 of an 8-bit atlas).
enum class AtlasReadback : uint8_t {
  // Header, leaf coordinates and every sample: what a .brk file stores (build, compare, tests).
  Samples,
  // Header and leaf coordinates only: BrickAtlas::samples stays empty and the samples stay on
  // the GPU, where the render step reads them (bench, render --backend vulkan, the viewer).
  Bricks,
};

class ConstructionBackend {
 public:
  virtual ~ConstructionBackend() = default;
  virtual std::string name() const = 0;  // "cpu", "vulkan", "d3d12"
  // Builds the scene; the whole atlas is read back to the CPU (for .brk output and diffs).
  virtual Result<BuildOutput> build(const Scene& scene, const BuildOptions& options,
                                    const ProgressFn& progress) = 0;
  // Builds the scene and reads back what `readback` asks for. GPU backends override it; the
  // CPU reference (whose samples are in memory anyway) keeps this default: build().
  virtual Result<BuildOutput> buildWithReadback(const Scene& scene, const BuildOptions& options,
                                                const ProgressFn& progress,
                                                AtlasReadback readback) {
    (void)readback;
    return build(scene, options, progress);
  }
};

std::unique_ptr<ConstructionBackend> makeCpuBackend();

}  // namespace bl
