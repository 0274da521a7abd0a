// cmd_devices.cpp — `bricklayer devices`: the Vulkan devices (and in Windows builds the D3D12
// adapters), their index for --device N, and the one each backend picks by default.
#include <cstdio>
#include <cstring>

#include "commands.h"
#ifdef BL_HAVE_VULKAN
#include "backends/vulkan/vulkan_backend.h"
#endif
#ifdef BL_HAVE_D3D12
#include "backends/d3d12/adapter.h"
#include "backends/d3d12/layout.h"
#endif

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
#ifdef BL_HAVE_D3D12
  if (auto adapters = d3d12::listAdapters(); !adapters) {
    std::fprintf(stderr, "bricklayer devices: D3D12: %s\n", adapters.error().c_str());
  } else {
    auto best = d3d12::chooseAdapter(*adapters, -1);
    std::puts("D3D12 adapters:");
    for (size_t i = 0; i < adapters->size(); ++i) {
      const d3d12::AdapterCandidate& a = (*adapters)[i];
      std::printf("%zu%s %s, %.0f MiB dedicated%s%s\n", i,
                  best.ok() && *best == i ? ": (default)" : ":", a.name.c_str(),
                  double(a.dedicatedVideoMemory) / double(1 << 20), a.software ? ", software" : "",
                  a.d3d12 ? "" : ", no D3D12");
    }
    std::puts("warp: the WARP software adapter (--device warp)\nVulkan devices:");
  }
#endif
#ifdef BL_HAVE_VULKAN
  auto devices = vk::listDevices();
  if (!devices) {
    std::fprintf(stderr, "bricklayer devices: %s\n", devices.error().c_str());
    return 2;
  }
  if (devices->empty()) {
    std::puts("no Vulkan devices (install mesa-vulkan-drivers for lavapipe)");
    return 0;
  }
  auto best = vk::defaultDeviceIndex();
  for (const vk::DeviceInfo& d : *devices) {
    std::printf("%u%s %s [%s] Vulkan %u.%u.%u, driver %s%s%s\n", d.index,
                best.ok() && *best == d.index ? ": (default)" : ":", d.name.c_str(), d.type.c_str(),
                (d.apiVersion >> 22) & 0x7f, (d.apiVersion >> 12) & 0x3ff, d.apiVersion & 0xfff,
                d.driver.c_str(), d.rayQuery ? ", ray query" : "",
                d.rayTracingPipeline ? ", ray tracing pipeline" : "");
  }
  if (!best) std::printf("none is usable for construction: %s\n", best.error().c_str());
  return 0;
#else
  std::fputs("bricklayer devices: this build has no Vulkan backend (BL_WITH_VULKAN=OFF)\n", stderr);
  return 2;
#endif
}

}  // namespace bl::app
