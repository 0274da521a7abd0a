#include "cpu_tracer.h"

#include <algorithm>
#include <limits>

#include "../../shaders/lib/trace.h"
#include "grid_walk.h"

namespace bl::render {

using namespace glsl;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The march over a ray's candidate bricks in order (the GPU's RayMarch, trace_common.glsl).
struct RayMarchState {
  Hit hit;
  // A hit whose refinement continues in the next brick (BL_MARCH_PENDING): its best point so
  // far, used unless a later brick improves on it.
  BrickMarch last = brickMarchBegin(1.0f, 0.0f);  // state LEFT: nothing pending
  bool pending = false;
  bool done = false;
  Hit fallback;
  uint32_t maxSteps = 0;

  // Marches brick `brick` (samples: `index` in `sampler`; box from boxLo, 7 voxels of `voxel`
  // per side). Returns false when the ray is done (a hit, or out of budget).
  bool visit(const Ray& ray, const vec3& invDir, const AtlasSampler& sampler, uint32_t index,
             uint32_t brick, bool coarse, const vec3& boxLo, float voxel, float invVoxel,
             const TraceParams& params) {
    const uint32_t refine = params.refineSteps;
    if (hit.steps + refine >= maxSteps) {  // out of budget: stop (a miss unless pending)
      done = true;
      return false;
    }
    ++hit.bricksVisited;
    const vec3 boxHi = boxLo + float(BL_BRICK_CELLS) * voxel;
    vec2 span = rayBoxClip(ray.origin, invDir, boxLo, boxHi, ray.tMin);
    span.y = min(span.y, ray.tMax);
    TraceParams p = params;
    p.maxSteps = min(p.maxSteps, maxSteps - hit.steps - refine);
    BrickMarch m = brickMarchContinue(last, span.x, span.y);
    while (brickMarchRunning(m))
      m = brickMarchStep(m, sampler.distance(index, (ray.origin + ray.dir * m.t - boxLo) * invVoxel), p);
    hit.steps += m.steps;
    if (m.state == BL_MARCH_LEFT) return true;  // (a missed box keeps an earlier pending hit)
    if ((m.state == BL_MARCH_HIT || m.state == BL_MARCH_PENDING) && m.bestHere) {
      fallback.t = m.tBest;
      fallback.brick = brick;
      fallback.coarse = coarse;
      fallback.local = (ray.origin + ray.dir * m.tBest - boxLo) * invVoxel;
    }
    if (m.state == BL_MARCH_PENDING) {
      last = m;
      pending = true;
      return true;
    }
    pending = false;
    done = true;
    return false;
  }

  Hit end() {
    if ((done || pending) && fallback.brick != kNoBrick) {
      hit.hit = true;
      hit.t = fallback.t;
      hit.brick = fallback.brick;
      hit.coarse = fallback.coarse;
      hit.local = fallback.local;
    }
    return hit;
  }
};

vec3 brickBoxLo(const std::array<uint32_t, 3>& c, float voxel) {
  return vec3(float(BL_BRICK_CELLS * c[0]) * voxel, float(BL_BRICK_CELLS * c[1]) * voxel,
              float(BL_BRICK_CELLS * c[2]) * voxel);
}

}  // namespace

CpuTracer::CpuTracer(const BrickAtlas& atlas, uint32_t maxStepsPerRay)
    : m_atlas(atlas),
      m_index(atlas),
      m_sampler(atlas),
      m_maxSteps(maxStepsPerRay),
      m_voxel(float(atlas.voxelSize)),
      m_invVoxel(float(1.0 / atlas.voxelSize)),
      m_params(defaultTraceParams(float(atlas.voxelSize))) {
  if (atlas.coarser.empty() || atlas.brickCount() == 0) return;
  const BrickAtlas& coarse = atlas.coarser[0];
  m_coarseSampler = std::make_unique<AtlasSampler>(coarse);
  m_coarseIndex = std::make_unique<BrickIndex>(coarse);
  m_coarseParams = defaultTraceParams(float(coarse.voxelSize));
  // The cells that hold a leaf: the coarse bricks the compute path's cell table marks occupied.
  BrickAtlas cells;
  for (const auto& c : atlas.coords) {
    const std::array<uint32_t, 3> k{c[0] / 4, c[1] / 4, c[2] / 4};
    if (cells.coords.empty() || cells.coords.back() != k) cells.coords.push_back(k);
  }
  m_cellIndex = std::make_unique<BrickIndex>(cells);
}

