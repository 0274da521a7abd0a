// d3d12_backend.cpp — the ConstructionBackend over D3D12: grid and pass list from core,
// replayed by construction.cpp; pools grow and the build is repeated when the GPU reports an
// overflow, up to the budgets (core/passes/capacity.h) — the same loop as vulkan_backend.cpp.
#include "d3d12_backend.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "construction.h"
#include "core/grid.h"
#include "core/passes/capacity.h"
#include "core/passes/gpu_report.h"
#include "debug.h"
#include "render.h"

namespace bl::d3d12 {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

class D3d12BackendImpl final : public D3d12Backend {
 public:
  std::string name() const override { return "d3d12"; }
  const Device& device() const override { return *m_device; }
  const Dxc& dxc() const override { return *m_dxc; }
  GpuBuild* lastBuild() override { return m_last.get(); }
  std::string deviceName() const override { return m_device->info().name; }

  Result<RenderOutput> renderLastBuild(const BrickAtlas& atlas, const render::RenderOptions& ro,
                                       const RenderTarget* target) override {
    if (!m_last) return Error{"internal: the D3D12 backend kept no build to render"};
    const render::RenderStepInput in = render::renderStepInput(
        atlas, ro, m_last->plan, m_last->atlas.extent(), m_last->leafBrickCount);
    auto step = render::planRenderStep(in);
    if (!step) return step.failure();
    if (!m_renderer) {
      auto r = RayQueryRenderer::create(*m_device, *m_dxc);
      if (!r) return r.failure();
      m_renderer = std::move(*r);
    }
    auto img = m_renderer->render(*m_last, *step, target ? *target : RenderTarget{});
    if (!img) return img.failure();
    RenderOutput out;
    out.width = img->width;
    out.height = img->height;
    out.rgba = std::move(img->rgba);
    out.hitPixels = img->hitPixels;
    out.rays = img->rays;
    out.asBuildMs = img->asBuildMs;
    out.traceMs = img->traceMs;
    out.blasBytes = img->accelSizes.blasBytes;
    out.tlasBytes = img->accelSizes.tlasBytes;
    out.scratchBytes = img->accelSizes.scratchBytes;
    return out;
  }

  Status init(const D3d12Options& options) {
    auto d = Device::create({.adapter = {.index = options.deviceIndex, .warp = options.warp},
                             .validation = options.validation});
    if (!d) return d.failure();
    m_device = std::move(*d);
    auto x = Dxc::load();
    if (!x) return x.failure();
    m_dxc = std::move(*x);
    auto p = PassPipelines::create(*m_device, *m_dxc);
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

    // D3D12 limits: 2048 texels per 3D-texture axis, and a buffer view addresses at most
    // 2^27 elements (D3D12_REQ_BUFFER_RESOURCE_TEXEL_COUNT_2_TO_EXP), here 32-bit words of a
    // raw view: 512 MiB per pool buffer.
    passes::PlanLimits limits;
    limits.maxAtlasSlotsPerAxis = D3D12_REQ_TEXTURE3D_U_V_OR_W_DIMENSION / BL_BRICK_SAMPLES;
    limits.maxBufferBytes = (uint64_t(1) << D3D12_REQ_BUFFER_RESOURCE_TEXEL_COUNT_2_TO_EXP) * 4;
    // The pools grow up to the adapter's dedicated video memory (its size, not what is free;
    // 0 for WARP: no limit but the allocations').
    m_last.reset();  // free the previous build first
    limits.memoryBytes = m_device->info().dedicatedVideoMemory;
    char source[160];
    std::snprintf(source, sizeof source, "%s, dedicated video memory %.2f GB",
                  m_device->info().name.c_str(), double(limits.memoryBytes) / 1e9);
    limits.memorySource = source;
    if (m_memoryLimit && (limits.memoryBytes == 0 || m_memoryLimit < limits.memoryBytes)) {
      limits.memoryBytes = m_memoryLimit;
      limits.memorySource = std::string("--gpu-memory; ") + source;
    }
    auto ran = passes::runGrowing<RunResult>(
        grid, options, edits, limits,
        [&](const passes::ConstructionPlan& plan) { return m_construction->run(plan); });
    if (!ran) return ran.failure();
    RunResult run = std::move(*ran);
    GpuBuild& b = *run.build;

    BuildReport& report = out.report;
    report.backend = "d3d12";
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
  std::unique_ptr<Dxc> m_dxc;
  std::unique_ptr<PassPipelines> m_pipelines;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<Construction> m_construction;
  std::unique_ptr<GpuBuild> m_last;
  std::unique_ptr<RayQueryRenderer> m_renderer;  // created on the first render
  uint64_t m_memoryLimit = 0;                    // D3d12Options::memoryLimitBytes
};

}  // namespace

uint32_t validationErrorCount() {
  return bl::d3d12::debugLayerErrorCount();
}

Result<std::unique_ptr<ConstructionBackend>> makeD3d12Backend(const D3d12Options& options) {
  auto backend = std::make_unique<D3d12BackendImpl>();
  if (auto s = backend->init(options); !s) return s.failure();
  return std::unique_ptr<ConstructionBackend>(std::move(backend));
}

}  // namespace bl::d3d12
