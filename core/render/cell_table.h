// cell_table.h — the compute trace path's cell table on the CPU (layout and formulas:
// shaders/lib/trace_cells.h, compiled here as C++): the header, top grid and block pages that the
// render step uploads (cellTableHead), the reference of the trace_cells pass that fills the
// pages (shaders/trace_cells.comp.glsl: buildCellTable, the same uint words from the same leaf
// list), and the lookup trace_compute does (findInCellTable). Tests: the table finds every leaf
// brick of an atlas, and nothing else.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "../../shaders/shared/bl_render.h"

namespace bl::render {

struct CellTableHead {
  std::vector<uint32_t> words;  // the TraceCellGrid (8 words), the top grid, the block pages
  uint32_t blockPages = 0;      // superblocks that hold a leaf
  uint32_t pages = 0;           // blocks that hold a leaf
  // Superblocks (top-grid words) over `grid`'s blocks.
  static uint64_t superCount(const glsl::TraceCellGrid& grid);
};

// The header, top grid and block pages for the leaf coordinates `coords` (in brick order:
// global Morton order) over `grid` (render_step.h's CellBuildDesc::grid, at most
// BL_TRACE_MAX_SUPERS superblocks; its blockPages is ignored: the head's word 7 is the count
// found): superblock words 0 (empty) or block page + 1, block words 0 or page + 1, both numbered
// in leaf order.
CellTableHead cellTableHead(std::span<const std::array<uint32_t, 3>> coords,
                            const glsl::TraceCellGrid& grid);

// The whole table as trace_cells leaves it: the head, then the pages filled from `coords`.
std::vector<uint32_t> buildCellTable(std::span<const std::array<uint32_t, 3>> coords,
                                     const glsl::TraceCellGrid& grid);

// The brick index at leaf coordinate c, or UINT32_MAX (outside the grid or no leaf there).
uint32_t findInCellTable(const std::vector<uint32_t>& table, const std::array<uint32_t, 3>& c);

}  // namespace bl::render
