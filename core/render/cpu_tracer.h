// cpu_tracer.h — rays through a brick atlas on the CPU: a two-level 3D DDA (coarse occupancy
// cells, then leaf bricks) finds candidate bricks in order; inside each, the shared per-brick
// sphere trace of shaders/lib/trace.h runs on trilinear samples (atlas_sampler.h).
// LOD (a ray with lodScale > 0, an atlas with BrickAtlas::coarser): the compute trace path's
// rule (shaders/trace_compute.comp.glsl) — the DDA runs over the cells of the level above the
// leaves, and where the ray enters an occupied cell with its pixel at least as wide as a coarse
// voxel (lib/trace.h lodUseCoarse) it marches that cell's coarse brick instead of its leaves.
#pragma once
#include <cstdint>
#include <memory>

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
  // LOD: the pixel cone's width per unit t (lodFootprintScale; 0: leaves only), and how far the
  // cone has come before the origin (a shadow ray: the primary hit's t).
  float lodScale = 0;
  float lodTravelled = 0;
};

struct Hit {
  bool hit = false;
  float t = 0;                 // distance along the ray
  // Brick the hit is in: a leaf's index, or with LOD leaf bricks + j for coarse brick j (the
  // GPU's numbering: coarse brick j sits at atlas slot leaf bricks + j).
  uint32_t brick = kNoBrick;
  uint32_t steps = 0;          // distance samples taken (all bricks)
  uint32_t bricksVisited = 0;  // bricks whose box the ray was clipped against
  glsl::vec3 local{};          // hit point in the brick's local sample coordinates (0..7)
  bool coarse = false;         // the brick is a coarse (LOD) one
};

class CpuTracer {
 public:
  // The atlas must outlive the tracer.
  explicit CpuTracer(const BrickAtlas& atlas, uint32_t maxStepsPerRay = kMaxStepsPerRay);

  Hit trace(const Ray& ray) const;
  // Outward unit normal at a hit (gradient of the interpolated field).
  glsl::vec3 normal(const Hit& hit) const {
    return hit.coarse ? m_coarseSampler->normal(levelBrick(hit), hit.local)
                      : m_sampler.normal(hit.brick, hit.local);
  }
  // Field value at a hit's point (for tests: |d| is within the hit threshold).
  float distanceAt(const Hit& hit) const {
    return hit.coarse ? m_coarseSampler->distance(levelBrick(hit), hit.local)
                      : m_sampler.distance(hit.brick, hit.local);
  }
  // The atlas of the hit's level (the leaves', or the coarse level's) and its index there.
  const BrickAtlas& levelAtlas(const Hit& hit) const {
    return hit.coarse ? m_atlas.coarser[0] : m_atlas;
  }
  uint32_t levelBrick(const Hit& hit) const {
    return hit.coarse ? hit.brick - uint32_t(m_atlas.brickCount()) : hit.brick;
  }
  // The atlas has coarse bricks: rays with lodScale > 0 use them.
  bool hasLod() const { return m_coarseSampler != nullptr; }

  const BrickIndex& index() const { return m_index; }
  const BrickAtlas& atlas() const { return m_atlas; }
  uint32_t maxStepsPerRay() const { return m_maxSteps; }

 private:
  const BrickAtlas& m_atlas;
  BrickIndex m_index;
  AtlasSampler m_sampler;
  // LOD: the coarse level's sampler and brick lookup, and the cells (leaf coordinate / 4) that
  // hold a leaf; null / empty without BrickAtlas::coarser.
  std::unique_ptr<AtlasSampler> m_coarseSampler;
  std::unique_ptr<BrickIndex> m_coarseIndex, m_cellIndex;
  glsl::TraceParams m_coarseParams{};
  Hit traceLod(const Ray& ray) const;
  uint32_t m_maxSteps;
  float m_voxel;
  float m_invVoxel;
  glsl::TraceParams m_params;
};

}  // namespace bl::render
