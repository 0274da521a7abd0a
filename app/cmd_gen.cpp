// cmd_gen.cpp — placeholder until the command is written (returns a clear error).
#include <cstdio>

#include "commands.h"

namespace bl::app {
int cmdGen(const Args&) {
  std::fprintf(stderr, "bricklayer gen: not built yet\n");
  return 2;
}
}  // namespace bl::app
