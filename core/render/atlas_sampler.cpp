#include "atlas_sampler.h"

#include "../../shaders/lib/trace.h"

namespace bl::render {

AtlasSampler::AtlasSampler(const BrickAtlas& atlas)
    : m_samples(atlas.samples.data()), m_bits(atlas.quantBits), m_band(atlas.band) {
  for (int i = 0; i < 256; ++i)
    m_lut8[size_t(i)] = glsl::max(float(int8_t(uint8_t(i))) / 127.0f, -1.0f);
}

glsl::vec3 AtlasSampler::normal(uint32_t b, glsl::vec3 u) const {
  constexpr float h = 0.5f;  // half stencil, in voxels
  glsl::vec3 c = glsl::gradientStencilCentre(u, h);
  return glsl::normalFromDifferences(
      distance(b, glsl::vec3(c.x + h, c.y, c.z)), distance(b, glsl::vec3(c.x - h, c.y, c.z)),
      distance(b, glsl::vec3(c.x, c.y + h, c.z)), distance(b, glsl::vec3(c.x, c.y - h, c.z)),
      distance(b, glsl::vec3(c.x, c.y, c.z + h)), distance(b, glsl::vec3(c.x, c.y, c.z - h)));
}

}  // namespace bl::render
