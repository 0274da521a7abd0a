// main.cpp — `bricklayer COMMAND ...`: dispatch only; each command is in app/cmd_<name>.cpp and
// declares its options on a CommandLine (app/cli.h). The command list below is what
// `bricklayer --help` prints and what README.md's "Commands" block holds (a test compares them).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/did_you_mean.h"
#include "app/version.h"
#include "command_guard.h"
#include "commands.h"

namespace {

struct Command {
  const char* name;
  const char* synopsis;  // the help's left column: "build SCENE"
  const char* about;     // one or more lines, '\n' between them
  int (*run)(const bl::app::Args&);
};

const Command kCommands[] = {
    {"build", "build SCENE", "construct the sparse SDF brick atlas of a scene (writes .brk)",
     bl::app::cmdBuild},
    {"render", "render IN", "render a scene or .brk file to PNG", bl::app::cmdRender},
    {"diff", "diff A B", "compare two .brk atlases sample by sample", bl::app::cmdDiff},
    {"compare", "compare SCENE",
     "build a scene on several backends and diff the atlases bit for bit", bl::app::cmdCompare},
    {"info", "info F.brk", "print what an atlas file holds", bl::app::cmdInfo},
    {"gen", "gen KIND", "generate a scene (e.g. the 'drops' benchmark scene)", bl::app::cmdGen},
    {"devices", "devices", "list the Vulkan devices (for build --backend vulkan --device N)",
     bl::app::cmdDevices},
    {"mesh", "mesh IN", "write the zero level set of a scene or .brk file as a PLY/OBJ mesh",
     bl::app::cmdMesh},
    {"vdb", "vdb IN", "write the field of a scene or .brk file as an OpenVDB level set",
     bl::app::cmdVdb},
    {"bench", "bench SCENE", "time construction at several voxel sizes, culled and not (table)",
     bl::app::cmdBench},
    {"view", "view SCENE",
     "open a window showing the scene ray-traced on the Vulkan device\n"
     "(--backend d3d12: on the D3D12 device, Windows builds)",
     bl::app::cmdView},
};

std::string usage() {
  std::string s =
      "usage: bricklayer COMMAND [ARGS]\n"
      "       bricklayer --version\n"
      "\n"
      "commands:\n";
  for (const Command& c : kCommands) {
    std::string left = std::string("  ") + c.synopsis;
    left.resize(17, ' ');
    for (const char* line = c.about; *line;) {
      const char* end = std::strchr(line, '\n');
      const size_t n = end ? size_t(end - line) : std::strlen(line);
      s += left + std::string(line, n) + "\n";
      left.assign(17, ' ');
      line += n + (end ? 1 : 0);
    }
  }
  s += "\n"
       "Run 'bricklayer COMMAND --help' for a command's options. A SCENE argument may be -\n"
       "(standard input): bricklayer gen drops | bricklayer build - --out drops.brk\n"
       "\n"
       "exit status: 0 success, 1 \"different\" (diff, compare), 2 usage error or bad input,\n"
       "3 the machine cannot (out of memory, a system call refused)\n";
  return s;
}

// "frobnicate" as typed, but one printable line however it was typed.
std::string shownName(const char* s) {
  std::string out;
  for (; *s && out.size() < 60; ++s) out += (*s >= 0x20 && *s < 0x7f) ? *s : '?';
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bl::app;
  // A usage error is one line and a pointer to the help; only --help prints the whole of it.
  if (argc < 2) {
    std::fputs("bricklayer: no command given (see bricklayer --help)\n", stderr);
    return kExitInput;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    std::fputs(usage().c_str(), stdout);
    return kExitOk;
  }
  if (first == "--version" || first == "-V") {
    std::printf("bricklayer %s (%s)\n", kVersion, kGitRevision);
    return kExitOk;
  }
  for (const Command& c : kCommands)
    if (first == c.name)
      return runGuarded(c.name, [&] { return c.run(Args(argv + 2, argv + argc)); });
  std::vector<std::string> names;
  for (const Command& c : kCommands) names.push_back(c.name);
  const std::string near = closestName(first, names);
  const bool option = first.size() > 1 && first[0] == '-';
  std::fprintf(stderr, "bricklayer: unknown %s '%s' (%s)\n", option ? "option" : "command",
               shownName(argv[1]).c_str(),
               near.empty() ? "see bricklayer --help" : ("did you mean " + near + "?").c_str());
  return kExitInput;
}
