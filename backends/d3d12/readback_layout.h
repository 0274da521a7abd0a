// readback_layout.h — the layout of the D3D12 backend's atlas readback buffer (see layout.h).
#pragma once
#include <array>
#include <cstdint>

namespace bl::d3d12 {

// Construction::readBack copies the leaf bricks and the used box of the atlas texture into one
// readback buffer: the bricks at 0, the texture as a placed footprint at textureOffset
// (D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT), rows rowPitch apart
// (D3D12_TEXTURE_DATA_PITCH_ALIGNMENT), slices rowPitch * height apart.
constexpr uint64_t kTexturePitchAlignment = 256;
constexpr uint64_t kTexturePlacementAlignment = 512;

struct AtlasReadbackLayout {
  uint32_t count = 0;               // leaf bricks (copied at 0)
  uint32_t sampleSlots = 0;         // atlas slots whose samples are copied (0: none)
  std::array<uint32_t, 3> slots{};  // bricks per atlas axis (ConstructionPlan::atlasSlots)
  uint32_t texelBytes = 1;
  uint32_t width = 0, height = 0, depth = 0;  // texels of the copied box (slots in use, x 8)
  uint64_t brickBytes = 0;                    // count * sizeof(glsl::Brick)
  uint64_t rowPitch = 0, textureOffset = 0, totalBytes = 0;
};
// `count` leaf bricks and the samples of slots 0 .. sampleSlots - 1 (the leaves', and an LOD
// build's coarse bricks after them; 0: bricks only).
AtlasReadbackLayout atlasReadbackLayout(uint32_t count, uint32_t sampleSlots,
                                        std::array<uint32_t, 3> slots, uint32_t texelBytes);
// The samples of slots 0 .. sampleSlots - 1, in BrickAtlas::samples order, from a buffer laid
// out as above (core/passes/atlas_readback.h's unpackAtlasSlots, on every core).
void unpackAtlasSamples(const AtlasReadbackLayout& layout, const uint8_t* buffer, uint8_t* samples);

}  // namespace bl::d3d12
