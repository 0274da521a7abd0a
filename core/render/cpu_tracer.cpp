#include "cpu_tracer.h"

#include <algorithm>

#include "../../shaders/lib/trace.h"
#include "grid_walk.h"

namespace bl::render {

using namespace glsl;

CpuTracer::CpuTracer(const BrickAtlas& atlas, uint32_t maxStepsPerRay)
    : m_atlas(atlas),
      m_index(atlas),
      m_sampler(atlas),
      m_maxSteps(maxStepsPerRay),
      m_voxel(float(atlas.voxelSize)),
      m_invVoxel(float(1.0 / atlas.voxelSize)),
      m_params(defaultTraceParams(float(atlas.voxelSize))) {}

Hit CpuTracer::trace(const Ray& ray) const {
  Hit hit;
  if (m_index.empty()) return hit;
  // The DDA runs in voxel units relative to leaf coordinate lo() (a leaf cell is 7 voxels);
  // scaling the direction by 1/voxel keeps t a world distance.
  const icoord& lo = m_index.lo();
  const double invVoxel = 1.0 / m_atlas.voxelSize;
  const dvec3 ro{ray.origin.x, ray.origin.y, ray.origin.z}, rd{ray.dir.x, ray.dir.y, ray.dir.z};
  dvec3 o, d;
  for (int a = 0; a < 3; ++a) {
    o[a] = ro[a] * invVoxel - double(BL_BRICK_CELLS * lo[a]);
    d[a] = rd[a] * invVoxel;
  }
  const vec3 invDir(safeInverse(ray.dir.x), safeInverse(ray.dir.y), safeInverse(ray.dir.z));
  const int64_t factor = m_index.coarseFactor();
  const double coarseSize = double(BL_BRICK_CELLS * factor);
  const icoord fineDims{factor, factor, factor};
  const uint32_t refine = m_params.refineSteps;
  bool done = false;
  // A hit whose refinement continues in the next brick (BL_MARCH_PENDING): its best point so
  // far, used unless a later brick improves on it.
  BrickMarch last = brickMarchBegin(1.0f, 0.0f);  // state LEFT: nothing pending
  bool pending = false;
  Hit fallback;

  auto visitLeaf = [&](const icoord& leaf) {
    uint32_t b = m_index.find(leaf);
    if (b == kNoBrick) return true;
    if (hit.steps + refine >= m_maxSteps) {  // out of budget: stop (a miss unless pending)
      done = true;
      return false;
    }
    ++hit.bricksVisited;
    const vec3 boxLo(float(BL_BRICK_CELLS * leaf[0]) * m_voxel,
                     float(BL_BRICK_CELLS * leaf[1]) * m_voxel,
                     float(BL_BRICK_CELLS * leaf[2]) * m_voxel);
    const vec3 boxHi = boxLo + float(BL_BRICK_CELLS) * m_voxel;
    vec2 span = rayBoxClip(ray.origin, invDir, boxLo, boxHi, ray.tMin);
    span.y = min(span.y, ray.tMax);
    TraceParams p = m_params;
    p.maxSteps = min(p.maxSteps, m_maxSteps - hit.steps - refine);
    BrickMarch m = brickMarchContinue(last, span.x, span.y);
    while (brickMarchRunning(m))
      m = brickMarchStep(
          m, m_sampler.distance(b, (ray.origin + ray.dir * m.t - boxLo) * m_invVoxel), p);
    hit.steps += m.steps;
    if (m.state == BL_MARCH_LEFT) return true;  // (a missed box keeps an earlier pending hit)
    if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere) {
      fallback.t = m.tBest;
      fallback.brick = b;
      fallback.local = (ray.origin + ray.dir * m.tBest - boxLo) * m_invVoxel;
    }
    if (m.state == BL_MARCH_PENDING) {
      last = m;
      pending = true;
      return true;
    }
    pending = false;
    done = true;
    return false;
  };

  walkGrid(o, d, double(ray.tMin), double(ray.tMax), coarseSize, m_index.coarseDims(),
           [&](const icoord& k, double tc0, double tc1) {
             if (!m_index.coarseOccupied(k)) return true;
             const dvec3 oc{o[0] - double(k[0]) * coarseSize, o[1] - double(k[1]) * coarseSize,
                            o[2] - double(k[2]) * coarseSize};
             walkGrid(
                 oc, d, tc0, tc1, double(BL_BRICK_CELLS), fineDims,
                 [&](const icoord& j, double, double) {
                   return visitLeaf({lo[0] + k[0] * factor + j[0], lo[1] + k[1] * factor + j[1],
                                     lo[2] + k[2] * factor + j[2]});
                 });
             return !done;
           });
  if (done || pending) {
    if (fallback.brick != kNoBrick) {
      hit.hit = true;
      hit.t = fallback.t;
      hit.brick = fallback.brick;
      hit.local = fallback.local;
    }
  }
  return hit;
}

}  // namespace bl::render
