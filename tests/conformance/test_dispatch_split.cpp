// Split dispatches (core/passes/dispatch_split.h) build the same atlas: with a tiny
// BuildOptions::dispatchWork every list-walking pass runs as many range dispatches (params.w =
// first item), and the atlas, lists and counts stay byte-identical to the CPU reference.
#include "conformance.h"

#include "core/generate.h"
#include "backends/vulkan/construction.h"
#include "core/passes/pass_list.h"

namespace bl::conformance {
namespace {

// Dispatches of the last GPU build that cover one range of a split pass.
size_t rangeDispatches() {
  const vk::GpuBuild* build = vulkan().lastBuild();
  if (!build) return 0;
  size_t n = 0;
  for (const passes::Pass& p : build->plan.passes) n += p.label.find(" [") != std::string::npos;
  return n;
}

TEST(DispatchSplit, SplitBuildsEqualTheCpuReference) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  int scenes = 0;
  for (uint64_t seed = 1; seed <= 12 && scenes < 3; ++seed) {
    Scene s = randomScene(seed, RandomSceneOptions{.minEdits = 6, .maxEdits = 12, .voxelSize = 0.03});
    for (bool cull : {true, false}) {
      BuildOptions o;
      o.cull = cull;
      o.dispatchWork = 512 * 12 * 8;  // evaluate_bricks: at most 8 bricks per dispatch
      const std::string what = "seed " + std::to_string(seed) + (cull ? " culled" : " no-cull");
      const size_t bricks = expectSameBuild(s, o, what + ", split");
      if (bricks <= 8) break;  // an empty scene (intersections can remove everything)
      EXPECT_GT(rangeDispatches(), bricks / 8) << what << ": the build was not split";
      // Another kernel, same bytes.
      o.evalKernel = EvalKernel::SampleShared;
      expectSameBuild(s, o, what + ", split, sample-shared");
      if (HasFailure()) return;
      scenes += cull;
    }
  }
  EXPECT_EQ(scenes, 3);
}

}  // namespace
}  // namespace bl::conformance
