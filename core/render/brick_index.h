// brick_index.h — where the leaf bricks of an atlas are: a lookup from leaf coordinate to brick
// index, and a coarse occupancy grid (a cell = 4^3 leaf bricks, a brick of the level above, or
// coarser for huge grids) so that rays skip empty space without a lookup per leaf cell.
// Used by the CPU tracer only; the GPU finds candidate bricks with ray queries.
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "../atlas.h"
#include "../shapes.h"

namespace bl::render {

constexpr uint32_t kNoBrick = UINT32_MAX;
// Largest dense leaf table (entries of 4 bytes): 64 MiB. Bigger grids use a hash map.
constexpr uint64_t kDenseLeafLimit = uint64_t(1) << 24;
// Largest coarse occupancy grid (1 byte per cell): 16 MiB. The coarse cell side starts at
// 4 leaf bricks (a brick of the level above) and grows by 4 until the grid fits.
constexpr uint64_t kCoarseCellLimit = uint64_t(1) << 24;

using icoord = std::array<int64_t, 3>;

class BrickIndex {
 public:
  explicit BrickIndex(const BrickAtlas& atlas);

  bool empty() const { return m_count == 0; }
  // Inclusive bounds of the leaf coordinates present (valid when !empty()).
  const icoord& lo() const { return m_lo; }
  const icoord& hi() const { return m_hi; }
  // Brick index of leaf coordinate c, or kNoBrick.
  uint32_t find(const icoord& c) const;
  // Leaf bricks per coarse cell side; coarse cell k covers leaf coordinates
  // lo() + k * coarseFactor() .. + coarseFactor() - 1 (k = 0 .. coarseDims() - 1).
  int64_t coarseFactor() const { return m_coarseFactor; }
  const icoord& coarseDims() const { return m_coarseDims; }
  // Whether any leaf brick lies in coarse cell k (k inside coarseDims()).
  bool coarseOccupied(const icoord& k) const {
    return m_coarse[size_t(k[0] + m_coarseDims[0] * (k[1] + m_coarseDims[1] * k[2]))] != 0;
  }

 private:
  size_t m_count = 0;
  icoord m_lo{0, 0, 0}, m_hi{-1, -1, -1};
  icoord m_dims{0, 0, 0};
  std::vector<uint32_t> m_dense;                    // leaf table when it fits kDenseLeafLimit
  std::unordered_map<uint64_t, uint32_t> m_sparse;  // otherwise: packed coordinate -> brick
  int64_t m_coarseFactor = 4;
  icoord m_coarseDims{0, 0, 0};
  std::vector<uint8_t> m_coarse;  // dense occupancy, one byte per coarse cell
};

// World-space box of all leaf bricks of the atlas (empty if it has none).
Aabb atlasBounds(const BrickAtlas& atlas);

}  // namespace bl::render
