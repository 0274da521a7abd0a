// cpu_backend.cpp — the CPU reference as a ConstructionBackend.
#include "../backend.h"
#include "reference.h"

namespace bl {

namespace {
class CpuBackend final : public ConstructionBackend {
 public:
  std::string name() const override { return "cpu"; }
  Result<BuildOutput> build(const Scene& scene, const BuildOptions& options,
                            const ProgressFn& progress) override {
    return reference::construct(scene, options, progress);
  }
};
}  // namespace

std::unique_ptr<ConstructionBackend> makeCpuBackend() { return std::make_unique<CpuBackend>(); }

}  // namespace bl
