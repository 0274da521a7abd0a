// viewer_none.cpp — `bricklayer view` in a build without the viewer (BL_WITH_VIEWER=OFF or no
// GLFW): app/CMakeLists.txt compiles this file instead of app/viewer/.
#include <cstdio>

#include "app/viewer/viewer.h"

namespace bl::app::viewer {

int run(const ViewerOptions&) {
  std::fputs(
      "bricklayer view: this build has no viewer (configure with GLFW: libglfw3-dev, and "
      "-DBL_WITH_VIEWER=ON)\n",
      stderr);
  return 2;
}

}  // namespace bl::app::viewer
