// atlas_diff.h — compares two atlases brick by brick and sample by sample (`bricklayer diff`).
//
// Bricks are matched by coordinate, not by position. Samples are compared only for bricks in
// both atlases, and only when the headers (voxel size, origin, leaf level, band, quant bits)
// are equal: otherwise the stored integers do not mean the same distances. Brick ORDER is part
// of the contract (a GPU build must emit the CPU reference's order), so two atlases with the
// same bricks and samples in a different order are reported as different ("brick order
// differs"). docs/FORMATS.md documents these rules and the CLI's exit codes.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "atlas.h"

namespace bl {

struct SampleDifference {
  std::array<uint32_t, 3> brick;  // brick coordinate
  uint32_t x, y, z;               // sample within the brick, 0..7
  int32_t a, b;                   // stored values (LSB)
};

struct ColorDifference {
  std::array<uint32_t, 3> brick;
  uint32_t x, y, z;
  uint32_t a, b;  // RGBA8
};

struct AtlasDiff {
  std::vector<std::string> headerDifferences;  // e.g. "voxel_size: 0.02 vs 0.01"
  uint64_t bricksA = 0, bricksB = 0, common = 0;
  std::vector<std::array<uint32_t, 3>> onlyInA, onlyInB;  // all of them, in A's / B's order
  // The common bricks appear in a different relative order in A and in B.
  bool brickOrderDiffers = false;
  bool samplesCompared = false;  // false when the headers differ
  uint64_t differingSamples = 0;
  int32_t maxDifferenceLsb = 0;                    // largest |a - b|
  std::vector<SampleDifference> firstDifferences;  // the first maxListed, in A's brick order
  // Colours (when both atlases store them; one with and one without is a header difference).
  bool colorsCompared = false;
  uint64_t differingColors = 0;                   // samples whose RGBA8 differs
  std::array<uint64_t, 4> differingChannel{};      // per channel r, g, b, a
  std::array<uint32_t, 4> maxChannelDifference{};  // largest |a - b| per channel
  std::vector<ColorDifference> firstColorDifferences;
  size_t maxListed = 10;  // how many entries of each list the text / JSON reports print

  bool identical() const;
};

AtlasDiff diffAtlases(const BrickAtlas& a, const BrickAtlas& b, size_t maxListed = 10);

// The LOD levels of two builds (BrickAtlas::coarser, BuildOptions::lod): level k of each, as
// diffAtlases compares atlases (each level is an atlas of its own: header, bricks in order,
// samples, colours), for every level both have; a level whose samples one build kept on the GPU
// is compared by header and bricks, with a "samples" header difference when only one has them.
// Edit counts are not compared (culled and unculled lists differ in length). `bricklayer diff`
// compares only the leaves: .brk files store no coarse levels; the tests use this.
struct CoarseDiff {
  size_t levelsA = 0, levelsB = 0;  // coarser.size() of each
  std::vector<AtlasDiff> levels;    // [k]: coarser[k], for k < min(levelsA, levelsB)
  bool identical() const;
};
CoarseDiff diffCoarseLevels(const BrickAtlas& a, const BrickAtlas& b, size_t maxListed = 10);
// "coarse levels: identical", or the level counts and each differing level's diffToText.
std::string coarseDiffToText(const CoarseDiff& d);
// Human-readable report, several lines ending in "result: identical" or "result: different".
std::string diffToText(const AtlasDiff& d);
// One JSON object (lists cut to maxListed; counts are always complete).
std::string diffToJson(const AtlasDiff& d);

}  // namespace bl
