// backend_choice.h — the backend registry: `--backend`, `--device`, `--validation`, shared by
// build/render/bench/compare/view, and the device list. The one file of app/ that knows which
// APIs this build has (BL_HAVE_*); every command above it is API-free.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.h"
#include "core/backend.h"
#include "core/gpu/window_presenter.h"

namespace bl::app {

struct BackendChoice {
  std::string name = "auto";  // auto | cpu | vulkan | d3d12
  int device = -1;            // Vulkan device index, or DXGI adapter index for d3d12
  bool warp = false;          // --device warp: D3D12's WARP software adapter
  bool validation = false;
  // --gpu-memory N: the most device memory (bytes) a GPU build's resources may take; 0: what
  // the device reports free (Vulkan: VK_EXT_memory_budget, else the heap's size).
  uint64_t gpuMemory = 0;
};

// Declares --backend B (unless !withBackend: compare takes --backends), --device N,
// --validation and --gpu-memory N on `cl`; after parsing they are in `choice`. `allowD3d12`:
// whether the command accepts --backend d3d12 and --device warp.
void backendOptions(CommandLine& cl, BackendChoice& choice, bool allowD3d12 = true,
                    bool withBackend = true);
// The backend asked for; "auto" picks Vulkan when a device exists, else D3D12 when this build
// has it (Windows) and an adapter exists, else the CPU reference.
Result<std::unique_ptr<ConstructionBackend>> makeBackend(const BackendChoice& choice);
// --brick-budget / --list-budget: as given; where not given, a GPU backend's pools grow up to
// what the device's memory holds (passes::kNoBudget) and the CPU reference keeps BuildOptions'
// defaults (1048576 bricks, 268435456 list entries per level).
void applyBudgets(BuildOptions& options, const ConstructionBackend& backend,
                  std::optional<uint64_t> brickBudget, std::optional<uint64_t> listBudget);
// Whether this build has the backend ("cpu" always; "vulkan" / "d3d12" where compiled in).
bool backendCompiledIn(const std::string& name);
// The viewer's window presenter (core/gpu/window_presenter.h) on `window` (a GLFW window made
// with GLFW_NO_API, its callbacks installed) for the backend asked for: D3D12 for d3d12 (Windows
// builds), else Vulkan; the one-line error where this build lacks it or the viewer.
Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(const BackendChoice& choice,
                                                             GLFWwindow* window, bool vsync);
// `bricklayer devices`: every API's devices (D3D12 adapters in Windows builds, then the Vulkan
// devices) with the index --device takes.
struct ListedDevice {
  std::string api;  // "vulkan" | "d3d12"
  uint32_t index = 0;
  std::string name;
  std::string type;  // Vulkan: discrete, integrated, virtual, cpu, other; D3D12: hardware, software
  std::string apiVersion;  // Vulkan "1.3.255"; "" for D3D12
  std::string driver;      // Vulkan's driver name; "" for D3D12
  bool isDefault = false;  // the one --device's default picks
  bool supported = true;   // D3D12: the adapter runs D3D12
  bool software = false;
  bool rayQuery = false, rayTracingPipeline = false;  // Vulkan extensions
  std::optional<uint64_t> dedicatedMemoryBytes;       // D3D12 adapters
};
struct DeviceList {
  bool hasVulkan = false, hasD3d12 = false;  // compiled into this build
  std::vector<ListedDevice> devices;
  std::vector<std::string> errors;  // an API whose devices could not be listed
  bool vulkanFailed = false;        // Vulkan's listing failed (exit 2)
  bool d3d12Failed = false;
  std::string vulkanUnusable;  // devices exist but none can construct: why
};
DeviceList listDevices();
// "this build has no D3D12 backend (...)": the one-line error for a backend not compiled in.
std::string notCompiledInError(const std::string& name);

}  // namespace bl::app
