// cell_table.cpp — see cell_table.h.
#include "cell_table.h"

#include "../../shaders/lib/trace_cells.h"

namespace bl::render {

using namespace glsl;

namespace {
uvec3 uvec3Of(const std::array<uint32_t, 3>& c) {
  return uvec3(c[0], c[1], c[2]);
}
}  // namespace

CellTableHead cellTableHead(std::span<const std::array<uint32_t, 3>> coords,
                            const TraceCellGrid& grid) {
  CellTableHead h;
  h.words.assign(pagesBase(grid.blockCount, grid.dims), 0u);
  std::vector<uint32_t>& t = h.words;
  for (uint32_t k = 0; k < 3; ++k) {
    t[k] = grid.lo[k];
    t[4 + k] = grid.dims[k];
  }
  t[3] = grid.leafBricks;
  t[7] = grid.blockCount;
  // The leaves of a block are one run (Morton order): a page at each run's first leaf.
  for (size_t i = 0; i < coords.size(); ++i) {
    const uvec3 b = leafBlock(uvec3Of(coords[i]), grid.lo);
    if (i > 0 && leafBlock(uvec3Of(coords[i - 1]), grid.lo) == b) continue;
    t[BL_TRACE_CELL_HEADER_WORDS + blockIndex(b, grid.dims)] = ++h.pages;
    t[superWordsBase(grid.blockCount) +
      blockIndex(b / BL_TRACE_SUPER_BLOCKS, traceSuperDims(grid.dims))] = 1u;
  }
  return h;
}

std::vector<uint32_t> buildCellTable(std::span<const std::array<uint32_t, 3>> coords,
                                     const TraceCellGrid& grid) {
  CellTableHead head = cellTableHead(coords, grid);
  std::vector<uint32_t> t = std::move(head.words);
  t.resize(t.size() + size_t(head.pages) * BL_TRACE_PAGE_WORDS, 0u);
  for (size_t i = 0; i < coords.size(); ++i) {  // trace_cells' thread i (parent index: 0 here)
    const uvec3 c = uvec3Of(coords[i]);
    const uint32_t page =
        t[BL_TRACE_CELL_HEADER_WORDS + blockIndex(leafBlock(c, grid.lo), grid.dims)] - 1u;
    const uint32_t p0 = pageBase(page, pagesBase(grid.blockCount, grid.dims));
    const uint32_t base = pageCellBase(p0, blockCellSlot(c));
    const uint32_t slot = cellChildSlot(c);
    t[base + (slot < 32 ? 1 : 2)] |= 1u << (slot & 31u);
    const bool first =
        i == 0 || uvec3Of(coords[i - 1]) / BL_TRACE_CELL_LEAVES != c / BL_TRACE_CELL_LEAVES;
    if (first) t[base] = uint32_t(i);
  }
  return t;
}

uint32_t findInCellTable(const std::vector<uint32_t>& t, const std::array<uint32_t, 3>& c) {
  const uvec3 lo(t[0], t[1], t[2]), dims(t[4], t[5], t[6]);
  const uvec3 k = uvec3Of(c);
  for (uint32_t a = 0; a < 3; ++a) {
    const uint32_t block = k[a] / BL_TRACE_BLOCK_LEAVES;
    if (block < lo[a] || block - lo[a] >= dims[a]) return UINT32_MAX;
  }
  const uint32_t entry = t[BL_TRACE_CELL_HEADER_WORDS + blockIndex(leafBlock(k, lo), dims)];
  if (entry == 0) return UINT32_MAX;
  const uint32_t p0 = pageBase(entry - 1u, pagesBase(t[7], dims));
  const uint32_t base = pageCellBase(p0, blockCellSlot(k));
  const uint32_t slot = cellChildSlot(k);
  if (!cellHasSlot(t[base + 1], t[base + 2], slot)) return UINT32_MAX;
  return t[base] + cellLeavesBelow(t[base + 1], t[base + 2], slot);
}

}  // namespace bl::render
