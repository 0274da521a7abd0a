// atlas_file.h — the .brk atlas file: a fixed little-endian header, the brick coordinates, then
// the quantized samples (layout in docs/FORMATS.md, "Atlas file (.brk)"). Reading validates
// everything and never trusts the file: a corrupt file is a one-line error, never a crash.
#pragma once
#include <cstdint>
#include <string>

#include "atlas.h"
#include "result.h"

namespace bl {

constexpr char kAtlasMagic[8] = {'B', 'R', 'K', 'L', 'A', 'Y', 'E', 'R'};
// Version 1: distances only. Version 2 (written when the atlas has colours): the same header
// with channels = 2, and after the distance samples one RGBA8 colour per sample (4 bytes, brick
// order, samples in the same order). Both are read; an atlas without colours is written as
// version 1, so older readers still read it.
constexpr uint32_t kAtlasFileVersion = 2;  // the newest this build reads and writes
// magic 8 + version 4 + header size 4 + voxel size 8 + origin 24 + leaf level 4 + band 4
// + quant bits 4 + channels 4 + brick count 8.
constexpr uint32_t kAtlasHeaderBytes = 72;
constexpr uint32_t kAtlasBrickRecordBytes = 16;  // u32 x, y, z, level
constexpr uint32_t kAtlasChannels = 1;           // distance only (version 1)
constexpr uint32_t kAtlasChannelsWithColor = 2;  // distance + RGBA8 colour (version 2)
constexpr uint32_t kAtlasColorBytes = 4;         // per sample
// The version and channel count the atlas is written with.
uint32_t atlasFileVersion(const BrickAtlas& atlas);
uint32_t atlasChannels(const BrickAtlas& atlas);
// Largest |origin| component accepted, world units. A scene's surface lies within 1e7 + 1e7 x
// 1e7 (position + size x scale, docs/FORMATS.md) of the world origin, and the grid's origin
// one voxel (<= 1e7) beyond that.
constexpr double kMaxAtlasOrigin = 1e15;

// Writes the atlas; error: "<path>: cannot write: <reason>" (also when the atlas itself is
// inconsistent, so that nothing is written that readAtlas would reject).
Status writeAtlas(const std::string& path, const BrickAtlas& atlas);

// Reads and validates a .brk file; error: "<path>: <reason>" (one line).
Result<BrickAtlas> readAtlas(const std::string& path);

// The same two steps on bytes in memory (the file functions are thin over these).
std::string encodeAtlas(const BrickAtlas& atlas);  // the atlas must pass checkAtlas
// Error: the reason only (no path).
Result<BrickAtlas> decodeAtlas(const uint8_t* data, size_t size);

// The checks that do not depend on the byte layout: voxel size in [1e-6, 1e7] (the scene's
// range), finite positive band, |origin| <= kMaxAtlasOrigin, leaf level <= BL_MAX_LEVELS, quant
// bits 8 or 16, sample array size, coordinates < 4^leafLevel, no duplicate coordinates, every
// sample within -qmax..qmax. Error: the reason only.
Status checkAtlas(const BrickAtlas& atlas);

// Size in bytes of the atlas's .brk file.
uint64_t atlasFileBytes(const BrickAtlas& atlas);

}  // namespace bl
