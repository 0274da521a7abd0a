// trace.h — sphere tracing inside one leaf brick (shared C++/GLSL): the rules are written once
// here, the CPU tracer (core/render/cpu_tracer.cpp) and the GPU render pass both drive them.
//
// How a ray is traced (the same on both sides):
//   1. Candidate bricks come from outside this file (CPU: a 3D DDA through the leaf-brick grid;
//      GPU: a ray query against the brick boxes), in increasing t.
//   2. rayBoxClip() clips the ray to the brick's box: [t0, t1].
//   3. The march runs as a small state machine, one distance sample per step:
//
//        BrickMarch m = brickMarchContinue(last, t0, t1);  // last: the previous brick's
//        while (brickMarchRunning(m))                         // march (first: Begin)
//          m = brickMarchStep(m, SAMPLE(rayOrigin + rayDir * m.t), params);
//
//      SAMPLE is the only thing that differs per side: the GLSL side reads the 3D atlas texture
//      with hardware trilinear filtering, the C++ side interpolates the integer samples
//      (core/render/atlas_sampler.h). Keeping the loop in the includer (a three-line loop)
//      instead of behind a BL_SAMPLE macro hook means no function pointers, templates or
//      macros that capture the includer's variables; every decision (hit, step length, limits,
//      refinement, leaving the brick) is made here.
//   4. m.state is BL_MARCH_HIT (the hit is at m.t), BL_MARCH_LEFT (go on to the next brick,
//      starting again at that brick's t0) or BL_MARCH_PENDING (a hit whose refinement goes on
//      in the next brick: start that one with brickMarchContinue(m, t0, t1), keep m.tBest in
//      this brick as the hit if nothing better comes). m.steps counts this brick's samples.
//      Candidates must come in increasing t for the continuation. Where they do not (a ray
//      query's candidates arrive unordered), commit PENDING as a hit at m.tBest: the neighbour
//      brick, a candidate of its own, refines the same crossing, at the cost of a depth error
//      up to dBest / cos(incidence) when the earlier, unrefined hit is the closer one.
//
// The step rule: d is the interpolated distance at the current point (world units, clamped to
// +-band by the storage). d <= hitDistance (a quarter voxel) is a hit; otherwise advance by
// max(d, minStep). Because stored values are distances that clamp to +-band, stepping by d never
// passes through the surface (up to interpolation error), and inside the band the step is the
// distance itself. A hit at d <= hitDistance can still be several voxels away along the ray at
// grazing incidence (d shrinks by only cos(angle) per unit of t), so `refineSteps` more samples
// follow, each at the zero of the secant through the last two samples (clamped to the brick);
// the hit is the sample with the smallest |d| among the first hit and these, so refinement
// never makes a hit worse (a ray that only passes within a quarter voxel keeps its closest
// point). The depth error is then far below a quarter voxel except at extreme grazing angles.
// The step budget per brick (maxSteps, 64) bounds the work: a brick is at most 7 * sqrt(3) ~ 12.1
// voxels across and every non-hit step is longer than a quarter voxel, so 49 steps always
// cross it; running out (only with a smaller hitDistance) counts as leaving the brick.
//
// Units: positions, t and distances are in the caller's units (grid-relative world units on
// both sides); TraceParams holds the thresholds in the same units.
#ifndef BL_TRACE_H
#define BL_TRACE_H
#include "../shared/bl_config.h"
#include "../shared/bl_lang.h"

// BrickMarch.state
#define BL_MARCH_RUNNING 0u
#define BL_MARCH_REFINING 1u
#define BL_MARCH_HIT 2u
#define BL_MARCH_LEFT 3u
#define BL_MARCH_PENDING 4u  // refinement points past the brick's exit: see brickMarchContinue

// Default limits, in voxels (multiply by the voxel size for world units).
#define BL_TRACE_HIT_VOXELS 0.25f       // hit when the distance is at most a quarter voxel
#define BL_TRACE_MIN_STEP_VOXELS 0.05f  // never advance less than this
#define BL_TRACE_MAX_STEPS_PER_BRICK 64u
#define BL_TRACE_REFINE_STEPS 3u  // secant steps after a hit (counted in the step total)

BL_BEGIN

