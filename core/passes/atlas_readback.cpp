// atlas_readback.cpp — see atlas_readback.h.
#include "atlas_readback.h"

#include <algorithm>
#include <cstring>

#include "../../shaders/shared/bl_config.h"
#include "../parallel.h"

namespace bl::passes {

AtlasBox usedAtlasBox(uint32_t count, std::array<uint32_t, 3> slots) {
  if (count == 0) return {};
  const uint32_t nx = slots[0], ny = slots[1];
  const uint64_t perSlice = uint64_t(nx) * ny;
  const uint32_t ux = std::min(count, nx);
  const uint32_t uy = count >= perSlice ? ny : (count + nx - 1) / nx;
  const uint32_t uz = uint32_t((count + perSlice - 1) / perSlice);
  return {ux * BL_BRICK_SAMPLES, uy * BL_BRICK_SAMPLES, uz * BL_BRICK_SAMPLES};
}

namespace {
// One row of 8 samples of one brick: 8 or 16 bytes, a fixed-size copy the compiler inlines.
template <uint32_t kTexelBytes>
void unpackRows(const AtlasCopyLayout& c, uint32_t count, std::array<uint32_t, 3> slots,
                uint8_t* samples, size_t rowBegin, size_t rowEnd) {
  constexpr size_t kRow = BL_BRICK_SAMPLES * kTexelBytes;
  constexpr size_t kBrick = BL_BRICK_SAMPLE_COUNT * kTexelBytes;
  const uint32_t nx = slots[0], ny = slots[1];
  // Slot row r = (sy, sz) holds bricks r * nx .. r * nx + nx - 1.
  for (size_t r = rowBegin; r < rowEnd; ++r) {
    const uint64_t sy = r % ny, sz = r / ny;
    const uint64_t first = r * nx;
    const uint32_t n = uint32_t(std::min<uint64_t>(nx, count - first));
    uint8_t* out = samples + first * kBrick;
    for (uint32_t z = 0; z < BL_BRICK_SAMPLES; ++z)
      for (uint32_t y = 0; y < BL_BRICK_SAMPLES; ++y) {
        const uint8_t* src = c.texels + (sz * BL_BRICK_SAMPLES + z) * c.slicePitch +
                             (sy * BL_BRICK_SAMPLES + y) * c.rowPitch;
        uint8_t* dst = out + (z * BL_BRICK_SAMPLES + y) * kRow;
        for (uint32_t x = 0; x < n; ++x) std::memcpy(dst + x * kBrick, src + x * kRow, kRow);
      }
  }
}
}  // namespace

void unpackAtlasSlots(const AtlasCopyLayout& copy, uint32_t count, std::array<uint32_t, 3> slots,
                      uint8_t* samples, unsigned threads) {
  if (count == 0) return;
  const size_t rows = (size_t(count) + slots[0] - 1) / slots[0];
  parallelFor(rows, threads, [&](size_t begin, size_t end) {
    if (copy.texelBytes == 2)
      unpackRows<2>(copy, count, slots, samples, begin, end);
    else
      unpackRows<1>(copy, count, slots, samples, begin, end);
  });
}

uint32_t startReadback(uint32_t count, bool samples, uint32_t extraSlots,
                       std::vector<glsl::Brick>& leaves, BrickAtlas& atlas) {
  leaves.resize(count);
  atlas.coords.resize(count);
  atlas.samples.clear();
  return samples ? count + extraSlots : 0;
}

void takeLeafBricks(const uint8_t* mapped, uint32_t count, std::vector<glsl::Brick>& leaves,
                    BrickAtlas& atlas) {
  std::memcpy(leaves.data(), mapped, size_t(count) * sizeof(glsl::Brick));
  for (uint32_t b = 0; b < count; ++b)
    atlas.coords[b] = {leaves[b].coord.x, leaves[b].coord.y, leaves[b].coord.z};
}

}  // namespace bl::passes
