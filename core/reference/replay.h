// replay.h — the CPU reference as a replayer of the construction plan (core/passes/pass_list.h),
// the same plan the GPU backends replay: every resource of the plan becomes host memory, and
// every pass runs the reference function of its name (shaders/<name>.comp.glsl = pass id =
// function <name> in camelCase, through the table of pass_table.cpp) over what the pass binds,
// with its constants and its dispatch (indirect ones read their DispatchArgs from host memory,
// as the GPU does). So the order of the passes is written once, in the planner.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "../../shaders/shared/bl_passes.h"
#include "../passes/pass_list.h"

namespace bl::reference {

// Every resource of a plan as host memory, 16-byte aligned, zero where nothing was uploaded.
// Buffers hold their bytes; the atlas image its texels in its own layout (x fastest, then y,
// then z; 1 or 2 bytes each), as the GPU's image would after a copy to a buffer. A resource is
// allocated when first used, so a build that an overflow stops never allocates what the passes
// after it would have used (the leaf level's atlas and colours at their capacity).
class HostMemory {
 public:
  explicit HostMemory(const passes::ConstructionPlan& plan)
      : m_descs(plan.resources), m_resources(plan.resources.size()) {}
  uint8_t* bytes(passes::ResourceId id);
  template <class T>
  T* as(passes::ResourceId id) {
    return reinterpret_cast<T*>(bytes(id));
  }

 private:
  std::vector<passes::ResourceDesc> m_descs;
  std::vector<std::vector<glsl::uvec4>> m_resources;  // empty: not yet used
};

// One dispatch of one pass, as its reference function sees it.
struct PassRun {
  const passes::ConstructionPlan& plan;
  const passes::Pass& pass;
  HostMemory& memory;
  uint32_t groups = 1;  // workgroups dispatched: linear index x + BL_DISPATCH_WIDTH y
  unsigned threads = 0;

  // The resource bound at `slot` (BL_SLOT_*), as T[].
  template <class T>
  T* at(uint32_t slot) const {
    for (const passes::Binding& b : pass.bindings)
      if (b.slot == slot) return memory.as<T>(b.resource);
    return nullptr;
  }
  template <class C>
  C constants() const {
    return pass.constantsAs<C>();
  }
  // fn(item) for every item of a dispatch over items [first, n) of `perGroup` per workgroup
  // (the GPU's threads skip items at or past n), in parallel.
  void forItems(uint32_t first, uint32_t perGroup, uint32_t n,
                const std::function<void(uint32_t)>& fn) const;
};

// The atlas image a pass binds at BL_SLOT_ATLAS: brick b in slot (b % nx, b / nx % ny,
// b / (nx ny)) (ConstructionPlan::atlasSlots), 8 texels a side, little-endian 16-bit texels
// where the format is 16-bit.
struct AtlasTexels {
  uint8_t* texels = nullptr;
  std::array<uint32_t, 3> extent{}, slots{};
  uint32_t texelBytes = 1;

  size_t index(uint32_t b, uint32_t x, uint32_t y, uint32_t z) const {
    const size_t sx = b % slots[0], sy = b / slots[0] % slots[1], sz = b / (slots[0] * slots[1]);
    return ((sz * 8 + z) * extent[1] + (sy * 8 + y)) * size_t(extent[0]) + (sx * 8 + x);
  }
  void store(uint32_t b, uint32_t x, uint32_t y, uint32_t z, int32_t q) const {
    uint8_t* t = texels + index(b, x, y, z) * texelBytes;
    t[0] = uint8_t(q & 0xff);
    if (texelBytes == 2) t[1] = uint8_t((q >> 8) & 0xff);
  }
};
AtlasTexels atlasTexels(const PassRun& r);

using PassFn = void (*)(const PassRun&);
struct PassEntry {
  const char* function;  // the reference function's name: "countChildren", ...
  PassFn run;
};
// The reference function of every shader variant (pass_table.cpp).
const PassEntry& passEntry(passes::ShaderId id);

// Runs the passes of `plan` in order on `memory`; timeMs(pass name, ms) after each.
void replayPlan(const passes::ConstructionPlan& plan, HostMemory& memory, unsigned threads,
                const std::function<void(const char*, double)>& timeMs = {});

// The reference functions of the passes, over one dispatch (the files of their names).
void countChildren(const PassRun& r);
void scanBlocks(const PassRun& r);
void scanAdd(const PassRun& r);
void checkBudget(const PassRun& r);
void writeArgs(const PassRun& r);
void buildChildren(const PassRun& r);
void cullEditsCount(const PassRun& r);
void cullEditsWrite(const PassRun& r);
void evaluateBricks(const PassRun& r);
void writeAabbs(const PassRun& r);
void meshCount(const PassRun& r);
void meshEmit(const PassRun& r);
void loadAtlas(const PassRun& r);

}  // namespace bl::reference