struct TraceParams {
  float hitDistance;  // hit when d <= hitDistance
  float minStep;      // shortest advance
  uint maxSteps;      // most march steps in one brick (refinement steps not included)
  uint refineSteps;   // secant refinement samples after a hit
};

struct BrickMarch {
  float t;      // current ray parameter (the next sample point)
  float t0;     // brick entry
  float t1;     // brick exit
  uint steps;   // distance samples taken in this brick (march + refinement)
  uint state;   // BL_MARCH_*
  uint refine;  // refinement steps taken
  float tPrev;  // the previous sample (t, d): the secant refinement needs two
  float dPrev;
  float tBest;  // the refinement's sample closest to the surface (smallest |d|)
  float dBest;
  uint bestHere;  // 1 if (tBest, dBest) was sampled in this brick, 0 if in an earlier one
};

BL_FN TraceParams defaultTraceParams(float voxelSize) {
  TraceParams p;
  p.hitDistance = BL_TRACE_HIT_VOXELS * voxelSize;
  p.minStep = BL_TRACE_MIN_STEP_VOXELS * voxelSize;
  p.maxSteps = BL_TRACE_MAX_STEPS_PER_BRICK;
  p.refineSteps = BL_TRACE_REFINE_STEPS;
  return p;
}

// ---- LOD (the compute path and the CPU tracer) ----
// Leaf bricks per coarse brick side, and so the coarse level's voxel in leaf voxels.
#define BL_LOD_COARSE_VOXELS 4.0f
// The width of a pixel's cone per unit distance (vertical field of view over the image rows).
BL_FN float lodFootprintScale(float tanHalfFovY, uint height) {
  return 2.0f * tanHalfFovY / float(height);
}
// Whether a ray that enters a cell at distance t (plus `travelled`: a shadow ray's primary hit
// distance, its cone having started at the eye) samples the coarse brick of the level above
// instead of descending: when its pixel is at least as wide there as a coarse voxel.
BL_FN bool lodUseCoarse(float travelled, float t, float scale, float coarseVoxel) {
  return (travelled + t) * scale >= coarseVoxel;
}

// 1 / x with zero replaced by a tiny value of the same sign, so the slab test never computes
// 0 * inf (NaN) for rays parallel to a face.
BL_FN float safeInverse(float x) {
  float s = abs(x) < 1.0e-20f ? (x < 0.0f ? -1.0e-20f : 1.0e-20f) : x;
  return 1.0f / s;
}

// Slab test: the ray o + t * dir (invDir = componentwise safeInverse(dir)) against the box
// [lo, hi]. Returns (t0, t1) with t0 clamped to >= tMin; the box is missed when t0 > t1.
BL_FN vec2 rayBoxClip(vec3 o, vec3 invDir, vec3 lo, vec3 hi, float tMin) {
  float ax = (lo.x - o.x) * invDir.x;
  float bx = (hi.x - o.x) * invDir.x;
  float ay = (lo.y - o.y) * invDir.y;
  float by = (hi.y - o.y) * invDir.y;
  float az = (lo.z - o.z) * invDir.z;
  float bz = (hi.z - o.z) * invDir.z;
  float t0 = max(max(min(ax, bx), min(ay, by)), max(min(az, bz), tMin));
  float t1 = min(min(max(ax, bx), max(ay, by)), max(az, bz));
  return vec2(t0, t1);
}

BL_FN BrickMarch brickMarchBegin(float t0, float t1) {
  BrickMarch m;
  m.t = t0;
  m.t0 = t0;
  m.t1 = t1;
  m.steps = 0u;
  m.state = t0 <= t1 ? BL_MARCH_RUNNING : BL_MARCH_LEFT;
  m.refine = 0u;
  m.tPrev = t0;
  m.dPrev = 0.0f;
  m.tBest = t0;
  m.dBest = 0.0f;
  m.bestHere = 0u;
  return m;
}

