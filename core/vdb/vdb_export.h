// vdb_export.h — the atlas as an OpenVDB level set (docs/FORMATS.md, "OpenVDB level sets"):
// a FloatGrid named "surface", class level set, a linear transform of the atlas's voxel size
// translated to its origin, background = the band, each leaf brick sample at index
// 7 * coord + (x, y, z) (shared face samples once), samples clamped at +-band left inactive
// (they read back as the background, the same value), the inside flood-filled negative; and
// where the atlas stores colours, a Vec3fGrid named "color" (linear RGB 0..1, the stored RGBA8
// / 255) on the same active voxels.
// Built with Debian's libopenvdb-dev where CMake finds it (bl_vdb); without it, every call is
// a one-line error saying so.
#pragma once
#include <string>

#include "../atlas.h"
#include "../result.h"

namespace bl::vdb {

// Whether this build can write .vdb files.
bool available();

// Error: "<path>: cannot write: <reason>", or the missing-OpenVDB line.
Status writeLevelSet(const std::string& path, const BrickAtlas& atlas);

// For the tests: the value of the file's "surface" grid at index (i, j, k), its grid class name
// and voxel size; error "<path>: <reason>".
struct LevelSetProbe {
  std::string gridClass;
  double voxelSize = 0;
  double background = 0;
  uint64_t activeVoxels = 0;
  bool hasColor = false;  // a Vec3f grid "color" beside it
};
Result<LevelSetProbe> probeLevelSet(const std::string& path);
// Every stored sample of the atlas equals the file's value at its index (exactly, as floats);
// error names the first brick and sample that differ.
Status compareLevelSet(const std::string& path, const BrickAtlas& atlas);

}  // namespace bl::vdb
