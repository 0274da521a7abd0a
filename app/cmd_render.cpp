// cmd_render.cpp — placeholder until the command is written (returns a clear error).
#include <cstdio>

#include "commands.h"

namespace bl::app {
int cmdRender(const Args&) {
  std::fprintf(stderr, "bricklayer render: not built yet\n");
  return 2;
}
}  // namespace bl::app
