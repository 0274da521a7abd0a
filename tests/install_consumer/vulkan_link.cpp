// Links the installed Vulkan backend (tests/install_consumer/CMakeLists.txt): lists the devices.
#include <bricklayer/backends/vulkan/vulkan_backend.h>

#include <cstdio>

int main() {
  auto devices = bl::vk::listDevices();
  if (!devices) return std::fprintf(stderr, "%s\n", devices.error().c_str()), 2;
  for (const bl::vk::DeviceInfo& d : *devices) std::printf("%u: %s\n", d.index, d.name.c_str());
  return 0;
}
