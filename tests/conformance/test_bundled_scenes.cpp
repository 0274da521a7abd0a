// The bundled scenes (scenes/*.json) and the drops benchmark scene: GPU == CPU byte for byte,
// culled and --no-cull, validation layer on.
#include <filesystem>

#include "conformance.h"
#include "core/generate.h"
#include "core/scene_json.h"

namespace bl::conformance {

TEST(Bundled, EverySceneFileIsByteIdentical) {
  ValidationScope scope;
  for (const auto& [name, scene] : bundledSceneFiles()) {
    for (bool cull : {true, false}) {
      BuildOptions o;
      o.cull = cull;
      // --no-cull evaluates every edit everywhere: coarser voxels keep lavapipe's time low.
      if (!cull) o.voxelSize = scene.voxelSize * 2;
      size_t bricks = expectSameBuild(scene, o, name + (cull ? "" : " --no-cull"));
      EXPECT_GT(bricks, 100u) << name;
    }
  }
}

TEST(Bundled, DropsBenchmarkSceneIsByteIdentical) {
  ValidationScope scope;
  DropsOptions d;
  d.edits = 1024;
  Scene s = dropsScene(d);
  BuildOptions o;
  o.voxelSize = 0.05;  // ~4K leaf bricks, the first row of the seed's table
  EXPECT_GT(expectSameBuild(s, o, "drops 1024 edits"), 3000u);
}

}  // namespace bl::conformance
