// cmd_vdb.cpp — `bricklayer vdb SCENE.json|F.brk --out F.vdb`: the field as an OpenVDB level
// set (core/vdb/vdb_export.h), for Houdini, Blender's volume objects or OpenVDB's own tools.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/atlas_input.h"
#include "app/commands.h"
#include "core/plural.h"
#include "core/vdb/vdb_export.h"

namespace bl::app {
int cmdVdb(const Args& args) {
  CommandLine cl(
      "vdb", "SCENE.json|F.brk --out F.vdb [options]",
      "Writes the leaf bricks' samples as an OpenVDB narrow-band level set: a FloatGrid named\n"
      "'surface' (class level set, voxel size and origin of the grid, background = the band),\n"
      "inside flood-filled negative. A scene is built first (as 'bricklayer build' does); a .brk\n"
      "file is read. Needs a build with OpenVDB (Debian: libopenvdb-dev).");
  ExportArgs a;
  exportOptions(cl, a, "F.vdb", "the file to write (required)");
  cl.footer(
      "exit status: 0 success, 2 error (bad arguments, unreadable input, unwritable output,\n"
      "a build without OpenVDB), 3 the machine cannot (its memory, a GPU that stopped)\n");
  if (auto exit = cl.parse(args)) return *exit;
  const bool json = a.json, quiet = a.quiet;
  const auto out = &a.out;
  if (out->size() < 4 || out->compare(out->size() - 4, 4, ".vdb") != 0)
    return failInput("vdb", *out + ": the extension must be .vdb");
  if (!vdb::available()) return failInput("vdb", vdb::writeLevelSet(*out, BrickAtlas{}).error());
  const std::string& input = a.input;
  const bool progress = !quiet && !json && isatty(2);
  if (progress && !isAtlasPath(input)) std::fputs("vdb: building the atlas\r", stderr);
  auto loaded = loadAtlasInput(input, a.choice, a.voxelSize, a.threads, a.maxMemory);
  if (!loaded) return failCommand("vdb", loaded.failure());
  if (progress) std::fputs("vdb: writing             \r", stderr);
  auto t0 = std::chrono::steady_clock::now();
  Status w = vdb::writeLevelSet(*out, loaded->atlas);
  if (progress) std::fprintf(stderr, "%40s\r", "");
  if (!w) return failInput("vdb", w.error());
  const double writeMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto probe = vdb::probeLevelSet(*out);
  if (!probe) return failInput("vdb", probe.error());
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
    std::printf("%s\n", (a.pretty ? j.dump(2) : j.dump()).c_str());
  } else {
    std::printf(
        "%s: %s -> %s: grid 'surface' (%s), voxel size %g, background %g, "
        "%s%s\n",
        input.c_str(), plural(loaded->atlas.brickCount(), "brick").c_str(), out->c_str(),
        probe->gridClass.c_str(), probe->voxelSize, probe->background,
        plural(probe->activeVoxels, "active voxel").c_str(),
        probe->hasColor ? ", and grid 'color'" : "");
    std::printf("times: %s %.1f ms, write %.1f ms\n", isAtlasPath(input) ? "read" : "build",
                loaded->loadMs, writeMs);
  }
  return 0;
}

}  // namespace bl::app
