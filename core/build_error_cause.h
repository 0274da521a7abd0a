// build_error_cause.h — which input a failed build's error is about, so that the CLI names it
// ("scene.json: --brick-budget: ...", "scene.json: edits[3]: ...") instead of always blaming
// voxel_size. The errors come from makeGrid and the backends' budget and memory checks.
#pragma once
#include <string>

#include "grid.h"
#include "scene.h"

namespace bl {

// The flags the user gave (a budget that was not given is the default, not the cause).
struct GivenFlags {
  bool voxelSize = false;
  const char* voxelSizeFlag = "--voxel-size";  // the flag that sets it (bench: --voxel-sizes)
  bool brickBudget = false;
  bool listBudget = false;
  bool gpuMemory = false;
};

// "--brick-budget" / "--list-budget" (a budget error, that budget given), "--gpu-memory" (the
// GPU memory error, with that limit given), "edits[i]" (too many levels, and edit i alone is
// too large for any grid at this voxel size), else the voxel size: "--voxel-size" if given,
// else the scene key "voxel_size".
std::string buildErrorCause(const Scene& scene, const BuildOptions& options,
                            const GivenFlags& given, const std::string& error);

// "<scenePath>: <cause>: <error>", with a note before the error where the cause is an edit
// ("edits[2]: this sphere alone spans 2e+07 units; voxel_size ... is too small ...").
std::string describeBuildError(const std::string& scenePath, const Scene& scene,
                               const BuildOptions& options, const GivenFlags& given,
                               const std::string& error);

}  // namespace bl
