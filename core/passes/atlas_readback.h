// atlas_readback.h — reading a GPU build's atlas back, for any backend. The atlas image holds
// brick b in slot (b % nx, b / nx % ny, b / (nx ny)) (ConstructionPlan::atlasSlots), 8 texels a
// side; a .brk file (and BrickAtlas::samples) wants each brick's 512 samples contiguous. A
// backend copies the used box of the image into one persistently mapped buffer with a single
// copy command, and unpackAtlasSlots reorders it into brick order on every CPU core. (The GPU
// could reorder only with one copy region per brick, hundreds of thousands of them, or with a
// compute pass.)
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "../atlas.h"
#include "../gpu_types.h"

namespace bl::passes {

// The smallest box of slots holding bricks 0 .. count-1 (slots fill x, then y, then z), in
// texels; all 0 for no bricks.
struct AtlasBox {
  uint32_t width = 0, height = 0, depth = 0;
};
AtlasBox usedAtlasBox(uint32_t count, std::array<uint32_t, 3> slots);

// Where a copy of the used box lies in mapped memory: texel (x, y, z) of the box at
// texels + z * slicePitch + y * rowPitch + x * texelBytes.
struct AtlasCopyLayout {
  const uint8_t* texels = nullptr;
  uint64_t rowPitch = 0, slicePitch = 0;  // bytes
  uint32_t texelBytes = 1;
};

// Writes bricks 0 .. count-1 in brick order (512 samples each, x fastest, texelBytes each) to
// `samples`, on `threads` threads (0: every core). Each thread writes only its own bricks, so
// the pages of a freshly allocated `samples` are first touched in parallel.
void unpackAtlasSlots(const AtlasCopyLayout& copy, uint32_t count, std::array<uint32_t, 3> slots,
                      uint8_t* samples, unsigned threads = 0);

// The start of every backend's readBack: `leaves` and atlas.coords sized for `count` leaf
// bricks, atlas.samples emptied. Returns the slots whose samples are read: count + extraSlots
// (LOD's coarse bricks after the leaves) with `samples`, else 0.
uint32_t startReadback(uint32_t count, bool samples, uint32_t extraSlots,
                       std::vector<glsl::Brick>& leaves, BrickAtlas& atlas);

// The `count` leaf bricks copied back to `mapped` (glsl::Brick each, the start of the readback
// buffer) into `leaves` (already `count` long), and their coordinates into atlas.coords.
void takeLeafBricks(const uint8_t* mapped, uint32_t count, std::vector<glsl::Brick>& leaves,
                    BrickAtlas& atlas);

}  // namespace bl::passes
