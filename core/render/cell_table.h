// cell_table.h — the compute trace path's cell table on the CPU (layout and formulas:
// shaders/lib/trace_cells.h, compiled here as C++): the header and top grid that the render step
// uploads (cellTableHead), the reference of the trace_cells pass that fills the pages
// (shaders/trace_cells.comp.glsl: buildCellTable, the same uint words from the same leaf list),
// and the lookup trace_compute does (findInCellTable). Tests: the table finds every leaf brick
// of an atlas, and nothing else.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "../../shaders/shared/bl_render.h"

namespace bl::render {

struct CellTableHead {
  std::vector<uint32_t> words;  // the TraceCellGrid (8 words), then the top grid
  uint32_t pages = 0;           // blocks that hold a leaf
};

// The header and top grid for the leaf coordinates `coords` (in brick order: global Morton
// order) over `grid` (render_step.h's CellBuildDesc::grid, at most BL_TRACE_MAX_BLOCKS blocks):
// block entries 0 (empty) or page + 1, pages numbered in leaf order.
CellTableHead cellTableHead(std::span<const std::array<uint32_t, 3>> coords,
                            const glsl::TraceCellGrid& grid);

// The whole table as trace_cells leaves it: the head, then the pages filled from `coords`.
std::vector<uint32_t> buildCellTable(std::span<const std::array<uint32_t, 3>> coords,
                                     const glsl::TraceCellGrid& grid);

// The brick index at leaf coordinate c, or UINT32_MAX (outside the grid or no leaf there).
uint32_t findInCellTable(const std::vector<uint32_t>& table, const std::array<uint32_t, 3>& c);

}  // namespace bl::render
