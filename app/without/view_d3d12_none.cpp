// view_d3d12_none.cpp — `bricklayer view --backend d3d12` in a build without D3D12 (every
// non-Windows build): app/CMakeLists.txt compiles this file instead of app/cmd_view_d3d12.cpp.
#include <cstdio>

#include "app/backend_choice.h"
#include "app/commands.h"

namespace bl::app {

int cmdViewD3d12(const Args&) {
  std::fprintf(stderr, "bricklayer view: %s\n", notCompiledInError("d3d12").c_str());
  return 2;
}

}  // namespace bl::app
