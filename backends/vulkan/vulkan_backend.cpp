// vulkan_backend.cpp — the ConstructionBackend over Vulkan: grid and pass list from core,
// replayed by construction.cpp; pools grow and the build is repeated when the GPU reports an
// overflow, up to the budgets (core/passes/capacity.h).
#include "vulkan_backend.h"

#include <algorithm>
#include <chrono>

#include "construction.h"
#include "core/grid.h"
#include "core/passes/capacity.h"
#include "core/passes/gpu_report.h"

namespace bl::vk {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

class VulkanBackendImpl final : public VulkanBackend {
 public:
  std::string name() const override { return "vulkan"; }
  const Device& device() const override { return *m_device; }
  const GpuBuild* lastBuild() const override { return m_last.get(); }

  Status init(const VulkanOptions& options) {
    auto d = Device::create(options);
    if (!d) return d.failure();
    m_device = std::move(*d);
    auto p = PassPipelines::create(*m_device);
    if (!p) return p.failure();
    m_pipelines = std::move(*p);
    auto c = CommandContext::create(*m_device);
    if (!c) return c.failure();
    m_commands = std::move(*c);
    m_construction = std::make_unique<Construction>(*m_device, *m_pipelines, *m_commands);
    m_memoryLimit = options.memoryLimitBytes;
    return Ok{};
  }

  Result<BuildOutput> build(const Scene& scene, const BuildOptions& options,
                            const ProgressFn& progress) override {
    return buildWithReadback(scene, options, progress, AtlasReadback::Samples);
  }

  Result<BuildOutput> buildWithReadback(const Scene& scene, const BuildOptions& options,
                                        const ProgressFn& progress,
                                        AtlasReadback readback) override {
    auto gridResult = makeGrid(scene, options);
    if (!gridResult) return gridResult.failure();
    BuildOutput out;
    out.grid = *gridResult;
    const Grid& grid = out.grid;
    if (grid.quantBits != 8 && grid.quantBits != 16)
      return Error{"quantization must be 8 or 16 bits"};

    auto t0 = Clock::now();
    const std::vector<glsl::Edit> edits = gpuEdits(scene, grid);
    const double convertMs = msSince(t0);

    m_last.reset();  // free the previous build before asking what is free
    const MemoryBudget memory = m_device->memoryBudget();
    passes::PlanLimits limits;
    limits.maxAtlasSlotsPerAxis = m_device->limits().maxImageDimension3D / BL_BRICK_SAMPLES;
    limits.maxBufferBytes = m_device->limits().maxStorageBufferRange;
    limits.memoryBytes = memory.available();
    limits.memorySource = m_device->info().name + ", " + memory.describe();
    if (m_memoryLimit && (limits.memoryBytes == 0 || m_memoryLimit < limits.memoryBytes)) {
      limits.memoryBytes = m_memoryLimit;
      limits.memorySource = "--gpu-memory; " + limits.memorySource;
    }
    auto ran = passes::runGrowing<RunResult>(
        grid, options, edits, limits,
        [&](const passes::ConstructionPlan& plan) { return m_construction->run(plan, readback); });
    if (!ran) return ran.failure();
    RunResult run = std::move(*ran);
    const GpuBuild& b = *run.build;

    BuildReport& report = out.report;
    report.backend = "vulkan";
    report.device = m_device->info().name + " (" + m_device->info().type + ")";
    report.addTiming("upload_edits", convertMs);
    for (const auto& [pass, ms] : run.timingsMs) report.addTiming(pass, ms);
    passes::reportCounters(report, grid, options, uint32_t(edits.size()), b.counters, b.plan);

    BrickAtlas& atlas = out.atlas;
    passes::setAtlasHeader(atlas, grid);
    std::vector<glsl::Brick> leaves;
    const bool samples = readback == AtlasReadback::Samples;
    t0 = Clock::now();
    if (auto s = m_construction->readBack(b, samples, leaves, atlas); !s) return s.failure();
    auto read = [&](passes::ResourceId id, uint64_t offset, uint64_t bytes) {
      return m_construction->readBuffer(b, id, offset, bytes);
    };
    if (samples) {
      if (auto s = passes::readColors(b.plan, b.leafBrickCount, atlas, read); !s)
        return s.failure();
    }
    if (auto s = passes::readMesh(b.plan, b.counters, b.leafBrickCount, out.mesh, read); !s)
      return s.failure();
    const Readback copied{samples ? atlas.samples.size() + atlas.colors.size() * 4
                                  : leaves.size() * sizeof(glsl::Brick),
                          msSince(t0)};
    (samples ? report.atlasReadback : report.leafReadback) = copied;

    report.editsPerBrick = passes::editsPerBrick(leaves);
    passes::reportProgress(progress, report, grid);
    m_last = std::move(run.build);
    return out;
  }

  Result<std::vector<uint8_t>> readBuildBuffer(passes::ResourceId id, uint64_t offset,
                                               uint64_t bytes) override {
    if (!m_last) return Error{"no build to read from"};
    return m_construction->readBuffer(*m_last, id, offset, bytes);
  }

 private:
  // Destroyed in reverse order: the build's resources before the device.
  std::unique_ptr<Device> m_device;
  std::unique_ptr<PassPipelines> m_pipelines;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<Construction> m_construction;
  std::unique_ptr<GpuBuild> m_last;
  uint64_t m_memoryLimit = 0;  // VulkanOptions::memoryLimitBytes
};

}  // namespace

Result<std::unique_ptr<ConstructionBackend>> makeVulkanBackend(const VulkanOptions& options) {
  auto backend = std::make_unique<VulkanBackendImpl>();
  if (auto s = backend->init(options); !s) return s.failure();
  return std::unique_ptr<ConstructionBackend>(std::move(backend));
}

}  // namespace bl::vk
