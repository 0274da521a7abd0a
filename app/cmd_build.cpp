// cmd_build.cpp — placeholder, replaced next.
#include <cstdio>

#include "commands.h"

namespace bl::app {
int cmdBuild(const Args&) {
  std::fprintf(stderr, "bricklayer build: not built yet\n");
  return 2;
}
}  // namespace bl::app
