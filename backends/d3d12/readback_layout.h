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
  uint32_t count = 0;               // leaf bricks
  std::array<uint32_t, 3> slots{};  // bricks per atlas axis (ConstructionPlan::atlasSlots)
  uint32_t texelBytes = 1;
  uint32_t width = 0, height = 0, depth = 0;  // texels of the copied box (slots in use, x 8)
  uint64_t brickBytes = 0;                    // count * sizeof(glsl::Brick)
  uint64_t rowPitch = 0, textureOffset = 0, totalBytes = 0;
};
AtlasReadbackLayout atlasReadbackLayout(uint32_t count, std::array<uint32_t, 3> slots,
                                        uint32_t texelBytes);
// The samples of every brick, in BrickAtlas::samples order, from a buffer laid out as above
// (core/passes/atlas_readback.h's unpackAtlasSlots, on every core).
void unpackAtlasSamples(const AtlasReadbackLayout& layout, const uint8_t* buffer, uint8_t* samples);

}  // namespace bl::d3d12
