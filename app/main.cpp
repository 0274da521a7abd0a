// main.cpp — `bricklayer COMMAND ...`: dispatch only; each command is in app/cmd_<name>.cpp.
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>

#include "command_guard.h"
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
    "Run 'bricklayer COMMAND --help' for a command's options.\n"
    "\n"
    "exit status: 0 success, 1 \"different\" (diff, compare), 2 usage error or bad input,\n"
    "3 the machine cannot (out of memory, a system call refused)\n";

// "frobnicate" as typed, but one printable line however it was typed.
std::string shownName(const char* s) {
  std::string out;
  for (; *s && out.size() < 60; ++s) out += (*s >= 0x20 && *s < 0x7f) ? *s : '?';
  return out;
}

using Command = int (*)(const bl::app::Args&);

Command findCommand(const char* name) {
  static const std::pair<const char*, Command> kCommands[] = {
      {"build", bl::app::cmdBuild},
      {"render", bl::app::cmdRender},
      {"diff", bl::app::cmdDiff},
      {"compare", bl::app::cmdCompare},
      {"info", bl::app::cmdInfo},
      {"gen", bl::app::cmdGen},
      {"devices", bl::app::cmdDevices},
      {"bench", bl::app::cmdBench},
      {"mesh", bl::app::cmdMesh},
      {"vdb", bl::app::cmdVdb},
      {"view", bl::app::cmdView},
  };
  for (const auto& [n, fn] : kCommands)
    if (!std::strcmp(n, name)) return fn;
  return nullptr;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace bl::app;
  // A usage error is one line and a pointer to the help; only --help prints the whole of it.
  if (argc < 2) {
    std::fputs("bricklayer: no command given (see bricklayer --help)\n", stderr);
    return kExitInput;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  const char* name = argv[1];
  const Command command = findCommand(name);
  if (!command) {
    std::fprintf(stderr, "bricklayer: unknown command '%s' (see bricklayer --help)\n",
                 shownName(name).c_str());
    return kExitInput;
  }
  return runGuarded(name, [&] { return command(Args(argv + 2, argv + argc)); });
}
