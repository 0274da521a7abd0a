// backend_choice.h — `--backend`, `--device`, `--validation`, shared by build/render/bench/compare.
#pragma once
#include <memory>
#include <string>

#include "app/cli_args.h"
#include "core/backend.h"

namespace bl::app {

struct BackendChoice {
  std::string name = "auto";  // auto | cpu | vulkan | d3d12
  int device = -1;            // Vulkan device index, or DXGI adapter index for d3d12
  bool warp = false;          // --device warp: D3D12's WARP software adapter
  bool validation = false;
};

// `allowD3d12`: whether the command accepts --backend d3d12 and --device warp (the viewer
// does not).
BackendChoice readBackendChoice(ArgReader& r, bool allowD3d12 = false);
// The backend asked for; "auto" picks Vulkan when a device exists, else D3D12 when this build
// has it (Windows) and an adapter exists, else the CPU reference.
Result<std::unique_ptr<ConstructionBackend>> makeBackend(const BackendChoice& choice);
// Whether this build has the backend ("cpu" always; "vulkan" / "d3d12" where compiled in).
bool backendCompiledIn(const std::string& name);
// "this build has no D3D12 backend (...)": the one-line error for a backend not compiled in.
std::string notCompiledInError(const std::string& name);

}  // namespace bl::app
