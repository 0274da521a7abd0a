// gpu_build.h — what every API's construction replay has in common, written once: the build
// it keeps (plan, one buffer per resource, the atlas image, the counters read back), creating
// a plan's resources, where uploads go in the staging buffer, and what the counters and
// timestamps read back at the end mean. backends/<api>/construction.cpp does only the API calls.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "../passes/capacity.h"
#include "../passes/pass_list.h"
#include "../result.h"

namespace bl {

// The resources of one build on an API with buffer type B and image type I.
template <class B, class I>
struct GpuBuildOf {
  passes::ConstructionPlan plan;
  std::vector<B> buffers;          // by resource index; empty for the image
  I atlas;                         // the one Image3D resource
  std::vector<uint32_t> counters;  // BL_CTR_* as read back at the end
  uint32_t leafBrickCount = 0;

  const B& buffer(passes::ResourceId id) const { return buffers[id.index]; }
};

// One run of a plan on an API: the build, the first pool overflow if any, GPU time per pass.
template <class Build>
struct RunResultOf {
  std::unique_ptr<Build> build;
  std::optional<passes::Overflow> overflow;
  std::vector<std::pair<std::string, double>> timingsMs;
};

// Creates every resource of build.plan: `makeImage(desc)` for the atlas image and
// `makeBuffer(desc)` for each buffer, each a Result of the API's type.
template <class Build, class MakeImage, class MakeBuffer>
Status createPlanResources(Build& build, MakeImage&& makeImage, MakeBuffer&& makeBuffer) {
  const passes::ConstructionPlan& plan = build.plan;
  build.buffers.resize(plan.resources.size());
  for (size_t i = 0; i < plan.resources.size(); ++i) {
    const passes::ResourceDesc& d = plan.resources[i];
    if (d.kind == passes::ResourceKind::Image3D) {
      auto image = makeImage(d);
      if (!image) return image.failure();
      build.atlas = std::move(*image);
      continue;
    }
    auto buffer = makeBuffer(d);
    if (!buffer) return buffer.failure();
    build.buffers[i] = std::move(*buffer);
  }
  return Ok{};
}

// The uploads of a plan packed into one staging buffer, 16-byte aligned.
struct UploadSlot {
  size_t resource = 0;  // index into plan.resources
  uint64_t offset = 0;  // in the staging buffer
  uint64_t bytes = 0;
};
struct UploadLayout {
  std::vector<UploadSlot> slots;
  uint64_t bytes = 0;  // the staging buffer's size (0: nothing to upload)
};
UploadLayout uploadLayout(const passes::ConstructionPlan& plan);

// The first overflow recorded in the counters read back (BL_CTR_OVERFLOW_*), if any.
std::optional<passes::Overflow> recordedOverflow(std::span<const uint32_t> counters);

// GPU time per pass name from timestamps: ticks[0] before the first pass, ticks[i + 1] after
// pass i, each `validBits` wide, `nsPerTick` nanoseconds each.
std::vector<std::pair<std::string, double>> passTimings(const passes::ConstructionPlan& plan,
                                                        std::span<const uint64_t> ticks,
                                                        uint32_t validBits, double nsPerTick);

// The end of every run: counters (BL_CTR_COUNT words, from the readback) into the build,
// the overflow and the leaf count from them, and the timings (none without timestamps).
template <class Build>
RunResultOf<Build> finishRun(std::unique_ptr<Build> build, const void* counterWords,
                             std::vector<std::pair<std::string, double>> timingsMs) {
  RunResultOf<Build> result;
  const auto* words = static_cast<const uint32_t*>(counterWords);
  build->counters.assign(words, words + BL_CTR_COUNT);
  result.overflow = recordedOverflow(build->counters);
  build->leafBrickCount = build->counters[BL_CTR_BRICKS + build->plan.leafLevel];
  result.timingsMs = std::move(timingsMs);
  result.build = std::move(build);
  return result;
}

}  // namespace bl
