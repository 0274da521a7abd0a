// grid_walk.h — 3D DDA (Amanatides & Woo): the cells of a regular grid that a ray crosses, in
// order. In double precision: it only picks candidate cells, the march inside a brick is float.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "brick_index.h"

namespace bl::render {

// Visits the cells crossed by o + t * d for t in [tMin, tMax]. Cell k covers
// [k * size, (k + 1) * size) per axis in the ray's coordinates; only cells with 0 <= k < dims
// are visited. visit(const icoord& k, double tEnter, double tExit) returns false to stop.
// A cell at a boundary may be visited when the ray only touches it (rounding); none is skipped
// unless the ray's stretch through it is shorter than rounding.
template <class Visit>
void walkGrid(const dvec3& o, const dvec3& d, double tMin, double tMax, double size,
              const icoord& dims, Visit&& visit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t0 = tMin, t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    double hi = double(dims[a]) * size;
    if (d[a] == 0) {
      if (o[a] < 0 || o[a] >= hi) return;
      continue;
    }
    double inv = 1.0 / d[a];
    double ta = (0 - o[a]) * inv, tb = (hi - o[a]) * inv;
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  if (!(t0 <= t1)) return;

  icoord k, step;
  double tNext[3], tDelta[3];
  for (int a = 0; a < 3; ++a) {
    double p = o[a] + d[a] * t0;
    k[a] = std::clamp<int64_t>(int64_t(std::floor(p / size)), 0, dims[a] - 1);
    if (d[a] == 0) {
      step[a] = 0;
      tNext[a] = kInf;
      tDelta[a] = kInf;
      continue;
    }
    step[a] = d[a] > 0 ? 1 : -1;
    double boundary = double(k[a] + (d[a] > 0 ? 1 : 0)) * size;
    tNext[a] = std::max(t0, (boundary - o[a]) / d[a]);
    tDelta[a] = size / std::fabs(d[a]);
  }
  double t = t0;
  for (;;) {
    int a = tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
    double tExit = std::min(tNext[a], t1);
    if (!visit(static_cast<const icoord&>(k), t, tExit)) return;
    if (tNext[a] >= t1) return;
    k[a] += step[a];
    if (k[a] < 0 || k[a] >= dims[a]) return;
    t = tNext[a];
    tNext[a] += tDelta[a];
  }
}

}  // namespace bl::render
