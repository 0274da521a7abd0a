// reference.h — the CPU reference. Each construction pass has a reference function of its name
// (replay.h: shaders/<name>.comp.glsl = pass id = function <name>), the exact counterpart of the
// GPU pass: same inputs, same outputs, same arithmetic (shaders/lib), so GPU buffers can be
// compared with these bit for bit. construct() replays the construction plan with them.
#pragma once
#include <cstdint>
#include <vector>

#include "../build_report.h"
#include "../gpu_types.h"
#include "../grid.h"

namespace bl::reference {

// Evaluates a list of edits at p (the field as the passes see it), saturated at `sat`.
float evaluateList(const std::vector<glsl::Edit>& edits, const uint32_t* list, uint32_t count,
                   glsl::vec3 p, float sat);

// The whole construction on the CPU: the plan of core/passes replayed on the host.
Result<BuildOutput> construct(const Scene& scene, const BuildOptions& options,
                              const ProgressFn& progress = {});

}  // namespace bl::reference
