// atlas.h — the result of a build: leaf bricks (integer coordinates, Morton order) and their
// 8^3 quantized distance samples. Written to / read from .brk files (core/atlas_file.h).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "scene.h"

namespace bl {

struct BrickAtlas {
  double voxelSize = 0;
  dvec3 origin{0, 0, 0};   // world position of leaf coordinate 0
  uint32_t leafLevel = 0;  // level of the leaf bricks (all bricks are leaves)
  float band = 0;          // world units: stored value q decodes to q / qmax * band
  uint32_t quantBits = 8;  // 8 (int8) or 16 (int16 little-endian)
  std::vector<std::array<uint32_t, 3>> coords;  // leaf brick coordinates, in brick order
  // brickCount * 512 samples of quantBits each; sample (x, y, z) of brick b is at index
  // b * 512 + x + 8 * y + 64 * z (x fastest). Brick b covers voxels 7 * coords[b] .. + 7.
  std::vector<uint8_t> samples;
  // Per brick: how many edits its list holds (for the renderer's edit-count heatmap). Filled
  // by a build; not stored in .brk files, so empty for an atlas read from disk.
  std::vector<uint32_t> editCounts;

  size_t brickCount() const { return coords.size(); }
  size_t bytesPerSample() const { return quantBits / 8; }
  float qmax() const { return quantBits == 16 ? 32767.0f : 127.0f; }
  int32_t sample(size_t brick, uint32_t x, uint32_t y, uint32_t z) const {
    size_t i = brick * 512 + x + 8 * y + 64 * z;
    if (quantBits == 16)
      return int16_t(uint16_t(samples[2 * i]) | uint16_t(samples[2 * i + 1]) << 8);
    return int8_t(samples[i]);
  }
  void setSample(size_t brick, uint32_t x, uint32_t y, uint32_t z, int32_t q) {
    size_t i = brick * 512 + x + 8 * y + 64 * z;
    if (quantBits == 16) {
      samples[2 * i] = uint8_t(q & 0xff);
      samples[2 * i + 1] = uint8_t((q >> 8) & 0xff);
    } else {
      samples[i] = uint8_t(int8_t(q));
    }
  }
  // World-unit distance of a stored sample.
  float distance(size_t brick, uint32_t x, uint32_t y, uint32_t z) const {
    return float(sample(brick, x, y, z)) / qmax() * band;
  }
};

}  // namespace bl
