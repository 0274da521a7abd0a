// cmd_info.cpp — `bricklayer info F.brk`: what an atlas file holds (header, bounds, a histogram
// of the stored distances). Exit 0, or 2 on a usage error or an unreadable file.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli.h"
#include "commands.h"
#include "core/atlas_file.h"
#include "shaders/shared/bl_config.h"

namespace bl::app {
namespace {

constexpr int kBins = 8;  // histogram bins over the open interval (-band, +band)

struct SampleStats {
  uint64_t total = 0, clampedNegative = 0, clampedPositive = 0;
  uint64_t bins[kBins] = {};  // bin k: q / qmax in [-1 + k/4, -1 + (k+1)/4)
};

SampleStats sampleStats(const BrickAtlas& a) {
  SampleStats s;
  const int32_t qmax = int32_t(a.qmax());
  for (size_t b = 0; b < a.brickCount(); ++b)
    for (uint32_t i = 0; i < BL_BRICK_SAMPLE_COUNT; ++i) {
      int32_t q = a.sample(b, i % 8, i / 8 % 8, i / 64);
      ++s.total;
      if (q <= -qmax)
        ++s.clampedNegative;
      else if (q >= qmax)
        ++s.clampedPositive;
      else  // q + qmax is in 1 .. 2 qmax - 1: integer arithmetic, so the bin is exact
        ++s.bins[std::min(kBins - 1, (q + qmax) * (kBins / 2) / qmax)];
    }
  return s;
}

// Lower edge of bin k, in units of band.
double binEdge(int k) {
  return -1.0 + 2.0 * k / kBins;
}

struct Bounds {
  dvec3 min{0, 0, 0}, max{0, 0, 0};
};

// World box covered by the bricks: brick c spans voxels 7c .. 7c + 7 per axis.
Bounds worldBounds(const BrickAtlas& a) {
  Bounds w;
  std::array<uint32_t, 3> lo = a.coords[0], hi = a.coords[0];
  for (const auto& c : a.coords)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], c[i]);
      hi[i] = std::max(hi[i], c[i]);
    }
  for (int i = 0; i < 3; ++i) {
    w.min[i] = a.origin[i] + double(lo[i]) * BL_BRICK_CELLS * a.voxelSize;
    w.max[i] = a.origin[i] + (double(hi[i]) + 1) * BL_BRICK_CELLS * a.voxelSize;
  }
  return w;
}

double percent(uint64_t n, uint64_t total) {
  return total ? 100.0 * double(n) / double(total) : 0;
}

}  // namespace

int cmdInfo(const Args& args) {
  CommandLine cl(
      "info", "F.brk [options]",
      "Prints an atlas file's header (version, voxel size, origin, leaf level, band,\n"
      "quantization), its brick count, the world bounds of its bricks, its size in bytes and a\n"
      "histogram of the stored samples: how many are clamped at -band / +band and how the\n"
      "others spread over the band.");
  const JsonFlags json = jsonOptions(cl);
  const auto& files = cl.positionals("FILE", "the .brk file");
  cl.footer("exit status: 0 success, 2 error (bad arguments, unreadable or invalid file)\n");
  if (auto exit = cl.parse(args)) return *exit;
  if (files.size() != 1)
    cl.setError("expected one .brk file, got " + std::to_string(files.size()) +
                " (see bricklayer info --help)");
  if (cl.failed()) return cl.fail();
  auto atlas = readAtlas(files[0]);
  if (!atlas) return failInput("info", atlas.error());
  const BrickAtlas& a = *atlas;
  SampleStats s = sampleStats(a);
  uint64_t inBand = s.total - s.clampedNegative - s.clampedPositive;

  if (json.json) {
    nlohmann::json j;
    j["file"] = files[0];
    j["version"] = atlasFileVersion(a);
    j["voxel_size"] = a.voxelSize;
    j["origin"] = a.origin;
    j["leaf_level"] = a.leafLevel;
    j["band"] = a.band;
    j["quant_bits"] = a.quantBits;
    j["channels"] = atlasChannels(a);
    j["color"] = a.hasColors();
    j["bricks"] = a.brickCount();
    j["bytes"] = atlasFileBytes(a);
    if (a.brickCount()) {
      Bounds w = worldBounds(a);
      j["world_bounds"] = {{"min", w.min}, {"max", w.max}};
    } else {
      j["world_bounds"] = nullptr;
    }
    nlohmann::json bins = nlohmann::json::array();
    for (int k = 0; k < kBins; ++k)
      bins.push_back(
          {{"from", binEdge(k) * a.band}, {"to", binEdge(k + 1) * a.band}, {"count", s.bins[k]}});
    j["samples"] = {{"total", s.total},
                    {"clamped_negative", s.clampedNegative},
                    {"clamped_positive", s.clampedPositive},
                    {"in_band", inBand},
                    {"histogram", bins}};
    std::printf("%s\n", json.dump(j).c_str());
    return 0;
  }

  std::printf("file:         %s\n", files[0].c_str());
  std::printf("version:      %u (%s)\n", atlasFileVersion(a),
              a.hasColors() ? "distance + RGBA8 colour" : "distance only");
  std::printf("voxel size:   %g\n", a.voxelSize);
  std::printf("origin:       (%g, %g, %g)\n", a.origin[0], a.origin[1], a.origin[2]);
  std::printf("leaf level:   %u\n", a.leafLevel);
  std::printf("band:         %g (%g voxels)\n", double(a.band), double(a.band) / a.voxelSize);
  std::printf("quant bits:   %u (qmax %d)\n", a.quantBits, int(a.qmax()));
  std::printf("bricks:       %zu\n", a.brickCount());
  if (a.brickCount()) {
    Bounds w = worldBounds(a);
    std::printf("world bounds: (%g, %g, %g) .. (%g, %g, %g)\n", w.min[0], w.min[1], w.min[2],
                w.max[0], w.max[1], w.max[2]);
  } else {
    std::printf("world bounds: none (no bricks)\n");
  }
  std::printf("bytes:        %llu\n", (unsigned long long)atlasFileBytes(a));
  std::printf("samples:      %llu\n", (unsigned long long)s.total);
  std::printf("  clamped at -band  %12llu  %5.1f%%\n", (unsigned long long)s.clampedNegative,
              percent(s.clampedNegative, s.total));
  std::printf("  in band           %12llu  %5.1f%%\n", (unsigned long long)inBand,
              percent(inBand, s.total));
  for (int k = 0; k < kBins; ++k)
    std::printf("    [%+5.2f, %+5.2f) band %10llu  %5.1f%%\n", binEdge(k), binEdge(k + 1),
                (unsigned long long)s.bins[k], percent(s.bins[k], s.total));
  std::printf("  clamped at +band  %12llu  %5.1f%%\n", (unsigned long long)s.clampedPositive,
              percent(s.clampedPositive, s.total));
  return 0;
}

}  // namespace bl::app
