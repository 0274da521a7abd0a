#include "build_summary.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/plural.h"

namespace bl::app {

nlohmann::ordered_json buildReportJson(const BuildOutput& out, const std::string& scenePath,
                                       bool culled) {
  const BuildReport& r = out.report;
  nlohmann::ordered_json j;
  j["scene"] = scenePath;
  j["backend"] = r.backend;
  j["device"] = r.device;
  j["voxel_size"] = out.grid.voxelSize;
  j["leaf_level"] = out.grid.leafLevel;
  j["bricks"] = out.atlas.brickCount();
  j["levels"] = std::vector<uint64_t>(r.bricksPerLevel.begin() + 1, r.bricksPerLevel.end());
  j["list_entries"] =
      std::vector<uint64_t>(r.listEntriesPerLevel.begin() + 1, r.listEntriesPerLevel.end());
  j["edits"] = out.grid.editCount;
  j["edits_per_brick"] = {{"min", r.editsPerBrick.min},
                          {"max", r.editsPerBrick.max},
                          {"mean", r.editsPerBrick.mean},
                          {"total", r.editsPerBrick.total}};
  nlohmann::ordered_json t = nlohmann::ordered_json::object();
  for (const auto& [name, ms] : r.timingsMs) t[name] = ms;
  j["timings_ms"] = t;
  nlohmann::ordered_json m = nlohmann::ordered_json::object();
  for (const auto& [name, bytes] : r.memoryBytes) m[name] = bytes;
  j["memory_bytes"] = m;
  // Every key on every backend (docs/FORMATS.md, "build --json"): null where a backend has no
  // such figure (the CPU reference reads nothing back and allocates only what holds data).
  nlohmann::ordered_json u = nlohmann::ordered_json::object();
  for (const auto& [name, bytes] : r.memoryUsedBytes) u[name] = bytes;
  j["memory_used_bytes"] = r.memoryUsedBytes.empty() ? nlohmann::ordered_json() : u;
  const auto& atlas = r.atlasReadback;
  j["readback_bytes"] = atlas ? nlohmann::ordered_json(atlas->bytes) : nullptr;
  j["readback_ms"] = atlas ? nlohmann::ordered_json(atlas->ms) : nullptr;
  j["readback_gb_per_s"] = atlas ? nlohmann::ordered_json(atlas->gbPerSecond()) : nullptr;
  const auto& leaf = r.leafReadback;
  j["leaf_readback_bytes"] = leaf ? nlohmann::ordered_json(leaf->bytes) : nullptr;
  j["leaf_readback_ms"] = leaf ? nlohmann::ordered_json(leaf->ms) : nullptr;
  j["culled"] = culled;
  // LOD (build --lod; null without): the coarse bricks and the bytes of their samples + colours.
  j["coarse_bricks"] = r.coarseBricks ? nlohmann::ordered_json(*r.coarseBricks) : nullptr;
  j["coarse_memory_bytes"] =
      r.coarseMemoryBytes ? nlohmann::ordered_json(*r.coarseMemoryBytes) : nullptr;
  return j;
}

std::string buildSummaryText(const BuildOutput& out, const std::string& scenePath,
                             const std::string& outPath) {
  const BuildReport& r = out.report;
  std::string s;
  char line[256];
  std::snprintf(line, sizeof line, "%s: %s, voxel %g, %s, backend %s (%s)\n", scenePath.c_str(),
                plural(out.grid.editCount, "edit").c_str(), out.grid.voxelSize,
                plural(out.grid.leafLevel, "level").c_str(), r.backend.c_str(), r.device.c_str());
  s += line;
  s += "  bricks per level:";
  for (size_t l = 1; l < r.bricksPerLevel.size(); ++l) {
    std::snprintf(line, sizeof line, " %llu", (unsigned long long)r.bricksPerLevel[l]);
    s += line;
  }
  std::snprintf(line, sizeof line, "  (leaf bricks: %zu)\n", out.atlas.brickCount());
  s += line;
  std::snprintf(line, sizeof line, "  edits per leaf brick: min %u, mean %.2f, max %u\n",
                r.editsPerBrick.min, r.editsPerBrick.mean, r.editsPerBrick.max);
  s += line;
  if (r.coarseBricks) {
    std::snprintf(line, sizeof line, "  lod: %s of level %u, %.2f MiB of samples%s\n",
                  plural(*r.coarseBricks, "coarse brick").c_str(), out.grid.leafLevel - 1,
                  double(r.coarseMemoryBytes.value_or(0)) / (1024.0 * 1024.0),
                  out.atlas.hasColors() ? " and colours" : "");
    s += line;
  }
  s += "  time per pass (ms):";
  for (const auto& [name, ms] : r.timingsMs) {
    std::snprintf(line, sizeof line, " %s %.2f,", name.c_str(), ms);
    s += line;
  }
  s.back() = '\n';
  s += "  memory:";
  for (const auto& [name, bytes] : r.memoryBytes) {
    std::snprintf(line, sizeof line, " %s %.2f MiB,", name.c_str(),
                  double(bytes) / (1024.0 * 1024.0));
    s += line;
  }
  s.back() = '\n';
  if (r.atlasReadback) {
    std::snprintf(line, sizeof line, "  readback: atlas %.2f MB in %.2f ms (%.2f GB/s)\n",
                  double(r.atlasReadback->bytes) / 1e6, r.atlasReadback->ms,
                  r.atlasReadback->gbPerSecond());
    s += line;
  } else if (r.leafReadback) {
    std::snprintf(line, sizeof line,
                  "  readback: leaf bricks %.2f MB in %.2f ms (the atlas stayed on the GPU)\n",
                  double(r.leafReadback->bytes) / 1e6, r.leafReadback->ms);
    s += line;
  }
  if (!outPath.empty()) s += "  wrote " + outPath + "\n";
  return s;
}

}  // namespace bl::app
