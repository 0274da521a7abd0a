// readback_layout.cpp — the atlas readback buffer's layout (see readback_layout.h).
#include "readback_layout.h"

#include "core/align_up.h"
#include "core/gpu_types.h"
#include "core/passes/atlas_readback.h"

namespace bl::d3d12 {

AtlasReadbackLayout atlasReadbackLayout(uint32_t count, uint32_t sampleSlots,
                                        std::array<uint32_t, 3> slots, uint32_t texelBytes) {
  AtlasReadbackLayout l;
  l.count = count;
  l.sampleSlots = sampleSlots;
  l.slots = slots;
  l.texelBytes = texelBytes;
  l.brickBytes = uint64_t(count) * sizeof(glsl::Brick);
  l.totalBytes = l.brickBytes;
  if (sampleSlots == 0) return l;
  const passes::AtlasBox box = passes::usedAtlasBox(sampleSlots, slots);
  l.width = box.width;
  l.height = box.height;
  l.depth = box.depth;
  l.rowPitch = alignUp(uint64_t(l.width) * texelBytes, kTexturePitchAlignment);
  l.textureOffset = alignUp(l.brickBytes, kTexturePlacementAlignment);
  l.totalBytes = l.textureOffset + l.rowPitch * l.height * l.depth;
  return l;
}

void unpackAtlasSamples(const AtlasReadbackLayout& l, const uint8_t* buffer, uint8_t* samples) {
  passes::unpackAtlasSlots({.texels = buffer + l.textureOffset,
                            .rowPitch = l.rowPitch,
                            .slicePitch = l.rowPitch * l.height,
                            .texelBytes = l.texelBytes},
                           l.sampleSlots, l.slots, samples);
}
}  // namespace bl::d3d12
