#include "backend_choice.h"

#ifdef BL_HAVE_VULKAN
#include "backends/vulkan/vulkan_backend.h"
#endif

namespace bl::app {

BackendChoice readBackendChoice(ArgReader& r) {
  BackendChoice c;
  if (auto b = r.value("--backend")) {
    if (*b != "auto" && *b != "cpu" && *b != "vulkan")
      r.setError("--backend must be auto, cpu or vulkan (got '" + *b + "')");
    c.name = *b;
  }
  if (auto d = r.count("--device")) c.device = int(*d);
  c.validation = r.flag("--validation");
  return c;
}

Result<std::unique_ptr<ConstructionBackend>> makeBackend(const BackendChoice& choice) {
  if (choice.name == "cpu") return makeCpuBackend();
#ifdef BL_HAVE_VULKAN
  vk::VulkanOptions o;
  o.deviceIndex = choice.device;
  o.validation = choice.validation;
  auto v = vk::makeVulkanBackend(o);
  if (v) return std::move(*v);
  if (choice.name == "vulkan") return Error{v.error()};
  return makeCpuBackend();  // auto: no usable Vulkan device
#else
  if (choice.name == "vulkan") return Error{"this build has no Vulkan backend"};
  return makeCpuBackend();
#endif
}

}  // namespace bl::app
