// gpu_build.cpp — see gpu_build.h.
#include "gpu_build.h"

#include "../build_report.h"

namespace bl {

UploadLayout uploadLayout(const passes::ConstructionPlan& plan) {
  UploadLayout layout;
  for (size_t i = 0; i < plan.resources.size(); ++i) {
    const passes::ResourceDesc& d = plan.resources[i];
    if (d.initial != passes::InitialData::Upload) continue;
    if (!d.data.empty()) layout.slots.push_back({i, layout.bytes, d.data.size()});
    layout.bytes += (d.data.size() + 15) / 16 * 16;
  }
  return layout;
}

std::optional<passes::Overflow> recordedOverflow(std::span<const uint32_t> counters) {
  if (uint32_t kind = counters[BL_CTR_OVERFLOW_KIND])
    return passes::Overflow{kind, counters[BL_CTR_OVERFLOW_LEVEL], counters[BL_CTR_OVERFLOW_NEED]};
  return std::nullopt;
}

std::vector<std::pair<std::string, double>> passTimings(const passes::ConstructionPlan& plan,
                                                        std::span<const uint64_t> ticks,
                                                        uint32_t validBits, double nsPerTick) {
  std::vector<std::pair<std::string, double>> timings;
  const uint64_t mask = validBits >= 64 ? ~0ull : (1ull << validBits) - 1;
  for (size_t i = 0; i < plan.passes.size() && i + 1 < ticks.size(); ++i) {
    const uint64_t d = (ticks[i + 1] - ticks[i]) & mask;
    addTiming(timings, passes::passName(plan.passes[i].shader), double(d) * nsPerTick * 1e-6);
  }
  return timings;
}

}  // namespace bl