Hit CpuTracer::trace(const Ray& ray) const {
  if (m_index.empty()) return Hit{};
  if (ray.lodScale > 0 && hasLod()) return traceLod(ray);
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
  RayMarchState state;
  state.maxSteps = m_maxSteps;

  auto visitLeaf = [&](const icoord& leaf) {
    uint32_t b = m_index.find(leaf);
    if (b == kNoBrick) return true;
    return state.visit(ray, invDir, m_sampler, b, b, false, brickBoxLo(m_atlas.coords[b], m_voxel),
                       m_voxel, m_invVoxel, m_params);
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
             return !state.done;
           });
  return state.end();
}

Hit CpuTracer::traceLod(const Ray& ray) const {
  // Cells are bricks of the level above the leaves (4 x 4 x 4 leaves, 28 voxels), as the compute
  // path's cell table; the DDA runs in voxel units relative to cell lo().
  const icoord& lo = m_cellIndex->lo();
  const icoord& hi = m_cellIndex->hi();
  const icoord dims{hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
  const double cellVoxels = double(4 * BL_BRICK_CELLS);
  const double invVoxel = 1.0 / m_atlas.voxelSize;
  const dvec3 ro{ray.origin.x, ray.origin.y, ray.origin.z}, rd{ray.dir.x, ray.dir.y, ray.dir.z};
  dvec3 o, d;
  for (int a = 0; a < 3; ++a) {
    o[a] = ro[a] * invVoxel - cellVoxels * double(lo[a]);
    d[a] = rd[a] * invVoxel;
  }
  const vec3 invDir(safeInverse(ray.dir.x), safeInverse(ray.dir.y), safeInverse(ray.dir.z));
  const BrickAtlas& coarse = m_atlas.coarser[0];
  const float coarseVoxel = float(coarse.voxelSize);
  const float coarseInvVoxel = float(1.0 / coarse.voxelSize);
  const icoord fineDims{4, 4, 4};
  const uint32_t leafCount = uint32_t(m_atlas.brickCount());
  RayMarchState state;
  state.maxSteps = m_maxSteps;

  walkGrid(o, d, double(ray.tMin), double(ray.tMax), cellVoxels, dims,
           [&](const icoord& k, double tc0, double tc1) {
             const icoord cell{lo[0] + k[0], lo[1] + k[1], lo[2] + k[2]};
             if (m_cellIndex->find(cell) == kNoBrick) return true;
             if (lodUseCoarse(ray.lodTravelled, float(tc0), ray.lodScale, coarseVoxel)) {
               const uint32_t j = m_coarseIndex->find(cell);
               if (j == kNoBrick) return true;  // (a construction keeps every leaf's parent)
               // The coarse brick over the ray's span through the cell's leaves (the surface
               // lies in leaf bricks): the first leaf entry to the last exit, as trace_compute.
               Ray span = ray;
               span.tMin = kInfinity;
               span.tMax = -kInfinity;
               for (int64_t z = 0; z < 4; ++z)
                 for (int64_t y = 0; y < 4; ++y)
                   for (int64_t x = 0; x < 4; ++x) {
                     const uint32_t b =
                         m_index.find({cell[0] * 4 + x, cell[1] * 4 + y, cell[2] * 4 + z});
                     if (b == kNoBrick) continue;
                     const vec3 boxLo = brickBoxLo(m_atlas.coords[b], m_voxel);
                     vec2 s = rayBoxClip(ray.origin, invDir, boxLo,
                                         boxLo + float(BL_BRICK_CELLS) * m_voxel, ray.tMin);
                     s.y = min(s.y, ray.tMax);
                     if (s.x > s.y) continue;
                     span.tMin = min(span.tMin, s.x);
                     span.tMax = max(span.tMax, s.y);
                   }
               if (span.tMin > span.tMax) return true;
               return state.visit(span, invDir, *m_coarseSampler, j, leafCount + j, true,
                                  brickBoxLo(coarse.coords[j], coarseVoxel), coarseVoxel,
                                  coarseInvVoxel, m_coarseParams);
             }
             const dvec3 oc{o[0] - double(k[0]) * cellVoxels, o[1] - double(k[1]) * cellVoxels,
                            o[2] - double(k[2]) * cellVoxels};
             walkGrid(oc, d, tc0, tc1, double(BL_BRICK_CELLS), fineDims,
                      [&](const icoord& j, double, double) {
                        const uint32_t b =
                            m_index.find({cell[0] * 4 + j[0], cell[1] * 4 + j[1], cell[2] * 4 + j[2]});
                        if (b == kNoBrick) return true;
                        return state.visit(ray, invDir, m_sampler, b, b, false,
                                           brickBoxLo(m_atlas.coords[b], m_voxel), m_voxel,
                                           m_invVoxel, m_params);
                      });
             return !state.done;
           });
  return state.end();
}

}  // namespace bl::render
