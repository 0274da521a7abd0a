// cmd_vdb.cpp — `bricklayer vdb SCENE.json|F.brk --out F.vdb`: the field as an OpenVDB level
// set (core/vdb/vdb_export.h), for Houdini, Blender's volume objects or OpenVDB's own tools.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/atlas_input.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "core/vdb/vdb_export.h"

namespace bl::app {
namespace {
const char* kHelp =
    "usage: bricklayer vdb SCENE.json|F.brk --out F.vdb [options]\n"
    "\n"
    "Writes the leaf bricks' samples as an OpenVDB narrow-band level set: a FloatGrid named\n"
    "'surface' (class level set, voxel size and origin of the grid, background = the band),\n"
    "inside flood-filled negative. A scene is built first (as 'bricklayer build' does); a .brk\n"
    "file is read. Needs a build with OpenVDB (Debian: libopenvdb-dev).\n"
    "\n"
    "options:\n"
    "  --out F.vdb        the file to write (required)\n"
    "  --backend B        build a scene on: cpu | vulkan | d3d12 | auto (default auto)\n"
    "  --device N         GPU device index (see 'bricklayer devices')\n"
    "  --validation       enable the Vulkan validation layer / the D3D12 debug layer\n"
    "  --voxel-size V     override the scene's voxel_size (scene files only)\n"
    "  --threads N        CPU threads, 1..1024 (default: all cores)\n"
    "  --max-memory N     CPU backend: the most memory (bytes) the build may take, checked\n"
    "                     before it starts, as 'bricklayer build' does\n"
    "  --json             print one JSON object on stdout instead of the summary\n"
    "  --quiet            no progress output\n"
    "\n"
    "exit status: 0 success, 2 error (bad arguments, unreadable input, unwritable output,\n"
    "a build without OpenVDB), 3 the machine cannot (its memory, a GPU that stopped)\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "bricklayer vdb: %s\n", message.c_str());
  return 2;
}
}  // namespace

int cmdVdb(const Args& args) {
  ArgReader r("vdb", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const ExportArgs a = readExportArgs(r, "vdb", "F.vdb");
  if (!a.ok) return r.fail();
  const bool json = a.json, quiet = a.quiet;
  const auto out = &a.out;
  if (out->size() < 4 || out->compare(out->size() - 4, 4, ".vdb") != 0)
    return fail(*out + ": the extension must be .vdb");
  if (!vdb::available()) return fail(vdb::writeLevelSet(*out, BrickAtlas{}).error());
  const std::string& input = a.input;
  const bool progress = !quiet && !json && isatty(2);
  if (progress && !isAtlasPath(input)) std::fputs("vdb: building the atlas\r", stderr);
  auto loaded = loadAtlasInput(input, a.choice, a.voxelSize, a.threads, a.maxMemory);
  if (!loaded) return failCommand("vdb", loaded.failure());
  if (progress) std::fputs("vdb: writing             \r", stderr);
  auto t0 = std::chrono::steady_clock::now();
  Status w = vdb::writeLevelSet(*out, loaded->atlas);
  if (progress) std::fprintf(stderr, "%40s\r", "");
  if (!w) return fail(w.error());
  const double writeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto probe = vdb::probeLevelSet(*out);
  if (!probe) return fail(probe.error());
  if (json) {
    nlohmann::json j = {{"input", input},
                        {"out", *out},
                        {"backend", loaded->backend},
                        {"bricks", loaded->atlas.brickCount()},
                        {"grid", "surface"},
                        {"grid_class", probe->gridClass},
                        {"voxel_size", probe->voxelSize},
                        {"background", probe->background},
                        {"active_voxels", probe->activeVoxels},
                        {"color_grid", probe->hasColor},
                        {"load_ms", loaded->loadMs},
                        {"write_ms", writeMs}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf(
        "%s: %zu bricks -> %s: grid 'surface' (%s), voxel size %g, background %g, "
        "%llu active voxels%s\n",
        input.c_str(), loaded->atlas.brickCount(), out->c_str(), probe->gridClass.c_str(),
        probe->voxelSize, probe->background, (unsigned long long)probe->activeVoxels,
        probe->hasColor ? ", and grid 'color'" : "");
    std::printf("times: %s %.1f ms, write %.1f ms\n", isAtlasPath(input) ? "read" : "build",
                loaded->loadMs, writeMs);
  }
  return 0;
}

}  // namespace bl::app
