// cmd_info.cpp — placeholder until the command is written (returns a clear error).
#include <cstdio>

#include "commands.h"

namespace bl::app {
int cmdInfo(const Args&) {
  std::fprintf(stderr, "bricklayer info: not built yet\n");
  return 2;
}
}  // namespace bl::app
