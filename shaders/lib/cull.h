// cull.h — exact Lipschitz pruning of edit lists and the brick test (shared C++/GLSL). The
// argument is in docs/DESIGN.md ("Edit culling"); in short:
//
// A region is a ball (centre c, radius rho). Walking its parent's list forward at c gives the
// running value g = f_{k-1}(c) before every edit k, bit for bit the value the full edit list
// gives there. The field is 1-Lipschitz, so on the region f_{k-1} lies in
// [g - rho - m, g + rho + m] (m: the float error of the field and of the test itself) clamped
// to [-sat, sat], and the edit's distance lies in dc +- rho. An edit whose combine is the exact
// identity for every (value, distance) pair of those ranges is dropped ("drop"); an edit whose
// result does not depend on the running value at all makes every edit before it irrelevant
// ("restart"). Before the first edit of a parent's list the running value is unknown (the
// list may start at a restart), so that edit is tested against the whole range [-sat, sat].
//
// dc: the edit's distance at c; rho: the region's radius (half diagonal + eps);
// f: (lo, hi) bounds of the running value on the region; m: LevelConstants.pruneMargin.
#ifndef BL_CULL_H
#define BL_CULL_H
#include "sdf_ops.h"

// What the walk does with an edit of the parent's list.
#define BL_PRUNE_KEEP 0u     // keep it
#define BL_PRUNE_DROP 1u     // the exact identity on the region: leave it out
#define BL_PRUNE_RESTART 2u  // keep it and drop every edit before it

BL_BEGIN

// Bounds of the running value on the region from its value g at the centre.
BL_FN vec2 runningBounds(float g, float rho, float sat, float m) {
  return vec2(max(g - rho - m, -sat), min(g + rho + m, sat));
}

// The bounds before the first edit of a list: any saturated value.
BL_FN vec2 unknownBounds(float sat) { return vec2(-sat, sat); }

// Every op is exact when the two arguments are at least r apart (e = 0): union
// min(f, d) = f needs d - f >= r, = d needs f - d >= r; subtract max(f, -d) = f needs
// f + d >= r; intersect max(f, d) = f needs f - d >= r. A result that is -sat or +sat for
// every running value (the distance beyond the saturation by r) is a restart too.
BL_FN uint pruneEdit(uint op, float r, float dc, float rho, vec2 f, float sat, float m) {
  if (op == BL_OP_UNION) {
    if (dc - rho - f.y >= r + m) return BL_PRUNE_DROP;     // the shape loses everywhere
    if (f.x - (dc + rho) >= r + m) return BL_PRUNE_RESTART;  // the shape wins everywhere
  } else if (op == BL_OP_SUBTRACT) {
    if (f.x + (dc - rho) >= r + m) return BL_PRUNE_DROP;   // the carved shape is far away
    if (dc + rho <= -(sat + r + m)) return BL_PRUNE_RESTART;  // deep inside it: +sat
  } else {
    if (f.x - (dc + rho) >= r + m) return BL_PRUNE_DROP;   // deep inside the shape
    if (dc - rho >= sat + r + m) return BL_PRUNE_RESTART;  // far outside it: +sat
  }
  return BL_PRUNE_KEEP;
}

// The decision on entry i of a parent's list walked from position `start` (0, or the last
// restart the count variant found), g the running value at the region's centre: the first
// entry is tested against any saturated value (the list may begin at a restart); the entry a
// walk resumes at is that restart, kept untested.
BL_FN uint pruneEntry(uint i, uint start, uint op, float r, float dc, float g, float rho, float sat,
                      float m) {
  if (i == start && start != 0u) return BL_PRUNE_KEEP;
  vec2 f = i == 0u ? unknownBounds(sat) : runningBounds(g, rho, sat, m);
  return pruneEdit(op, r, dc, rho, f, sat, m);
}

// Brick test: a region may contain surface only if the field's interval over it (from
// applyEditInterval, shaders/lib/sdf_ops.h) contains 0. Its ends stay inside the bounds the
// pruning assumed (docs/DESIGN.md), so a pruned list gives the very same interval.
BL_FN bool intervalMayContainSurface(vec2 f, float eps) { return f.x <= eps && f.y >= -eps; }

BL_END
#endif  // BL_CULL_H
