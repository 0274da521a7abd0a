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

void backendOptions(CommandLine& cl, BackendChoice& c, bool allowD3d12, bool withBackend) {
  const auto& backend =
      withBackend
          ? &cl.text("--backend", "B",
                     allowD3d12 ? "cpu | vulkan | d3d12 | auto (default auto: vulkan if a device\n"
                                  "exists, else d3d12 where built (Windows) and an adapter\n"
                                  "exists, else cpu)"
                                : "cpu | vulkan | auto (default auto: vulkan if a device exists)")
          : nullptr;
  const auto& device =
      cl.text("--device", allowD3d12 ? "N|warp" : "N",
              allowD3d12 ? "Vulkan device index (see 'bricklayer devices'); d3d12: DXGI adapter\n"
                           "index, or 'warp' (default: the adapter with the most video memory)"
                         : "Vulkan device index (see 'bricklayer devices')");
  const bool& validation = cl.flag("--validation",
                                   "enable the Vulkan validation layer / the D3D12 debug layer\n"
                                   "with GPU-based validation");
  const auto& gpuMemory =
      cl.count("--gpu-memory", "N",
               "GPU backends: the most device memory (bytes) a build may take (default:\n"
               "what the device reports free); a build that needs more fails with one\n"
               "line naming both figures (exit 2)");
  cl.afterParse([&cl, &c, backend, &device, &validation, &gpuMemory, allowD3d12] {
    if (backend && *backend) {
      const std::string& b = **backend;
      const bool known = b == "auto" || b == "cpu" || b == "vulkan" || (allowD3d12 && b == "d3d12");
      if (!known)
        cl.setError(std::string("--backend must be ") +
                    (allowD3d12 ? "auto, cpu, vulkan or d3d12" : "auto, cpu or vulkan") +
                    " (got '" + b + "')");
      c.name = b;
    }
    if (device) {
      const std::string& d = *device;
      char* end = nullptr;
      const unsigned long n = std::strtoul(d.c_str(), &end, 10);
      if (d == "warp" && allowD3d12)
        c.warp = true;
      else if (!d.empty() && *end == '\0' && d[0] >= '0' && d[0] <= '9' && n < 1000000)
        c.device = int(n);
      else
        cl.setError("--device must be a device index" + std::string(allowD3d12 ? " or warp" : "") +
                    " (got '" + d + "')");
    }
    c.validation = validation;
    if (gpuMemory) {
      if (*gpuMemory == 0) cl.setError("--gpu-memory must be > 0 bytes");
      c.gpuMemory = *gpuMemory;
    }
    if (c.warp && c.name != "d3d12" && c.name != "auto")
      cl.setError("--device warp is D3D12's software adapter: use it with --backend d3d12");
  });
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

DeviceList listDevices() {
  DeviceList list;
#ifdef BL_HAVE_D3D12
  list.hasD3d12 = true;
  if (auto adapters = d3d12::listAdapters(); !adapters) {
    list.errors.push_back("D3D12: " + adapters.error());
    list.d3d12Failed = true;
  } else {
    auto best = d3d12::chooseAdapter(*adapters, -1);
    for (size_t i = 0; i < adapters->size(); ++i) {
      const d3d12::AdapterCandidate& a = (*adapters)[i];
      list.devices.push_back({.api = "d3d12",
                              .index = uint32_t(i),
                              .name = a.name,
                              .type = a.software ? "software" : "hardware",
                              .apiVersion = "",
                              .driver = "",
                              .isDefault = best.ok() && *best == i,
                              .supported = a.d3d12,
                              .software = a.software,
                              .dedicatedMemoryBytes = uint64_t(a.dedicatedVideoMemory)});
    }
  }
#endif
#ifdef BL_HAVE_VULKAN
  list.hasVulkan = true;
  auto devices = vk::listDevices();
  if (!devices) {
    list.errors.push_back(devices.error());
    list.vulkanFailed = true;
    return list;
  }
  auto best = vk::defaultDeviceIndex();
  for (const vk::DeviceInfo& d : *devices) {
    char version[32];
    std::snprintf(version, sizeof version, "%u.%u.%u", (d.apiVersion >> 22) & 0x7f,
                  (d.apiVersion >> 12) & 0x3ff, d.apiVersion & 0xfff);
    list.devices.push_back({.api = "vulkan",
                            .index = d.index,
                            .name = d.name,
                            .type = d.type,
                            .apiVersion = version,
                            .driver = d.driver,
                            .isDefault = best.ok() && *best == d.index,
                            .supported = true,
                            .software = d.type == "cpu",
                            .rayQuery = d.rayQuery,
                            .rayTracingPipeline = d.rayTracingPipeline,
                            .dedicatedMemoryBytes = std::nullopt});
  }
  if (!devices->empty() && !best) list.vulkanUnusable = best.error();
#endif
  return list;
}

}  // namespace bl::app
