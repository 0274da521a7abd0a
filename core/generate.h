// generate.h — deterministic scene generators: the benchmark scene and random test scenes.
// Both use their own PRNG (splitmix64) and only correctly rounded arithmetic (+ - * / sqrt,
// round), never std:: distributions or libm trigonometry, so a seed gives the same scene, bit
// for bit, on every platform and compiler. Every scene they make passes parseScene.
#pragma once
#include <cstdint>

#include "scene.h"

namespace bl {

struct DropsOptions {
  uint32_t edits = 1024;  // total edits, the pool included (1..kMaxEdits)
  uint64_t seed = 1;
  double voxelSize = 0.02;
};

// The benchmark scene, of the seed project's "Drops" kind: a wide shallow pool (a flattened
// rounded box) with edits - 1 drops (mostly spheres, some capsules; radius 0.03..0.15) in
// clusters over a region about 4 units wide and 1.5 high, smooth-unioned with blend radii
// 0.05..0.2, and a few smooth subtracts, every length then scaled by 1.7 (generate.cpp's
// kDropsScale; docs/FORMATS.md quotes the scaled sizes). The region does not grow with the edit
// count, so many drops overlap. Brick counts are listed in docs/FORMATS.md (voxel size -> leaf bricks).
Scene dropsScene(const DropsOptions& o);

struct RandomSceneOptions {
  uint32_t minEdits = 1, maxEdits = 12;  // edit count drawn from [minEdits, maxEdits]
  double voxelSize = 0.05;
  double extent = 1.0;  // positions in [-extent, extent]^3; must be in [1e-2, 1e6]
};

// Random scene for culling/conformance tests: all 8 shapes, all 3 ops, hard and smooth, random
// rotations and scales, and often chains of overlapping smooth blends. The first edit is a
// union; sizes are 0.1..0.6 x extent (intersects twice that, so that they keep something); 40%
// of edits are hard (blend 0), the others have blend 0.02..0.3 x extent; about half are placed
// next to the previous edit so that blends chain. minEdits is raised to 1 and maxEdits to
// minEdits (both capped at kMaxEdits) if needed.
Scene randomScene(uint64_t seed, const RandomSceneOptions& o);

}  // namespace bl
