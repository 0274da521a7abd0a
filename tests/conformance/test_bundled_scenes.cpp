// The bundled scenes (scenes/*.json) and the drops benchmark scene: GPU == CPU byte for byte,
// culled and --no-cull, validation layer on.
#include <filesystem>

#include "conformance.h"
#include "core/generate.h"
#include "core/scene_json.h"

namespace bl::conformance {

TEST(Bundled, EverySceneFileIsByteIdentical) {
  ValidationScope scope;
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(BL_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    auto scene = loadScene(entry.path().string());
    ASSERT_TRUE(scene.ok()) << scene.error();
    for (bool cull : {true, false}) {
      BuildOptions o;
      o.cull = cull;
      // --no-cull evaluates every edit everywhere: coarser voxels keep lavapipe's time low.
      if (!cull) o.voxelSize = scene->voxelSize * 2;
      size_t bricks = expectSameBuild(*scene, o, entry.path().filename().string() + (cull ? "" : " --no-cull"));
      EXPECT_GT(bricks, 100u) << entry.path();
    }
    ++files;
  }
  EXPECT_GE(files, 3u);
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
