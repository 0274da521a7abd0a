// cmd_devices.cpp — `bricklayer devices`: the Vulkan devices (and in Windows builds the D3D12
// adapters), their index for --device N, and the one each backend picks by default; --json:
// the same as one object (docs/FORMATS.md, "devices --json").
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/backend_choice.h"
#include "app/cli.h"
#include "commands.h"

namespace bl::app {

namespace {

nlohmann::ordered_json textOrNull(const std::string& s) {
  return s.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s);
}

nlohmann::ordered_json devicesJson(const DeviceList& list) {
  nlohmann::ordered_json j;
  j["vulkan"] = list.hasVulkan;
  j["d3d12"] = list.hasD3d12;
  j["devices"] = nlohmann::ordered_json::array();
  for (const ListedDevice& d : list.devices) {
    nlohmann::ordered_json e;
    e["api"] = d.api;
    e["index"] = d.index;
    e["name"] = d.name;
    e["type"] = d.type;
    e["api_version"] = textOrNull(d.apiVersion);
    e["driver"] = textOrNull(d.driver);
    e["default"] = d.isDefault;
    e["supported"] = d.supported;
    e["software"] = d.software;
    e["ray_query"] = d.rayQuery;
    e["ray_tracing_pipeline"] = d.rayTracingPipeline;
    e["dedicated_memory_bytes"] =
        d.dedicatedMemoryBytes ? nlohmann::ordered_json(*d.dedicatedMemoryBytes) : nullptr;
    j["devices"].push_back(e);
  }
  j["unusable"] = textOrNull(list.vulkanUnusable);
  j["errors"] = list.errors;
  return j;
}

// The text form: one line per device, "N: (default) name [...]".
void printText(const DeviceList& list) {
  if (list.hasD3d12 && !list.d3d12Failed) {
    std::puts("D3D12 adapters:");
    for (const ListedDevice& d : list.devices)
      if (d.api == "d3d12")
        std::printf("%u%s %s, %.0f MiB dedicated%s%s\n", d.index, d.isDefault ? ": (default)" : ":",
                    d.name.c_str(), double(d.dedicatedMemoryBytes.value_or(0)) / double(1 << 20),
                    d.software ? ", software" : "", d.supported ? "" : ", no D3D12");
    std::puts("warp: the WARP software adapter (--device warp)\nVulkan devices:");
  }
  if (!list.hasVulkan || list.vulkanFailed) return;
  bool anyVulkan = false;
  for (const ListedDevice& d : list.devices) {
    if (d.api != "vulkan") continue;
    anyVulkan = true;
    std::printf("%u%s %s [%s] Vulkan %s, driver %s%s%s\n", d.index,
                d.isDefault ? ": (default)" : ":", d.name.c_str(), d.type.c_str(),
                d.apiVersion.c_str(), d.driver.c_str(), d.rayQuery ? ", ray query" : "",
                d.rayTracingPipeline ? ", ray tracing pipeline" : "");
  }
  if (!anyVulkan) std::puts("no Vulkan devices (install mesa-vulkan-drivers for lavapipe)");
  if (!list.vulkanUnusable.empty())
    std::printf("none is usable for construction: %s\n", list.vulkanUnusable.c_str());
}

}  // namespace

int cmdDevices(const Args& args) {
  CommandLine cl("devices", "[options]",
                 "Lists the Vulkan devices. 'build --backend vulkan --device N' uses device N;\n"
                 "without --device the best usable one is chosen (discrete GPU, then any GPU,\n"
                 "then the CPU / lavapipe). Windows builds also list the D3D12 adapters\n"
                 "('--backend d3d12 --device N', or --device warp for the software adapter).");
  const JsonFlags json = jsonOptions(cl);
  if (auto exit = cl.parse(args)) return *exit;
  const DeviceList list = listDevices();
  if (json) {
    std::printf("%s\n", json.dump(devicesJson(list)).c_str());
  } else {
    for (const std::string& e : list.errors)
      std::fprintf(stderr, "bricklayer devices: %s\n", e.c_str());
    printText(list);
  }
  if (!list.hasVulkan && !json) {
    std::fputs("bricklayer devices: this build has no Vulkan backend (BL_WITH_VULKAN=OFF)\n",
               stderr);
    return kExitInput;
  }
  return list.vulkanFailed || !list.hasVulkan ? kExitInput : kExitOk;
}

}  // namespace bl::app
