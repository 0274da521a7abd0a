// cmd_diff.cpp — `bricklayer diff A.brk B.brk`: compares two atlases (core/atlas_diff.h).
// Exit 0 identical, 1 different, 2 usage error or unreadable file.
#include <cstdio>

#include "app/cli.h"
#include "commands.h"
#include "core/atlas_diff.h"
#include "core/atlas_file.h"

namespace bl::app {

int cmdDiff(const Args& args) {
  CommandLine cl(
      "diff", "A.brk B.brk [options]",
      "Compares two atlases: header fields, bricks only in A / only in B (matched by\n"
      "coordinate), brick order, and every sample of the bricks in both (only when the\n"
      "headers agree). Prints the number of differing samples, the largest difference in\n"
      "LSB and the first differences.");
  const JsonFlags json = jsonOptions(cl);
  const auto& maxListed = cl.count("--max-listed", "N",
                                   "list at most N bricks / differences of each kind (default 10)");
  const auto& files = cl.positionals("FILES", "the two .brk files");
  cl.footer("exit status: 0 identical, 1 different (including only the brick order), 2 error\n");
  if (auto exit = cl.parse(args)) return *exit;
  if (files.size() != 2)
    cl.setError("expected two .brk files, got " + std::to_string(files.size()) +
                " (see bricklayer diff --help)");
  if (cl.failed()) return cl.fail();

  auto a = readAtlas(files[0]);
  if (!a) return failInput("diff", a.error());
  auto b = readAtlas(files[1]);
  if (!b) return failInput("diff", b.error());
  AtlasDiff d = diffAtlases(*a, *b, maxListed ? size_t(*maxListed) : 10);
  if (json.json)
    std::printf("%s\n", json.dump(diffToJson(d)).c_str());
  else
    std::printf("A: %s\nB: %s\n%s", files[0].c_str(), files[1].c_str(), diffToText(d).c_str());
  return d.identical() ? 0 : 1;
}

}  // namespace bl::app
