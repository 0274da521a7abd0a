// backend.h — what the CLI asks of a construction backend ("cpu", "vulkan", later "d3d12").
// The CPU reference implements it in core/reference; GPU backends in backends/<api>/.
#pragma once
#include <memory>
#include <string>

#include "build_report.h"
#include "result.h"
#include "scene.h"

namespace bl {

class ConstructionBackend {
 public:
  virtual ~ConstructionBackend() = default;
  virtual std::string name() const = 0;  // "cpu", "vulkan"
  // Builds the scene; the atlas is read back to the CPU (for .brk output and diffs).
  virtual Result<BuildOutput> build(const Scene& scene, const BuildOptions& options,
                                    const ProgressFn& progress) = 0;
};

std::unique_ptr<ConstructionBackend> makeCpuBackend();

}  // namespace bl
