// load_atlas — CPU reference (GPU: shaders/load_atlas.comp.glsl): a saved atlas's samples, brick
// order, packed 4 (8-bit) or 2 (16-bit) to a little-endian word, into the atlas image.
#include "replay.h"

namespace bl::reference {

using namespace glsl;

void loadAtlas(const PassRun& r) {
  const auto c = r.constants<LoadAtlasConstants>();
  const uint32_t* samples = r.at<uint32_t>(BL_SLOT_SAMPLES);
  const AtlasTexels atlas = atlasTexels(r);
  const uint32_t bits = atlas.texelBytes * 8, perWord = 32 / bits;
  r.forItems(0, BL_WG_LINEAR, c.brickCount * (BL_BRICK_SAMPLE_COUNT / perWord), [&](uint32_t w) {
    const uint32_t first = w * perWord;
    const uint32_t b = first / BL_BRICK_SAMPLE_COUNT, s = first % BL_BRICK_SAMPLE_COUNT;
    for (uint32_t k = 0; k < perWord; ++k) {
      const int32_t q = int32_t(samples[w] << (32 - bits * (k + 1))) >> (32 - bits);
      atlas.store(b, s % 8 + k, s / 8 % 8, s / 64, q);
    }
  });
}

}  // namespace bl::reference
