// Builds a scene's brick atlas with the CPU reference and prints its leaf brick count.
// usage: consumer SCENE.json [EXPECTED_BRICKS]   (exit 1 when the count is not EXPECTED_BRICKS)
#include <bricklayer/core/backend.h>     // ConstructionBackend, makeCpuBackend
#include <bricklayer/core/scene_json.h>  // loadScene, parseScene

#include <cstdio>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: consumer SCENE.json [EXPECTED_BRICKS]\n", stderr);
    return 2;
  }
  bl::Result<bl::Scene> scene = bl::loadScene(argv[1]);  // errors are values, not exceptions
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 2;
  }
  bl::BuildOptions options;  // the defaults of `bricklayer build --backend cpu`
  std::unique_ptr<bl::ConstructionBackend> cpu = bl::makeCpuBackend();
  bl::Result<bl::BuildOutput> built = cpu->build(*scene, options, /*progress=*/{});
  if (!built) {
    std::fprintf(stderr, "%s\n", built.error().c_str());
    return 2;
  }
  const bl::BrickAtlas& atlas = built->atlas;  // the leaf bricks: 8^3 samples each
  std::printf("%s: %zu leaf bricks at level %u\n", argv[1], atlas.brickCount(),
              built->grid.leafLevel);
  if (argc > 2 && std::stoull(argv[2]) != atlas.brickCount()) {
    std::fprintf(stderr, "expected %s leaf bricks\n", argv[2]);
    return 1;
  }
  return 0;
}
