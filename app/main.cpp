// main.cpp — `bricklayer COMMAND ...`: dispatch only; each command is in app/cmd_<name>.cpp.
#include <cstdio>
#include <cstring>

#include "commands.h"

namespace {
const char* kUsage =
    "usage: bricklayer COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  build SCENE    construct the sparse SDF brick atlas of a scene (writes .brk)\n"
    "  render IN      render a scene or .brk file to PNG\n"
    "  diff A B       compare two .brk atlases sample by sample\n"
    "  compare SCENE  build a scene on several backends and diff the atlases bit for bit\n"
    "  info F.brk     print what an atlas file holds\n"
    "  gen KIND       generate a scene (e.g. the 'drops' benchmark scene)\n"
    "  devices        list the Vulkan devices (for build --backend vulkan --device N)\n"
    "  mesh IN        write the zero level set of a scene or .brk file as a PLY/OBJ mesh\n"
    "  vdb IN         write the field of a scene or .brk file as an OpenVDB level set\n"
    "  bench SCENE    time construction at several voxel sizes, culled and not (table)\n"
    "  view SCENE     open a window showing the scene ray-traced on the Vulkan device\n"
    "                 (--backend d3d12: on the D3D12 device, Windows builds)\n"
    "\n"
    "Run 'bricklayer COMMAND --help' for a command's options.\n";
}

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  bl::app::Args args(argv + 2, argv + argc);
  const char* cmd = argv[1];
  if (!std::strcmp(cmd, "build")) return bl::app::cmdBuild(args);
  if (!std::strcmp(cmd, "render")) return bl::app::cmdRender(args);
  if (!std::strcmp(cmd, "diff")) return bl::app::cmdDiff(args);
  if (!std::strcmp(cmd, "compare")) return bl::app::cmdCompare(args);
  if (!std::strcmp(cmd, "info")) return bl::app::cmdInfo(args);
  if (!std::strcmp(cmd, "gen")) return bl::app::cmdGen(args);
  if (!std::strcmp(cmd, "devices")) return bl::app::cmdDevices(args);
  if (!std::strcmp(cmd, "bench")) return bl::app::cmdBench(args);
  if (!std::strcmp(cmd, "mesh")) return bl::app::cmdMesh(args);
  if (!std::strcmp(cmd, "vdb")) return bl::app::cmdVdb(args);
  if (!std::strcmp(cmd, "view")) {
    // `view --backend d3d12` is the D3D12 viewer (Windows builds); every other view is Vulkan's.
    for (size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == "--backend" && args[i + 1] == "d3d12") return bl::app::cmdViewD3d12(args);
    return bl::app::cmdView(args);
  }
  std::fprintf(stderr, "bricklayer: unknown command '%s'\n%s", cmd, kUsage);
  return 2;
}
