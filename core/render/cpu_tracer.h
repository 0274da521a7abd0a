// cpu_tracer.h — rays through a brick atlas on the CPU: a two-level 3D DDA (coarse occupancy
// cells, then leaf bricks) finds candidate bricks in order; inside each, the shared per-brick
// sphere trace of shaders/lib/trace.h runs on trilinear samples (atlas_sampler.h).
#pragma once
#include <cstdint>

#include "../../shaders/lib/trace.h"
#include "../atlas.h"
#include "../gpu_types.h"
#include "atlas_sampler.h"
#include "brick_index.h"

namespace bl::render {

// Default step budget of one ray (all bricks together, refinement included): a ray that has
// taken this many distance samples stops and counts as a miss.
constexpr uint32_t kMaxStepsPerRay = 1024;

// A ray in grid-relative world coordinates (world position minus atlas.origin, computed in
// double before rounding to float); dir is unit length, so t is a distance in world units.
struct Ray {
  glsl::vec3 origin{};
  glsl::vec3 dir{};
  float tMin = 0;
  float tMax = 1.0e30f;
};

struct Hit {
  bool hit = false;
  float t = 0;                 // distance along the ray
  uint32_t brick = kNoBrick;   // brick the hit is in
  uint32_t steps = 0;          // distance samples taken (all bricks)
  uint32_t bricksVisited = 0;  // bricks whose box the ray was clipped against
  glsl::vec3 local{};          // hit point in the brick's local sample coordinates (0..7)
};

class CpuTracer {
 public:
  // The atlas must outlive the tracer.
  explicit CpuTracer(const BrickAtlas& atlas, uint32_t maxStepsPerRay = kMaxStepsPerRay);

  Hit trace(const Ray& ray) const;
  // Outward unit normal at a hit (gradient of the interpolated field).
  glsl::vec3 normal(const Hit& hit) const { return m_sampler.normal(hit.brick, hit.local); }
  // Field value at a hit's point (for tests: |d| is within the hit threshold).
  float distanceAt(const Hit& hit) const { return m_sampler.distance(hit.brick, hit.local); }

  const BrickIndex& index() const { return m_index; }
  const BrickAtlas& atlas() const { return m_atlas; }
  uint32_t maxStepsPerRay() const { return m_maxSteps; }

 private:
  const BrickAtlas& m_atlas;
  BrickIndex m_index;
  AtlasSampler m_sampler;
  uint32_t m_maxSteps;
  float m_voxel;
  float m_invVoxel;
  glsl::TraceParams m_params;
};

}  // namespace bl::render
