// cell_table.h — the CPU reference of the compute trace path's cell table (the trace_cells pass,
// shaders/trace_cells.comp.glsl; layout and formulas: shaders/lib/trace_cells.h, compiled here
// as C++): the same uint words from the same leaf list, and the lookup trace_compute does.
// Used by tests: that the table finds every leaf brick of an atlas, and nothing else.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "../../shaders/shared/bl_render.h"

namespace bl::render {

// The table's words for the leaf coordinates `coords` (in brick order: global Morton order) over
// `grid` (render_step.h's CellBuildDesc::grid).
std::vector<uint32_t> buildCellTable(const std::vector<std::array<uint32_t, 3>>& coords,
                                     const glsl::TraceCellGrid& grid);

// The brick index at leaf coordinate c, or UINT32_MAX (outside the grid or no leaf there).
uint32_t findInCellTable(const std::vector<uint32_t>& table, const std::array<uint32_t, 3>& c);

}  // namespace bl::render
