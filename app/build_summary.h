// build_summary.h — how `build` presents a BuildOutput: a human summary and the --json object.
#pragma once
#include <string>

#include "core/build_report.h"

namespace bl::app {

// JSON keys: scene, backend, device, voxel_size, leaf_level, bricks (leaf count), levels (bricks
// per level 1..L), list_entries (per level), edits_per_brick {min,max,mean,total},
// timings_ms {pass: ms}, memory_bytes {resource: bytes allocated}; GPU builds also
// memory_used_bytes {resource: bytes holding data}, and either readback_bytes, readback_ms,
// readback_gb_per_s (the atlas was read back) or leaf_readback_bytes, leaf_readback_ms (only
// the leaf bricks were); culled.
std::string buildReportJson(const BuildOutput& out, const std::string& scenePath, bool culled = true);
std::string buildSummaryText(const BuildOutput& out, const std::string& scenePath,
                             const std::string& outPath);

}  // namespace bl::app
