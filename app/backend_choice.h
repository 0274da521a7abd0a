// backend_choice.h — `--backend`, `--device`, `--validation`, shared by build/render/bench.
#pragma once
#include <memory>
#include <string>

#include "app/cli_args.h"
#include "core/backend.h"

namespace bl::app {

struct BackendChoice {
  std::string name = "auto";  // auto | cpu | vulkan
  int device = -1;
  bool validation = false;
};

BackendChoice readBackendChoice(ArgReader& r);
// The backend asked for; "auto" picks Vulkan when a device exists, else the CPU reference.
Result<std::unique_ptr<ConstructionBackend>> makeBackend(const BackendChoice& choice);

}  // namespace bl::app
