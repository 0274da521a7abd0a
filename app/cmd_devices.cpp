// cmd_devices.cpp — `bricklayer devices`: the Vulkan devices (and in Windows builds the D3D12
// adapters), their index for --device N, and the one each backend picks by default.
#include <cstdio>
#include <cstring>

#include "app/backend_choice.h"
#include "commands.h"

namespace bl::app {

int cmdDevices(const Args& args) {
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::puts(
          "usage: bricklayer devices\n\n"
          "Lists the Vulkan devices. 'build --backend vulkan --device N' uses device N;\n"
          "without --device the best usable one is chosen (discrete GPU, then any GPU,\n"
          "then the CPU / lavapipe). Windows builds also list the D3D12 adapters\n"
          "('--backend d3d12 --device N', or --device warp for the software adapter).");
      return 0;
    }
    std::fprintf(stderr, "bricklayer devices: unknown argument '%s'\n", a.c_str());
    return 2;
  }
  return printDevices();
}

}  // namespace bl::app
