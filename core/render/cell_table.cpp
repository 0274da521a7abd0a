// cell_table.cpp — see cell_table.h.
#include "cell_table.h"

#include "../../shaders/lib/trace_cells.h"

namespace bl::render {

using namespace glsl;

std::vector<uint32_t> buildCellTable(const std::vector<std::array<uint32_t, 3>>& coords,
                                     const TraceCellGrid& grid) {
  std::vector<uint32_t> t(BL_TRACE_CELL_HEADER_WORDS + size_t(grid.cellCount) * BL_TRACE_CELL_WORDS,
                          0u);
  for (uint32_t k = 0; k < 3; ++k) {
    t[k] = grid.lo[k];
    t[4 + k] = grid.dims[k];
  }
  t[3] = grid.leafBricks;
  t[7] = grid.cellCount;
  const uvec3 lo = grid.lo, dims = grid.dims;
  for (size_t i = 0; i < coords.size(); ++i) {  // trace_cells' thread i
    const uvec3 c(coords[i][0], coords[i][1], coords[i][2]);
    const uvec3 cell = leafCell(c, lo);
    const size_t base =
        BL_TRACE_CELL_HEADER_WORDS + size_t(cellIndex(cell, dims)) * BL_TRACE_CELL_WORDS;
    const uint32_t slot = cellChildSlot(c);
    t[base + (slot < 32 ? 1 : 2)] |= 1u << (slot & 31u);
    bool first = i == 0;
    if (!first) {
      const uvec3 p = leafCell(uvec3(coords[i - 1][0], coords[i - 1][1], coords[i - 1][2]), lo);
      first = p.x != cell.x || p.y != cell.y || p.z != cell.z;
    }
    if (first) t[base] = uint32_t(i);
  }
  return t;
}

uint32_t findInCellTable(const std::vector<uint32_t>& t, const std::array<uint32_t, 3>& c) {
  const uvec3 lo(t[0], t[1], t[2]), dims(t[4], t[5], t[6]);
  uvec3 k;
  for (uint32_t a = 0; a < 3; ++a) {
    const uint32_t cell = c[a] / BL_TRACE_CELL_LEAVES;
    const uint32_t l = a == 0 ? lo.x : a == 1 ? lo.y : lo.z;
    const uint32_t d = a == 0 ? dims.x : a == 1 ? dims.y : dims.z;
    if (cell < l || cell - l >= d) return UINT32_MAX;
  }
  k = leafCell(uvec3(c[0], c[1], c[2]), lo);
  const size_t base = BL_TRACE_CELL_HEADER_WORDS + size_t(cellIndex(k, dims)) * BL_TRACE_CELL_WORDS;
  const uint32_t slot = cellChildSlot(uvec3(c[0], c[1], c[2]));
  if (!cellHasSlot(t[base + 1], t[base + 2], slot)) return UINT32_MAX;
  return t[base] + cellLeavesBelow(t[base + 1], t[base + 2], slot);
}

}  // namespace bl::render
