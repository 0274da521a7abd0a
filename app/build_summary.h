// build_summary.h — how `build` presents a BuildOutput: a human summary and the --json object.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/build_report.h"

namespace bl::app {

// The `build --json` object, the same keys on every backend (docs/FORMATS.md): scene, backend,
// device, voxel_size, leaf_level, bricks (leaf count), levels (bricks per level 1..L),
// list_entries (per level), edits, edits_per_brick {min,max,mean,total}, timings_ms {pass: ms},
// memory_bytes {resource: bytes allocated}, memory_used_bytes {resource: bytes holding data},
// readback_bytes, readback_ms, readback_gb_per_s (the atlas read back), leaf_readback_bytes,
// leaf_readback_ms (only the leaf bricks read back), culled, coarse_bricks, coarse_memory_bytes
// (LOD: the coarse level's bricks and the bytes of their samples and colours; null without
// --lod); null where a backend has no figure.
nlohmann::ordered_json buildReportJson(const BuildOutput& out, const std::string& scenePath,
                                       bool culled = true);
std::string buildSummaryText(const BuildOutput& out, const std::string& scenePath,
                             const std::string& outPath);

}  // namespace bl::app
