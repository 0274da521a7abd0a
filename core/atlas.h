// atlas.h — the result of a build: leaf bricks (integer coordinates, Morton order) and their
// 8^3 quantized distance samples. Written to / read from .brk files (core/atlas_file.h).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#include "sample_memory.h"
#include "scene.h"

namespace bl {

// The allocator of BrickAtlas::samples: resize() default-initializes (new bytes are left as
// they are, not zeroed), and large blocks come from allocateSampleMemory (huge pages where the
// system offers them). A GPU readback writes every byte of the samples (254 MB at 368K bricks)
// on all cores; zeroing them first would be one more pass over the memory, on one thread, page
// faults included, slower than the copy itself. assign(n, 0) still zeroes.
template <class T>
struct DefaultInitAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  T* allocate(size_t n) { return static_cast<T*>(allocateSampleMemory(n * sizeof(T))); }
  void deallocate(T* p, size_t n) noexcept { freeSampleMemory(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const DefaultInitAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using SampleBytes = std::vector<uint8_t, DefaultInitAllocator<uint8_t>>;

struct BrickAtlas {
  double voxelSize = 0;
  dvec3 origin{0, 0, 0};   // world position of leaf coordinate 0
  uint32_t leafLevel = 0;  // level of the leaf bricks (all bricks are leaves)
  float band = 0;          // world units: stored value q decodes to q / qmax * band
  uint32_t quantBits = 8;  // 8 (int8) or 16 (int16 little-endian)
  std::vector<std::array<uint32_t, 3>> coords;  // leaf brick coordinates, in brick order
  // brickCount * 512 samples of quantBits each; sample (x, y, z) of brick b is at index
  // b * 512 + x + 8 * y + 64 * z (x fastest). Brick b covers voxels 7 * coords[b] .. + 7.
  // Empty for a GPU build that kept its samples on the GPU (AtlasReadback::Bricks, core/backend.h):
  // such an atlas describes the bricks (header, coordinates) but cannot be sampled or written.
  SampleBytes samples;
  // Colour per sample, RGBA8 (r | g << 8 | b << 16 | a << 24, alpha 255), in the samples' order
  // (brickCount * 512 entries); empty for a build without colour (--no-color) or an atlas that
  // kept them on the GPU. The blend and its rounding: shaders/lib/color.h.
  std::vector<uint32_t> colors;
  // Per brick: how many edits its list holds (for the renderer's edit-count heatmap). Filled
  // by a build; not stored in .brk files, so empty for an atlas read from disk.
  std::vector<uint32_t> editCounts;
  // LOD (BuildOptions::lod): the level above the leaves as an atlas of its own. coarser[0] holds
  // one brick of 8^3 samples per brick of level leafLevel - 1 that the construction kept (Morton
  // order, coords at that level), its samples 4 leaf voxels apart: voxelSize 4x this one's,
  // leafLevel one less, the same origin and quantBits, its own band (Grid::coarseBand); samples (and colours) evaluated from
  // that brick's own culled edit list, which gives the full list's values (docs/DESIGN.md, "LOD").
  // Empty without LOD; not stored in .brk files. On a GPU, coarse brick j sits in the same atlas
  // image and colour buffer as the leaves, at slot (leaf bricks + j).
  std::vector<BrickAtlas> coarser;

  size_t brickCount() const { return coords.size(); }
  // Every brick's samples are here (false: they stayed on the GPU).
  bool hasSamples() const { return samples.size() == brickCount() * 512 * bytesPerSample(); }
  size_t bytesPerSample() const { return quantBits / 8; }
  bool hasColors() const { return colors.size() == brickCount() * 512 && brickCount() > 0; }
  uint32_t color(size_t brick, uint32_t x, uint32_t y, uint32_t z) const {
    return colors[brick * 512 + x + 8 * y + 64 * z];
  }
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
