#include "backend_choice.h"

#include <cstdio>
#include <cstdlib>

#include "core/passes/capacity.h"

#ifdef BL_HAVE_VULKAN
#include "backends/vulkan/vulkan_backend.h"
#endif
#ifdef BL_HAVE_VULKAN_PRESENTER
#include "backends/vulkan/window_presenter.h"
#endif
#ifdef BL_HAVE_D3D12_PRESENTER
#include "backends/d3d12/window_presenter.h"
#endif
#ifdef BL_HAVE_D3D12
#include "backends/d3d12/adapter.h"
#include "backends/d3d12/d3d12_backend.h"
#endif

namespace bl::app {

BackendChoice readBackendChoice(ArgReader& r, bool allowD3d12) {
  BackendChoice c;
  if (auto b = r.value("--backend")) {
    const bool known =
        *b == "auto" || *b == "cpu" || *b == "vulkan" || (allowD3d12 && *b == "d3d12");
    if (!known)
      r.setError(std::string("--backend must be ") +
                 (allowD3d12 ? "auto, cpu, vulkan or d3d12" : "auto, cpu or vulkan") + " (got '" +
                 *b + "')");
    c.name = *b;
  }
  if (auto d = r.value("--device")) {
    char* end = nullptr;
    const unsigned long n = std::strtoul(d->c_str(), &end, 10);
    if (*d == "warp" && allowD3d12)
      c.warp = true;
    else if (!d->empty() && *end == '\0' && (*d)[0] >= '0' && (*d)[0] <= '9' && n < 1000000)
      c.device = int(n);
    else
      r.setError("--device must be a device index" + std::string(allowD3d12 ? " or warp" : "") +
                 " (got '" + *d + "')");
  }
  c.validation = r.flag("--validation");
  if (auto m = r.count("--gpu-memory")) {
    if (*m == 0) r.setError("--gpu-memory must be > 0 bytes");
    c.gpuMemory = *m;
  }
  if (c.warp && c.name != "d3d12" && c.name != "auto")
    r.setError("--device warp is D3D12's software adapter: use it with --backend d3d12");
  return c;
}

void applyBudgets(BuildOptions& options, const ConstructionBackend& backend,
                  std::optional<uint64_t> brickBudget, std::optional<uint64_t> listBudget) {
  const bool gpu = backend.name() != "cpu";
  if (brickBudget)
    options.brickBudget = *brickBudget;
  else if (gpu)
    options.brickBudget = passes::kNoBudget;
  if (listBudget)
    options.listBudget = *listBudget;
  else if (gpu)
    options.listBudget = passes::kNoBudget;
}

bool backendCompiledIn(const std::string& name) {
  if (name == "cpu") return true;
#ifdef BL_HAVE_VULKAN
  if (name == "vulkan") return true;
#endif
#ifdef BL_HAVE_D3D12
  if (name == "d3d12") return true;
#endif
  return false;
}

std::string notCompiledInError(const std::string& name) {
  if (name == "d3d12")
    return "this build has no D3D12 backend (D3D12 is built for Windows only: see docs/WINDOWS.md)";
  if (name == "vulkan") return "this build has no Vulkan backend";
  return "unknown backend '" + name + "' (cpu, vulkan or d3d12)";
}

Result<std::unique_ptr<ConstructionBackend>> makeBackend(const BackendChoice& choice) {
  if (choice.name == "cpu") return makeCpuBackend();
  if (choice.name != "auto" && !backendCompiledIn(choice.name))
    return Error{notCompiledInError(choice.name)};
  // --device warp names D3D12's software adapter: never a silent fallback to another backend.
  if (choice.warp && !backendCompiledIn("d3d12"))
    return Error{"--device warp: " + notCompiledInError("d3d12")};
  if (choice.warp && choice.name == "vulkan")
    return Error{"--device warp is D3D12's software adapter: use it with --backend d3d12"};
#ifdef BL_HAVE_VULKAN
  if ((choice.name == "vulkan" || choice.name == "auto") && !choice.warp) {
    vk::VulkanOptions o;
    o.deviceIndex = choice.device;
    o.validation = choice.validation;
    o.memoryLimitBytes = choice.gpuMemory;
    auto v = vk::makeVulkanBackend(o);
    if (v) return std::move(*v);
    if (choice.name == "vulkan") return v.failure();
  }
#endif
#ifdef BL_HAVE_D3D12
  if (choice.name == "d3d12" || choice.name == "auto") {
    d3d12::D3d12Options o;
    o.deviceIndex = choice.device;
    o.warp = choice.warp;
    o.validation = choice.validation;
    o.memoryLimitBytes = choice.gpuMemory;
    auto d = d3d12::makeD3d12Backend(o);
    if (d) return std::move(*d);
    if (choice.name == "d3d12") return d.failure();
  }
#endif
  return makeCpuBackend();  // auto: no usable GPU backend
}

Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(const BackendChoice& choice,
                                                             GLFWwindow* window, bool vsync) {
#ifdef BL_HAVE_VIEWER
  // auto: Vulkan first, as makeBackend.
#ifdef BL_HAVE_VULKAN_PRESENTER
  if (choice.name != "d3d12" && !choice.warp)
    return vk::makeWindowPresenter(window, {.deviceIndex = choice.device,
                                            .validation = choice.validation,
                                            .memoryLimitBytes = choice.gpuMemory,
                                            .vsync = vsync});
#endif
#ifdef BL_HAVE_D3D12_PRESENTER
  if (choice.name != "vulkan")
    return d3d12::makeWindowPresenter(window, {.deviceIndex = choice.device,
                                               .warp = choice.warp,
                                               .validation = choice.validation,
                                               .memoryLimitBytes = choice.gpuMemory,
                                               .vsync = vsync});
#endif
  return Error{"the viewer of this build has no " +
               std::string(choice.name == "d3d12" || choice.warp ? "D3D12" : "Vulkan") +
               " window presenter"};
#else
  (void)choice, (void)window, (void)vsync;
  return Error{"this build has no viewer"};
#endif
}

int printDevices() {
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
