// replay — the CPU reference replays the construction plan (replay.h), and construct() is the
// CPU backend's build: the plan grown until it fits (passes::runGrowing, as on a GPU), then the
// atlas, colours, mesh and report read from host memory.
#include "replay.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "../parallel.h"

namespace bl::reference {

using passes::ConstructionPlan;
using passes::Pass;

uint8_t* HostMemory::bytes(passes::ResourceId id) {
  std::vector<glsl::uvec4>& words = m_resources[id.index];
  if (words.empty()) {  // every resource has at least 16 bytes
    const passes::ResourceDesc& d = m_descs[id.index];
    words.resize(std::max<uint64_t>(1, (d.sizeInBytes() + 15) / 16));
    if (d.initial == passes::InitialData::Upload && !d.data.empty())
      std::memcpy(words.data(), d.data.data(), std::min<size_t>(d.data.size(), words.size() * 16));
  }
  return reinterpret_cast<uint8_t*>(words.data());
}

void PassRun::forItems(uint32_t first, uint32_t perGroup, uint32_t n,
                       const std::function<void(uint32_t)>& fn) const {
  const uint64_t end = std::min<uint64_t>(n, uint64_t(first) + uint64_t(groups) * perGroup);
  if (end <= first) return;
  parallelFor(size_t(end - first), threads, [&](size_t begin, size_t stop) {
    for (size_t i = begin; i < stop; ++i) fn(uint32_t(first + i));
  });
}

AtlasTexels atlasTexels(const PassRun& r) {
  for (const passes::Binding& b : r.pass.bindings) {
    if (b.slot != BL_SLOT_ATLAS) continue;
    const passes::ResourceDesc& d = r.plan.resource(b.resource);
    return {r.memory.bytes(b.resource), d.extent, r.plan.atlasSlots,
            d.format == passes::ImageFormat::R16Snorm ? 2u : 1u};
  }
  return {};
}

void replayPlan(const ConstructionPlan& plan, HostMemory& memory, unsigned threads,
                const std::function<void(const char*, double)>& timeMs) {
  using Clock = std::chrono::steady_clock;
  for (const Pass& p : plan.passes) {
    const auto t0 = Clock::now();
    PassRun run{plan, p, memory};
    run.threads = threads;
    if (p.dispatch.indirect()) {
      glsl::DispatchArgs args;
      std::memcpy(&args, memory.bytes(p.dispatch.argsBuffer) + p.dispatch.argsOffset, sizeof args);
      run.groups = args.groups.x * args.groups.y * args.groups.z;
    } else {
      run.groups = p.dispatch.groups[0] * p.dispatch.groups[1] * p.dispatch.groups[2];
    }
    if (run.groups > 0) passEntry(p.shader).run(run);
    if (timeMs)
      timeMs(passes::passName(p.shader),
             std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
}

}  // namespace bl::reference
