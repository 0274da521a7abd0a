// atlas_sampler.h — trilinear interpolation of a leaf brick's 8^3 samples on the CPU, with the
// arithmetic the GPU's filtered R8_SNORM / R16_SNORM 3D texture gives:
//   texel value   v = max(q / qmax, -1)          (SNORM decode; q = -qmax-1 also maps to -1)
//   interpolated  lerp_z(lerp_y(lerp_x(v)))      (in float, x first, as the filter unit does)
//   distance      d = v * band                   (world units)
// Positions are brick-local sample coordinates u in [0, BL_BRICK_CELLS]^3: sample s sits
// exactly at u = s. The GPU's texture convention puts texel centres at (s + 0.5) / size, so the
// render shader must add half a texel to these coordinates (and add the brick's atlas slot
// offset). Hardware filtering also rounds the weights (8 fractional bits on current GPUs); the
// CPU uses exact float weights, so CPU and GPU depths agree only to a small fraction of a voxel.
#pragma once
#include <array>
#include <cstdint>

#include "../atlas.h"
#include "../gpu_types.h"

namespace bl::render {

class AtlasSampler {
 public:
  explicit AtlasSampler(const BrickAtlas& atlas);

  // Interpolated distance (world units) of brick b at local coordinates u (clamped to the
  // brick, so a point just outside reads the face value).
  float distance(uint32_t b, glsl::vec3 u) const {
    float x = glsl::clamp(u.x, 0.0f, 7.0f), y = glsl::clamp(u.y, 0.0f, 7.0f),
          z = glsl::clamp(u.z, 0.0f, 7.0f);
    // Cell index 0..6 and fraction 0..1 (u = 7 is the far face of cell 6).
    int ix = int(x) < 6 ? int(x) : 6, iy = int(y) < 6 ? int(y) : 6, iz = int(z) < 6 ? int(z) : 6;
    float fx = x - float(ix), fy = y - float(iy), fz = z - float(iz);
    size_t base = size_t(b) * 512 + size_t(ix) + 8 * size_t(iy) + 64 * size_t(iz);
    float c[8];
    static constexpr size_t kOffsets[8] = {0, 1, 8, 9, 64, 65, 72, 73};
    if (m_bits == 8) {
      const uint8_t* s = m_samples + base;
      for (int i = 0; i < 8; ++i) c[i] = m_lut8[s[kOffsets[i]]];
    } else {
      const uint8_t* s = m_samples + 2 * base;
      for (int i = 0; i < 8; ++i) {
        const uint8_t* p = s + 2 * kOffsets[i];
        c[i] = decode16(int16_t(uint16_t(p[0]) | uint16_t(p[1]) << 8));
      }
    }
    float x00 = lerp(c[0], c[1], fx), x10 = lerp(c[2], c[3], fx);
    float x01 = lerp(c[4], c[5], fx), x11 = lerp(c[6], c[7], fx);
    float y0 = lerp(x00, x10, fy), y1 = lerp(x01, x11, fy);
    return lerp(y0, y1, fz) * m_band;
  }

  // Outward normal of the interpolated field near u: central differences with a half-voxel
  // stencil kept inside the brick (shaders/lib/trace.h: gradientStencilCentre).
  glsl::vec3 normal(uint32_t b, glsl::vec3 u) const;

 private:
  // Exact at both ends (t = 0 gives a, t = 1 gives b), so a point on a brick face reads the
  // same value from both bricks that share the face.
  static float lerp(float a, float b, float t) { return a * (1.0f - t) + b * t; }
  float decode16(int16_t q) const { return glsl::max(float(q) / 32767.0f, -1.0f); }

  const uint8_t* m_samples = nullptr;
  uint32_t m_bits = 8;
  float m_band = 0;
  std::array<float, 256> m_lut8{};  // decoded 8-bit texel values, indexed by the raw byte
};

}  // namespace bl::render
