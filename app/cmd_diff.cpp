// cmd_diff.cpp — placeholder until the command is written (returns a clear error).
#include <cstdio>

#include "commands.h"

namespace bl::app {
int cmdDiff(const Args&) {
  std::fprintf(stderr, "bricklayer diff: not built yet\n");
  return 2;
}
}  // namespace bl::app
