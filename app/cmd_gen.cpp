// cmd_gen.cpp — `bricklayer gen drops|random [options]`: prints a generated scene as JSON.
#include <cstdio>
#include <string>

#include "app/cli.h"
#include "commands.h"
#include "core/generate.h"
#include "core/scene_json.h"

namespace bl::app {

int cmdGen(const Args& args) {
  CommandLine cl(
      "gen", "drops|random [options]",
      "Prints a generated scene (JSON, docs/FORMATS.md) on stdout. The same options give the\n"
      "same scene on every platform.\n"
      "\n"
      "  drops     the benchmark scene: a pool and many overlapping smooth-blended drops\n"
      "            (--edits, --seed, --voxel-size)\n"
      "  random    a random test scene: all shapes and ops, hard and smooth\n"
      "            (--seed, --max-edits)");
  const auto& edits =
      cl.count("--edits", "N", "drops: edits in all, the pool included (1..65535, default 1024)", 1,
               kMaxEdits);
  const auto& seed = cl.count("--seed", "S", "random seed (default 1)");
  const auto& voxel = voxelSizeOption(cl, "drops: the scene's voxel_size (default 0.02)");
  const auto& maxEdits =
      cl.count("--max-edits", "N", "random: most edits (1..65535, default 12)", 1, kMaxEdits);
  const auto& rest = cl.positionals("KIND", "drops or random");
  if (auto exit = cl.parse(args)) return *exit;
  if (rest.empty())
    cl.setError("needs a kind: drops or random (see bricklayer gen --help)");
  else if (rest.size() > 1)
    cl.setError("unexpected argument '" + rest[1] + "'");
  else if (rest[0] != "drops" && rest[0] != "random")
    cl.setError("unknown kind '" + rest[0] + "' (expected drops or random)");
  if (cl.failed()) return cl.fail();
  const bool drops = rest[0] == "drops";
  if (drops && maxEdits) cl.setError("--max-edits is an option of 'gen random'");
  if (!drops && edits)
    cl.setError("--edits is an option of 'gen drops' (random takes --max-edits)");
  if (!drops && voxel) cl.setError("--voxel-size is an option of 'gen drops'");
  if (cl.failed()) return cl.fail();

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
