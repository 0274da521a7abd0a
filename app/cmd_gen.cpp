// cmd_gen.cpp — `bricklayer gen drops|random [options]`: prints a generated scene as JSON.
#include <cstdio>
#include <string>
#include <utility>

#include "cli_args.h"
#include "commands.h"
#include "core/generate.h"
#include "core/scene_json.h"

namespace bl::app {

namespace {
const char* kUsage =
    "usage: bricklayer gen drops [--edits N] [--seed S] [--voxel-size V]\n"
    "       bricklayer gen random [--seed S] [--max-edits N]\n"
    "\n"
    "Prints a generated scene (JSON, docs/FORMATS.md) on stdout. The same options give the\n"
    "same scene on every platform.\n"
    "\n"
    "  drops     the benchmark scene: a pool and many overlapping smooth-blended drops\n"
    "    --edits N        edits in all, the pool included (1..65535, default 1024)\n"
    "    --seed S         random seed (default 1)\n"
    "    --voxel-size V   the scene's voxel_size (> 0, default 0.02)\n"
    "  random    a random test scene: all shapes and ops, hard and smooth\n"
    "    --seed S         random seed (default 1)\n"
    "    --max-edits N    most edits (1..65535, default 12)\n";
}  // namespace

int cmdGen(const Args& args) {
  ArgReader reader("gen", args);
  if (reader.flag("--help") || reader.flag("-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  auto edits = reader.count("--edits");
  auto seed = reader.count("--seed");
  auto voxel = readVoxelSize(reader);
  auto maxEdits = reader.count("--max-edits");
  auto rest = reader.positionals();
  if (reader.failed()) return reader.fail();
  if (rest.empty())
    reader.setError("needs a kind: drops or random (see bricklayer gen --help)");
  else if (rest.size() > 1)
    reader.setError("unexpected argument '" + rest[1] + "'");
  else if (rest[0] != "drops" && rest[0] != "random")
    reader.setError("unknown kind '" + rest[0] + "' (expected drops or random)");
  if (reader.failed()) return reader.fail();
  const bool drops = rest[0] == "drops";
  if (drops && maxEdits) reader.setError("--max-edits is an option of 'gen random'");
  if (!drops && edits)
    reader.setError("--edits is an option of 'gen drops' (random takes --max-edits)");
  if (!drops && voxel) reader.setError("--voxel-size is an option of 'gen drops'");
  for (auto [name, n] : {std::pair{"--edits", edits}, std::pair{"--max-edits", maxEdits}})
    if (n && (*n < 1 || *n > kMaxEdits))
      reader.setError(std::string(name) + ": must be in 1..65535 (got " + std::to_string(*n) + ")");
  if (reader.failed()) return reader.fail();

  Scene scene;
  if (drops) {
    DropsOptions o;
    if (edits) o.edits = uint32_t(*edits);
    if (seed) o.seed = *seed;
    if (voxel) o.voxelSize = *voxel;
    scene = dropsScene(o);
  } else {
    RandomSceneOptions o;
    if (maxEdits) o.maxEdits = uint32_t(*maxEdits);
    scene = randomScene(seed ? *seed : 1, o);
  }
  std::fputs(sceneToJson(scene).c_str(), stdout);
  return 0;
}

}  // namespace bl::app
