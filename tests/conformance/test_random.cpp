// test_random.cpp — random scenes (core/generate.h): GPU and CPU atlases byte-identical,
// culled and --no-cull. Sized for lavapipe on 2 cores (a few seconds per 10 scenes).
#include "conformance.h"
#include <cstdio>

#include "core/generate.h"

namespace bl::conformance {
namespace {

constexpr uint64_t kSeeds = 50;

TEST(RandomScenes, Culled) {
  ValidationScope v;
  size_t bricks = 0;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{.voxelSize = 0.02});
    bricks += expectSameBuild(s, BuildOptions{}, "seed " + std::to_string(seed) + " culled");
    if (HasFailure()) break;
  }
  std::printf("%llu random scenes: %zu leaf bricks in all\n", (unsigned long long)kSeeds, bricks);
  EXPECT_GT(bricks, kSeeds * 100);
}

TEST(RandomScenes, NoCull) {
  ValidationScope v;
  BuildOptions o;
  o.cull = false;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{.voxelSize = 0.03});
    expectSameBuild(s, o, "seed " + std::to_string(seed) + " no-cull");
    if (HasFailure()) break;
  }
}

TEST(RandomScenes, ManyEditsSixteenBit) {
  ValidationScope v;
  BuildOptions o;
  o.quantBits = 16;
  for (uint64_t seed = 100; seed < 110; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{.minEdits = 20, .maxEdits = 40, .voxelSize = 0.04});
    expectSameBuild(s, o, "seed " + std::to_string(seed) + ", 20-40 edits, 16-bit");
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace bl::conformance
