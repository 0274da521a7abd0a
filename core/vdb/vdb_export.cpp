// vdb_export.cpp — OpenVDB level-set export (vdb_export.h), compiled where OpenVDB is found.
#include "vdb_export.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/SignedFloodFill.h>

#include <mutex>

namespace bl::vdb {
namespace {

void initializeOnce() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

openvdb::Coord indexOf(const BrickAtlas& a, size_t brick, uint32_t x, uint32_t y, uint32_t z) {
  const auto& c = a.coords[brick];
  return openvdb::Coord(int32_t(c[0] * 7 + x), int32_t(c[1] * 7 + y), int32_t(c[2] * 7 + z));
}

// Samples clamped at +-band are not written: they are the background.
bool inBand(const BrickAtlas& a, size_t brick, uint32_t x, uint32_t y, uint32_t z) {
  const int32_t q = a.sample(brick, x, y, z), qmax = int32_t(a.qmax());
  return q < qmax && q > -qmax;
}

// A stored RGBA8 colour as the colour grid's linear RGB 0..1.
openvdb::Vec3f colorOf(uint32_t c) {
  return openvdb::Vec3f(float(c & 255) / 255.0f, float(c >> 8 & 255) / 255.0f,
                        float(c >> 16 & 255) / 255.0f);
}

Result<openvdb::FloatGrid::Ptr> readSurface(const std::string& path) {
  initializeOnce();
  try {
    openvdb::io::File file(path);
    file.open();
    openvdb::GridBase::Ptr base = file.readGrid("surface");
    file.close();
    auto grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
    if (!grid) return Error{path + ": grid 'surface' is not a FloatGrid"};
    return grid;
  } catch (const std::exception& e) {
    return Error{path + ": " + e.what()};
  }
}

}  // namespace

bool available() {
  return true;
}

Status writeLevelSet(const std::string& path, const BrickAtlas& atlas) {
  if (!atlas.hasSamples()) return Error{path + ": cannot write: the atlas holds no samples"};
  // Lattice indices must fit OpenVDB's int32 coordinates.
  for (const auto& c : atlas.coords)
    for (uint32_t v : c)
      if (uint64_t(v) * 7 + 7 > uint64_t(INT32_MAX))
        return Error{path + ": cannot write: brick coordinate " + std::to_string(v) +
                     " is beyond OpenVDB's index range"};
  initializeOnce();
  try {
    auto grid = openvdb::FloatGrid::create(atlas.band);
    grid->setName("surface");
    grid->setGridClass(openvdb::GRID_LEVEL_SET);
    auto transform = openvdb::math::Transform::createLinearTransform(atlas.voxelSize);
    transform->postTranslate(openvdb::Vec3d(atlas.origin[0], atlas.origin[1], atlas.origin[2]));
    grid->setTransform(transform);
    grid->insertMeta("creator", openvdb::StringMetadata("bricklayer"));
    auto acc = grid->getAccessor();
    // The colours, where stored: a Vec3f grid "color" (linear RGB 0..1) on the same voxels.
    openvdb::Vec3fGrid::Ptr color;
    if (atlas.hasColors()) {
      color = openvdb::Vec3fGrid::create(openvdb::Vec3f(0, 0, 0));
      color->setName("color");
      color->setTransform(transform);
      color->setGridClass(openvdb::GRID_UNKNOWN);
    }
    for (size_t b = 0; b < atlas.brickCount(); ++b)
      for (uint32_t i = 0; i < 512; ++i) {
        uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
        if (!inBand(atlas, b, x, y, z)) continue;
        const openvdb::Coord at = indexOf(atlas, b, x, y, z);
        acc.setValue(at, atlas.distance(b, x, y, z));
        if (color) color->tree().setValue(at, colorOf(atlas.color(b, x, y, z)));
      }
    openvdb::tools::signedFloodFill(grid->tree());
    openvdb::GridPtrVec grids{grid};
    if (color) grids.push_back(color);
    openvdb::io::File file(path);
    file.write(grids);
    file.close();
  } catch (const std::exception& e) {
    return Error{path + ": cannot write: " + e.what()};
  }
  return Ok{};
}

Result<LevelSetProbe> probeLevelSet(const std::string& path) {
  auto grid = readSurface(path);
  if (!grid) return Error{grid.error()};
  LevelSetProbe p;
  p.gridClass = openvdb::GridBase::gridClassToString((*grid)->getGridClass());
  p.voxelSize = (*grid)->voxelSize()[0];
  p.background = (*grid)->background();
  p.activeVoxels = (*grid)->activeVoxelCount();
  try {
    openvdb::io::File file(path);
    file.open();
    p.hasColor = file.hasGrid("color");
    file.close();
  } catch (const std::exception& e) {
    return Error{path + ": " + e.what()};
  }
  return p;
}

Status compareLevelSet(const std::string& path, const BrickAtlas& atlas) {
  auto grid = readSurface(path);
  if (!grid) return Error{grid.error()};
  auto acc = (*grid)->getConstAccessor();
  for (size_t b = 0; b < atlas.brickCount(); ++b)
    for (uint32_t i = 0; i < 512; ++i) {
      uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
      float want = atlas.distance(b, x, y, z), got = acc.getValue(indexOf(atlas, b, x, y, z));
      if (got != want)
        return Error{path + ": brick " + std::to_string(b) + " sample (" + std::to_string(x) + "," +
                     std::to_string(y) + "," + std::to_string(z) + "): " + std::to_string(got) +
                     " in the file, " + std::to_string(want) + " in the atlas"};
    }
  // The colours, where stored, at the voxels of the in-band samples.
  if (atlas.hasColors()) {
    openvdb::Vec3fGrid::Ptr color;
    try {
      openvdb::io::File file(path);
      file.open();
      color = openvdb::gridPtrCast<openvdb::Vec3fGrid>(file.readGrid("color"));
      file.close();
    } catch (const std::exception& e) {
      return Error{path + ": " + e.what()};
    }
    if (!color) return Error{path + ": grid 'color' is not a Vec3fGrid"};
    auto cacc = color->getConstAccessor();
    for (size_t b = 0; b < atlas.brickCount(); ++b)
      for (uint32_t i = 0; i < 512; ++i) {
        uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
        if (!inBand(atlas, b, x, y, z)) continue;
        if (cacc.getValue(indexOf(atlas, b, x, y, z)) != colorOf(atlas.color(b, x, y, z)))
          return Error{path + ": brick " + std::to_string(b) + " sample (" + std::to_string(x) +
                       "," + std::to_string(y) + "," + std::to_string(z) + "): colour differs"};
      }
  }
  // The world position of index (0,0,0) is the atlas's origin.
  openvdb::Vec3d o = (*grid)->indexToWorld(openvdb::Vec3d(0, 0, 0));
  for (int k = 0; k < 3; ++k)
    if (o[k] != atlas.origin[k]) return Error{path + ": the transform's origin differs"};
  return Ok{};
}

}  // namespace bl::vdb
