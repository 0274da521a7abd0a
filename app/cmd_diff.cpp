// cmd_diff.cpp — `bricklayer diff A.brk B.brk`: compares two atlases (core/atlas_diff.h).
// Exit 0 identical, 1 different, 2 usage error or unreadable file.
#include <cstdio>

#include "cli_args.h"
#include "commands.h"
#include "core/atlas_diff.h"
#include "core/atlas_file.h"

namespace bl::app {
namespace {
const char* kHelp =
    "usage: bricklayer diff A.brk B.brk [--json] [--max-listed N]\n"
    "\n"
    "Compares two atlases: header fields, bricks only in A / only in B (matched by\n"
    "coordinate), brick order, and every sample of the bricks in both (only when the\n"
    "headers agree). Prints the number of differing samples, the largest difference in\n"
    "LSB and the first differences.\n"
    "\n"
    "options:\n"
    "  --json            print one JSON object instead of text\n"
    "  --max-listed N    list at most N bricks / differences of each kind (default 10)\n"
    "\n"
    "exit status: 0 identical, 1 different (including only the brick order), 2 error\n";
}  // namespace

int cmdDiff(const Args& args) {
  ArgReader r("diff", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  bool json = r.flag("--json");
  auto maxListed = r.count("--max-listed");
  auto files = r.positionals();
  if (!r.failed() && files.size() != 2)
    r.setError("expected two .brk files, got " + std::to_string(files.size()) +
               " (see bricklayer diff --help)");
  if (r.failed()) return r.fail();

  auto a = readAtlas(files[0]);
  if (!a) {
    std::fprintf(stderr, "bricklayer diff: %s\n", a.error().c_str());
    return 2;
  }
  auto b = readAtlas(files[1]);
  if (!b) {
    std::fprintf(stderr, "bricklayer diff: %s\n", b.error().c_str());
    return 2;
  }
  AtlasDiff d = diffAtlases(*a, *b, maxListed ? size_t(*maxListed) : 10);
  if (json)
    std::printf("%s\n", diffToJson(d).c_str());
  else
    std::printf("A: %s\nB: %s\n%s", files[0].c_str(), files[1].c_str(), diffToText(d).c_str());
  return d.identical() ? 0 : 1;
}

}  // namespace bl::app
