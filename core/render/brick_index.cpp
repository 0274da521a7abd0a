#include "brick_index.h"

#include <algorithm>

#include "../../shaders/shared/bl_config.h"

namespace bl::render {

namespace {
// 21 bits per axis: leaf coordinates are < 4^BL_MAX_LEVELS = 2^20.
uint64_t packCoord(const icoord& c) {
  return uint64_t(c[0]) | uint64_t(c[1]) << 21 | uint64_t(c[2]) << 42;
}
}  // namespace

BrickIndex::BrickIndex(const BrickAtlas& atlas) {
  m_count = atlas.brickCount();
  if (m_count == 0) return;
  m_lo = {INT64_MAX, INT64_MAX, INT64_MAX};
  m_hi = {INT64_MIN, INT64_MIN, INT64_MIN};
  for (const auto& c : atlas.coords)
    for (int a = 0; a < 3; ++a) {
      m_lo[a] = std::min<int64_t>(m_lo[a], c[a]);
      m_hi[a] = std::max<int64_t>(m_hi[a], c[a]);
    }
  uint64_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    m_dims[a] = m_hi[a] - m_lo[a] + 1;
    cells *= uint64_t(m_dims[a]);
  }
  if (cells <= kDenseLeafLimit) {
    m_dense.assign(cells, kNoBrick);
    for (size_t b = 0; b < m_count; ++b) {
      const auto& c = atlas.coords[b];
      m_dense[size_t((c[0] - m_lo[0]) +
                     m_dims[0] * ((c[1] - m_lo[1]) + m_dims[1] * (c[2] - m_lo[2])))] = uint32_t(b);
    }
  } else {
    m_sparse.reserve(m_count);
    for (size_t b = 0; b < m_count; ++b) {
      const auto& c = atlas.coords[b];
      m_sparse.emplace(packCoord({int64_t(c[0]), int64_t(c[1]), int64_t(c[2])}), uint32_t(b));
    }
  }

  for (;;) {
    uint64_t coarse = 1;
    for (int a = 0; a < 3; ++a) {
      m_coarseDims[a] = (m_dims[a] + m_coarseFactor - 1) / m_coarseFactor;
      coarse *= uint64_t(m_coarseDims[a]);
    }
    if (coarse <= kCoarseCellLimit) {
      m_coarse.assign(coarse, 0);
      break;
    }
    m_coarseFactor *= 4;
  }
  for (const auto& c : atlas.coords) {
    icoord k;
    for (int a = 0; a < 3; ++a) k[a] = (int64_t(c[a]) - m_lo[a]) / m_coarseFactor;
    m_coarse[size_t(k[0] + m_coarseDims[0] * (k[1] + m_coarseDims[1] * k[2]))] = 1;
  }
}

uint32_t BrickIndex::find(const icoord& c) const {
  for (int a = 0; a < 3; ++a)
    if (c[a] < m_lo[a] || c[a] > m_hi[a]) return kNoBrick;
  if (!m_dense.empty())
    return m_dense[size_t((c[0] - m_lo[0]) +
                          m_dims[0] * ((c[1] - m_lo[1]) + m_dims[1] * (c[2] - m_lo[2])))];
  auto it = m_sparse.find(packCoord(c));
  return it == m_sparse.end() ? kNoBrick : it->second;
}

Aabb atlasBounds(const BrickAtlas& atlas) {
  Aabb box;
  if (atlas.coords.empty()) return box;
  icoord lo{INT64_MAX, INT64_MAX, INT64_MAX}, hi{INT64_MIN, INT64_MIN, INT64_MIN};
  for (const auto& c : atlas.coords)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min<int64_t>(lo[a], c[a]);
      hi[a] = std::max<int64_t>(hi[a], c[a]);
    }
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = atlas.origin[a] + double(BL_BRICK_CELLS * lo[a]) * atlas.voxelSize;
    box.hi[a] = atlas.origin[a] + double(BL_BRICK_CELLS * (hi[a] + 1)) * atlas.voxelSize;
  }
  box.empty = false;
  return box;
}

}  // namespace bl::render
