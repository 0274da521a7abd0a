// keeping_replayer.h — the part of a GpuReplayer that is the same on every API: run a plan
// through the API's Construction, keep the build it made (the render step and the readbacks
// work on it), and read back from it. `Base` is GpuReplayer or an API's interface derived from
// it; `Construction` and `Build` are the API's (backends/<api>/construction.h): run(plan,
// readback) giving {build, overflow, timingsMs}, readBack(build, samples, extraSlots, leaves,
// atlas), readBuffer(build, id, offset, bytes); Build has plan, counters, leafBrickCount,
// atlas.extent().
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "replayer.h"

namespace bl {

template <class Base, class Construction, class Build>
class KeepingReplayer : public Base {
 public:
  Result<ConstructionRun> run(const passes::ConstructionPlan& plan,
                              AtlasReadback readback) override {
    m_last.reset();  // the previous build's resources go before the next one's are made
    auto r = m_construction->run(plan, readback);
    if (!r) return r.failure();
    m_last = std::move(r->build);
    ++m_generation;
    return ConstructionRun{r->overflow, std::move(r->timingsMs)};
  }
  std::optional<KeptBuild> kept() const override {
    if (!m_last) return std::nullopt;
    return KeptBuild{&m_last->plan, &m_last->counters, m_last->leafBrickCount,
                     m_last->atlas.extent(), m_generation};
  }
  void release() override { m_last.reset(); }
  Status readBack(bool samples, uint32_t extraSlots, std::vector<glsl::Brick>& leaves,
                  BrickAtlas& atlas) override {
    if (!m_last) return Error{"internal: no " + this->api() + " build to read back"};
    return m_construction->readBack(*m_last, samples, extraSlots, leaves, atlas);
  }
  Result<std::vector<uint8_t>> readBuffer(passes::ResourceId id, uint64_t offset,
                                          uint64_t bytes) override {
    if (!m_last) return Error{"no build to read from"};
    return m_construction->readBuffer(*m_last, id, offset, bytes);
  }

 protected:
  // Declared before the build: the build's resources are destroyed first.
  std::unique_ptr<Construction> m_construction;
  std::unique_ptr<Build> m_last;
  uint64_t m_generation = 0;  // runs so far: KeptBuild::generation
};

}  // namespace bl
