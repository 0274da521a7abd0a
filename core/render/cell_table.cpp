// cell_table.cpp — see cell_table.h.
#include "cell_table.h"

#include "../../shaders/lib/trace_cells.h"

namespace bl::render {

using namespace glsl;

namespace {
uvec3 uvec3Of(const std::array<uint32_t, 3>& c) {
  return uvec3(c[0], c[1], c[2]);
}

// The word of block b (relative to the grid's first) in table t, or 0 (an empty superblock or
// block).
uint32_t blockWord(const std::vector<uint32_t>& t, uvec3 b, uvec3 dims) {
  const uint32_t super = t[superWordsBase() + blockIndex(b / BL_TRACE_SUPER_BLOCKS,
                                                         traceSuperDims(dims))];
  return super == 0 ? 0u : t[blockWordIndex(super, b, dims)];
}
}  // namespace

uint64_t CellTableHead::superCount(const TraceCellGrid& grid) {
  const uvec3 s = traceSuperDims(grid.dims);
  return uint64_t(s.x) * s.y * s.z;
}

CellTableHead cellTableHead(std::span<const std::array<uint32_t, 3>> coords,
                            const TraceCellGrid& grid) {
  CellTableHead h;
  const uvec3 supers = traceSuperDims(grid.dims);
  std::vector<uint32_t>& t = h.words;
  t.assign(blockPagesBase(grid.dims), 0u);
  for (uint32_t k = 0; k < 3; ++k) {
    t[k] = grid.lo[k];
    t[4 + k] = grid.dims[k];
  }
  t[3] = grid.leafBricks;
  // Block pages and pages numbered in leaf order: the leaves of a block are one run (Morton
  // order), so its page is numbered at the run's first leaf.
  for (const std::array<uint32_t, 3>& c : coords) {
    const uvec3 b = leafBlock(uvec3Of(c), grid.lo);
    const uint32_t super = superWordsBase() + blockIndex(b / BL_TRACE_SUPER_BLOCKS, supers);
    if (t[super] == 0) {  // its block page goes at the end
      t[super] = ++h.blockPages;
      t.resize(t.size() + BL_TRACE_BLOCK_PAGE_WORDS, 0u);
    }
    const uint32_t block = blockWordIndex(t[super], b, grid.dims);
    if (t[block] == 0) t[block] = ++h.pages;
  }
  t[7] = h.blockPages;
  return h;
}

std::vector<uint32_t> buildCellTable(std::span<const std::array<uint32_t, 3>> coords,
                                     const TraceCellGrid& grid) {
  CellTableHead head = cellTableHead(coords, grid);
  std::vector<uint32_t> t = std::move(head.words);
  t.resize(t.size() + size_t(head.pages) * BL_TRACE_PAGE_WORDS, 0u);
  const uint32_t pages0 = pagesBase(head.blockPages, grid.dims);
  for (size_t i = 0; i < coords.size(); ++i) {  // trace_cells' thread i (parent index: 0 here)
    const uvec3 c = uvec3Of(coords[i]);
    const uint32_t page = blockWord(t, leafBlock(c, grid.lo), grid.dims) - 1u;
    const uint32_t base = pageCellBase(pageBase(page, pages0), blockCellSlot(c));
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
  const uint32_t entry = blockWord(t, leafBlock(k, lo), dims);
  if (entry == 0) return UINT32_MAX;
  const uint32_t p0 = pageBase(entry - 1u, pagesBase(t[7], dims));
  const uint32_t base = pageCellBase(p0, blockCellSlot(k));
  const uint32_t slot = cellChildSlot(k);
  if (!cellHasSlot(t[base + 1], t[base + 2], slot)) return UINT32_MAX;
  return t[base] + cellLeavesBelow(t[base + 1], t[base + 2], slot);
}

}  // namespace bl::render