// The march in the next candidate brick after `prev`. If prev ended BL_MARCH_PENDING (a hit
// whose refinement wants a point beyond prev's exit: the surface crosses the brick face there),
// the refinement goes on here; the includer keeps prev's best point (tBest, in prev's brick) as
// the hit to fall back on if no later brick comes, or if this brick ends BL_MARCH_HIT with
// bestHere == 0. Otherwise this is brickMarchBegin.
BL_FN BrickMarch brickMarchContinue(BrickMarch prev, float t0, float t1) {
  BrickMarch m = brickMarchBegin(t0, t1);
  if (prev.state != BL_MARCH_PENDING || t0 > t1) return m;
  m.state = BL_MARCH_REFINING;
  m.t = clamp(prev.t, t0, t1);
  m.refine = prev.refine;
  m.tPrev = prev.tPrev;
  m.dPrev = prev.dPrev;
  m.tBest = prev.tBest;
  m.dBest = prev.dBest;
  return m;
}

BL_FN bool brickMarchRunning(BrickMarch m) {
  return m.state == BL_MARCH_RUNNING || m.state == BL_MARCH_REFINING;
}

// Where the line through (ta, da) and (tb, db) crosses zero; a plain step tb + db when the two
// distances are (nearly) equal (the ray runs parallel to the surface).
BL_FN float secantRoot(float ta, float da, float tb, float db) {
  float slope = da - db;
  return abs(slope) > 1.0e-12f ? tb + db * ((tb - ta) / slope) : tb + db;
}

// Moves a refining march to its next sample `next` (d: the distance at the current m.t). The
// samples are only defined inside the brick: a point before the entry is clamped to it, one
// past the exit ends this brick's part as BL_MARCH_PENDING.
BL_FN BrickMarch brickMarchRefineTo(BrickMarch m, float next, float d) {
  m.tPrev = m.t;
  m.dPrev = d;
  m.t = max(next, m.t0);
  if (m.t > m.t1) m.state = BL_MARCH_PENDING;
  return m;
}

// One step, given d = the interpolated distance at o + dir * m.t.
BL_FN BrickMarch brickMarchStep(BrickMarch m, float d, TraceParams p) {
  m.steps = m.steps + 1u;
  if (m.state == BL_MARCH_REFINING) {
    if (abs(d) < abs(m.dBest)) {
      m.tBest = m.t;
      m.dBest = d;
      m.bestHere = 1u;
    }
    m.refine = m.refine + 1u;
    if (m.refine >= p.refineSteps) {
      m.t = m.tBest;
      m.state = BL_MARCH_HIT;
      return m;
    }
    return brickMarchRefineTo(m, secantRoot(m.tPrev, m.dPrev, m.t, d), d);
  }
  if (d <= p.hitDistance) {
    m.tBest = m.t;
    m.dBest = d;
    m.bestHere = 1u;
    if (p.refineSteps == 0u) {
      m.state = BL_MARCH_HIT;
      return m;
    }
    m.state = BL_MARCH_REFINING;
    // With an earlier sample in this brick, refine along the secant; else step by d.
    return brickMarchRefineTo(m, m.steps > 1u ? secantRoot(m.tPrev, m.dPrev, m.t, d) : m.t + d, d);
  }
  m.tPrev = m.t;
  m.dPrev = d;
  m.t = m.t + max(d, p.minStep);
  if (m.t > m.t1 || m.steps >= p.maxSteps) m.state = BL_MARCH_LEFT;
  return m;
}

// Central differences for the normal, with the stencil kept inside the brick: `u` is the
// point in brick-local sample units (0..BL_BRICK_CELLS), h the half stencil (<= 1). The
// returned centre is u moved (per axis, at most h) so that centre +- h stays inside [0, 7];
// the normal is then normalize((dx+ - dx-, dy+ - dy-, dz+ - dz-)) of the six samples there.
BL_FN vec3 gradientStencilCentre(vec3 u, float h) {
  float hi = float(BL_BRICK_CELLS) - h;
  return vec3(clamp(u.x, h, hi), clamp(u.y, h, hi), clamp(u.z, h, hi));
}

BL_FN vec3 normalFromDifferences(float dxp, float dxm, float dyp, float dym, float dzp, float dzm) {
  vec3 g = vec3(dxp - dxm, dyp - dym, dzp - dzm);
  float len = length(g);
  return len > 0.0f ? g * (1.0f / len) : vec3(0.0f, 1.0f, 0.0f);
}

BL_END
#endif  // BL_TRACE_H
