// backend_choice.h — the backend registry: `--backend`, `--device`, `--validation`, shared by
// build/render/bench/compare/view, and the device list. The one file of app/ that knows which
// APIs this build has (BL_HAVE_*); every command above it is API-free.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "app/cli_args.h"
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

// `allowD3d12`: whether the command accepts --backend d3d12 and --device warp (the viewer
// does not). Also reads --validation and --gpu-memory N.
BackendChoice readBackendChoice(ArgReader& r, bool allowD3d12 = false);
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
// `bricklayer devices`: every API's devices on stdout (D3D12 adapters in Windows builds, then
// the Vulkan devices) with the index --device takes; the exit code.
int printDevices();
// "this build has no D3D12 backend (...)": the one-line error for a backend not compiled in.
std::string notCompiledInError(const std::string& name);

}  // namespace bl::app
