// dispatch_split.h — the cost model that keeps every construction dispatch short. A display
// GPU's driver resets the device when one dispatch runs for about 2 s (Windows' TDR), and the
// passes that walk edit lists can be long: evaluate_bricks with --no-cull costs
// bricks x edits x 512 evaluations. The planner (pass_list.cpp) splits each such pass into
// dispatches over item ranges [r * length, (r + 1) * length) of at most `maxWork` edit
// evaluations each (BuildOptions::dispatchWork; docs/DESIGN.md, "Dispatch bound"). The item
// count is known only on the GPU: one write_args dispatch writes the indirect arguments of every
// range (shaders/lib/scan.h rangeItems), and each range's dispatch starts at the firstItem of
// its constants (shaders/shared/bl_passes.h).
#pragma once
#include <cstdint>

#include "pass_list.h"

namespace bl::passes {

// Ranges of one pass at most (the direct dispatch of its write_args, one workgroup per range,
// stays under Vulkan's guaranteed 65,535). A pass that would need more gets longer ranges: only
// 65,535-edit scenes unculled with millions of bricks, builds of hours on any GPU.
constexpr uint32_t kMaxRanges = 65535;

// The most edit evaluations one item of `shader` can cost when the scene has `editCount`
// edits (a list is never longer than that): evaluate_bricks 512 samples per edit,
// count_children 64 children per edit, the leaf cull_edits 8 octants, the other cull_edits 1;
// 0 for passes whose work does not grow with the edit count (they are never split).
uint64_t workPerItem(ShaderId shader, uint32_t editCount);

// Items per dispatch of `shader` over at most `maxItems` items (maxItems when one dispatch is
// within `maxWork`), a multiple of `itemAlign` (the workgroup size of a thread-per-item pass,
// so that no workgroup straddles two ranges) unless it is maxItems; at least itemAlign.
uint32_t rangeLength(ShaderId shader, uint32_t editCount, uint64_t maxItems, uint64_t maxWork,
                     uint32_t itemAlign);

}  // namespace bl::passes
