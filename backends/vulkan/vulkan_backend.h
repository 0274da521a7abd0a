// vulkan_backend.h — the Vulkan backend: `bricklayer build --backend vulkan`. A replayer
// (core/gpu/replayer.h) of core's jobs on a Vulkan 1.2+ device, driven by core's GpuBackend;
// the atlas is byte-identical to the CPU reference's on lavapipe (tests/conformance).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/backend.h"
#include "core/gpu/replayer.h"
#include "core/passes/resources.h"
#include "core/result.h"

namespace bl::vk {

struct VulkanOptions {
  int deviceIndex = -1;     // -1: best (discrete GPU, else any GPU, else CPU / lavapipe)
  bool validation = false;  // enable VK_LAYER_KHRONOS_validation; each error is printed and counted
  // The most device memory (bytes) a build's resources may take; 0: what the device reports
  // free. Pools grow up to the smaller of the two (core/passes/capacity.h).
  uint64_t memoryLimitBytes = 0;
  // A window surface is wanted (the viewer): these instance extensions (from
  // glfwGetRequiredInstanceExtensions) are enabled, and VK_KHR_swapchain on the device.
  std::vector<std::string> surfaceInstanceExtensions{};
  bool swapchain = false;
};

struct DeviceInfo {
  uint32_t index;
  std::string name, type /* discrete|integrated|virtual|cpu|other */, driver;
  uint32_t apiVersion;
  bool rayQuery, rayTracingPipeline;
};

Result<std::vector<DeviceInfo>> listDevices();
Result<uint32_t> defaultDeviceIndex();  // the device deviceIndex = -1 picks, or why none is usable
// A GpuBackend (core/gpu/gpu_backend.h) over a VulkanReplayer.
Result<std::unique_ptr<ConstructionBackend>> makeVulkanBackend(const VulkanOptions& options);
uint32_t validationErrorCount();  // errors reported by the validation layer so far in this process

class Device;
struct GpuBuild;
struct RenderTarget;

// The Vulkan replayer under a backend makeVulkanBackend() made (a GpuBackend, core/gpu), for
// code that needs the Vulkan objects after a build: the viewer and the conformance tests.
class VulkanReplayer : public GpuReplayer {
 public:
  virtual const Device& device() const = 0;
  // The resources of the last successful build (atlas image, leaf bricks, AABBs), or null.
  virtual const GpuBuild* lastBuild() const = 0;
  // `frame` replayed over the last build into `target` (render.h: the window presenter copies
  // the image to a swapchain image instead of reading it back).
  virtual Result<GpuRenderResult> renderTo(const render::RenderFrame& frame,
                                           const RenderTarget& target) = 0;
};
// `backend`'s Vulkan replayer, or null when it is not a Vulkan backend.
VulkanReplayer* vulkanReplayer(ConstructionBackend& backend);

}  // namespace bl::vk
