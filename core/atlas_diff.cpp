#include "atlas_diff.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <unordered_map>

#include "check.h"
#include "shaders/shared/bl_config.h"

namespace bl {
namespace {

using Coord = std::array<uint32_t, 3>;

struct CoordHash {
  size_t operator()(const Coord& c) const {
    uint64_t h = c[0];
    h = h * 0x9E3779B97F4A7C15ull ^ c[1];
    h = h * 0x9E3779B97F4A7C15ull ^ c[2];
    return size_t(h ^ (h >> 29));
  }
};

// Shortest text that reads back as the same value (so "0.02 vs 0.01", not 17 digits).
template <class F>
std::string num(F v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Built with += rather than "(" + ...: GCC 12 gives a false -Wrestrict on the latter.
template <class T>
std::string tupleText(const std::array<T, 3>& v) {
  std::string out = "(";
  for (int i = 0; i < 3; ++i) {
    if (i) out += ", ";
    if constexpr (std::is_floating_point_v<T>)
      out += num(v[i]);
    else
      out += std::to_string(v[i]);
  }
  out += ")";
  return out;
}

std::string coordText(const Coord& c) {
  return tupleText(c);
}

// Global voxel index of a sample: brick c covers voxels 7c .. 7c + 7 per axis.
std::array<uint64_t, 3> voxelOf(const SampleDifference& s) {
  return {uint64_t(s.brick[0]) * BL_BRICK_CELLS + s.x, uint64_t(s.brick[1]) * BL_BRICK_CELLS + s.y,
          uint64_t(s.brick[2]) * BL_BRICK_CELLS + s.z};
}

std::string voxelText(const SampleDifference& s) {
  return tupleText(voxelOf(s));
}

std::string originText(const dvec3& o) {
  return tupleText(o);
}

void compareHeaders(const BrickAtlas& a, const BrickAtlas& b, AtlasDiff& d) {
  // Exact comparison: a build at a different voxel size is a different atlas, however close.
  if (a.voxelSize != b.voxelSize)
    d.headerDifferences.push_back("voxel_size: " + num(a.voxelSize) + " vs " + num(b.voxelSize));
  if (a.origin != b.origin)
    d.headerDifferences.push_back("origin: " + originText(a.origin) + " vs " +
                                  originText(b.origin));
  if (a.leafLevel != b.leafLevel)
    d.headerDifferences.push_back("leaf_level: " + std::to_string(a.leafLevel) + " vs " +
                                  std::to_string(b.leafLevel));
  if (a.band != b.band)
    d.headerDifferences.push_back("band: " + num(a.band) + " vs " + num(b.band));
  if (a.quantBits != b.quantBits)
    d.headerDifferences.push_back("quant_bits: " + std::to_string(a.quantBits) + " vs " +
                                  std::to_string(b.quantBits));
}

void listCoords(std::string& out, const char* title, const std::vector<Coord>& list,
                size_t maxListed) {
  out += std::string(title) + ": " + std::to_string(list.size()) +
         (list.size() == 1 ? " brick\n" : " bricks\n");
  size_t shown = std::min(list.size(), maxListed);
  for (size_t i = 0; i < shown; ++i) out += "  " + coordText(list[i]) + "\n";
  if (list.size() > shown) out += "  ... and " + std::to_string(list.size() - shown) + " more\n";
}

nlohmann::json coordsJson(const std::vector<Coord>& list, size_t maxListed) {
  nlohmann::json j = nlohmann::json::array();
  for (size_t i = 0; i < list.size() && i < maxListed; ++i) j.push_back(list[i]);
  return j;
}

// "#rrggbbaa".
std::string colorText(uint32_t c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", c & 255, c >> 8 & 255, c >> 16 & 255,
                c >> 24 & 255);
  return buf;
}

}  // namespace

bool AtlasDiff::identical() const {
  return headerDifferences.empty() && onlyInA.empty() && onlyInB.empty() && !brickOrderDiffers &&
         differingSamples == 0 && differingColors == 0;
}

AtlasDiff diffAtlases(const BrickAtlas& a, const BrickAtlas& b, size_t maxListed) {
  AtlasDiff d;
  d.maxListed = maxListed;
  d.bricksA = a.brickCount();
  d.bricksB = b.brickCount();
  compareHeaders(a, b, d);

  std::unordered_map<Coord, size_t, CoordHash> indexInB;
  indexInB.reserve(b.brickCount());
  for (size_t i = 0; i < b.brickCount(); ++i) indexInB.emplace(b.coords[i], i);
  std::unordered_map<Coord, size_t, CoordHash> indexInA;
  indexInA.reserve(a.brickCount());
  for (size_t i = 0; i < a.brickCount(); ++i) indexInA.emplace(a.coords[i], i);

  // (index in A, index in B) of every common brick, in A's order.
  std::vector<std::pair<size_t, size_t>> common;
  for (size_t i = 0; i < a.brickCount(); ++i) {
    auto it = indexInB.find(a.coords[i]);
    if (it == indexInB.end())
      d.onlyInA.push_back(a.coords[i]);
    else
      common.emplace_back(i, it->second);
  }
  for (size_t i = 0; i < b.brickCount(); ++i)
    if (!indexInA.count(b.coords[i])) d.onlyInB.push_back(b.coords[i]);
  d.common = common.size();
  for (size_t k = 1; k < common.size(); ++k)
    if (common[k].second < common[k - 1].second) d.brickOrderDiffers = true;

  d.samplesCompared = d.headerDifferences.empty();
  // Colour in one atlas only: reported with the headers, the distances still compared.
  if (a.hasColors() != b.hasColors())
    d.headerDifferences.push_back(std::string("color: ") + (a.hasColors() ? "stored" : "none") +
                                  " vs " + (b.hasColors() ? "stored" : "none"));
  if (!d.samplesCompared) return d;
  BL_CHECK(a.samples.size() == a.brickCount() * BL_BRICK_SAMPLE_COUNT * a.bytesPerSample());
  BL_CHECK(b.samples.size() == b.brickCount() * BL_BRICK_SAMPLE_COUNT * b.bytesPerSample());
  for (auto [ia, ib] : common)
    for (uint32_t i = 0; i < BL_BRICK_SAMPLE_COUNT; ++i) {
      uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
      int32_t qa = a.sample(ia, x, y, z), qb = b.sample(ib, x, y, z);
      if (qa == qb) continue;
      ++d.differingSamples;
      d.maxDifferenceLsb = std::max(d.maxDifferenceLsb, std::abs(qa - qb));
      if (d.firstDifferences.size() < maxListed)
        d.firstDifferences.push_back({a.coords[ia], x, y, z, qa, qb});
    }
  d.colorsCompared = a.hasColors() && b.hasColors();
  if (!d.colorsCompared) return d;
  for (auto [ia, ib] : common)
    for (uint32_t i = 0; i < BL_BRICK_SAMPLE_COUNT; ++i) {
      uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
      uint32_t ca = a.color(ia, x, y, z), cb = b.color(ib, x, y, z);
      if (ca == cb) continue;
      ++d.differingColors;
      for (int k = 0; k < 4; ++k) {
        int32_t va = int32_t(ca >> (8 * k) & 255), vb = int32_t(cb >> (8 * k) & 255);
        if (va == vb) continue;
        ++d.differingChannel[k];
        d.maxChannelDifference[k] =
            std::max(d.maxChannelDifference[k], uint32_t(std::abs(va - vb)));
      }
      if (d.firstColorDifferences.size() < maxListed)
        d.firstColorDifferences.push_back({a.coords[ia], x, y, z, ca, cb});
    }
  return d;
}

bool CoarseDiff::identical() const {
  if (levelsA != levelsB) return false;
  for (const AtlasDiff& d : levels)
    if (!d.identical()) return false;
  return true;
}

CoarseDiff diffCoarseLevels(const BrickAtlas& a, const BrickAtlas& b, size_t maxListed) {
  CoarseDiff d;
  d.levelsA = a.coarser.size();
  d.levelsB = b.coarser.size();
  for (size_t k = 0; k < std::min(d.levelsA, d.levelsB); ++k) {
    const BrickAtlas& ca = a.coarser[k];
    const BrickAtlas& cb = b.coarser[k];
    if (ca.hasSamples() && cb.hasSamples()) {
      d.levels.push_back(diffAtlases(ca, cb, maxListed));
      continue;
    }
    // Header and bricks only: copies with zero samples and no colours.
    auto bricksOnly = [](const BrickAtlas& from) {
      BrickAtlas to;
      to.voxelSize = from.voxelSize;
      to.origin = from.origin;
      to.leafLevel = from.leafLevel;
      to.band = from.band;
      to.quantBits = from.quantBits;
      to.coords = from.coords;
      to.samples.assign(from.brickCount() * BL_BRICK_SAMPLE_COUNT * from.bytesPerSample(), 0);
      return to;
    };
    AtlasDiff level = diffAtlases(bricksOnly(ca), bricksOnly(cb), maxListed);
    if (ca.hasSamples() != cb.hasSamples())
      level.headerDifferences.push_back(std::string("samples: ") +
                                        (ca.hasSamples() ? "stored" : "none") + " vs " +
                                        (cb.hasSamples() ? "stored" : "none"));
    d.levels.push_back(std::move(level));
  }
  return d;
}

std::string coarseDiffToText(const CoarseDiff& d) {
  if (d.identical()) return "coarse levels: identical\n";
  std::string out = "coarse levels: " + std::to_string(d.levelsA) + " in A, " +
                    std::to_string(d.levelsB) + " in B\n";
  for (size_t k = 0; k < d.levels.size(); ++k)
    if (!d.levels[k].identical())
      out += "coarse level " + std::to_string(k) + ":\n" + diffToText(d.levels[k]);
  return out;
}

std::string diffToText(const AtlasDiff& d) {
  std::string out;
  if (d.headerDifferences.empty()) {
    out += "headers: same\n";
  } else {
    out += "headers differ:\n";
    for (const auto& h : d.headerDifferences) out += "  " + h + "\n";
  }
  out += "bricks: " + std::to_string(d.bricksA) + " in A, " + std::to_string(d.bricksB) +
         " in B, " + std::to_string(d.common) + " in both\n";
  listCoords(out, "only in A", d.onlyInA, d.maxListed);
  listCoords(out, "only in B", d.onlyInB, d.maxListed);
  out += d.brickOrderDiffers ? "brick order differs (the order is part of the contract)\n"
                             : "brick order: same\n";
  if (!d.samplesCompared) {
    out += "samples: not compared (the headers differ)\n";
  } else {
    out += "samples: " + std::to_string(d.differingSamples) + " of " +
           std::to_string(d.common * BL_BRICK_SAMPLE_COUNT) + " differ";
    if (d.differingSamples)
      out += ", largest difference " + std::to_string(d.maxDifferenceLsb) + " LSB";
    out += "\n";
    if (!d.firstDifferences.empty()) {
      out += "first differences (brick, sample in brick, voxel: A vs B), " +
             std::to_string(d.firstDifferences.size()) + " shown:\n";
      for (const auto& s : d.firstDifferences)
        out += "  brick " + coordText(s.brick) + " sample " + coordText({s.x, s.y, s.z}) +
               " voxel " + voxelText(s) + ": " + std::to_string(s.a) + " vs " +
               std::to_string(s.b) + "\n";
    }
  }
  if (d.colorsCompared) {
    out += "colours: " + std::to_string(d.differingColors) + " of " +
           std::to_string(d.common * BL_BRICK_SAMPLE_COUNT) + " differ";
    static const char* kChannel[4] = {"r", "g", "b", "a"};
    for (int k = 0; k < 4; ++k)
      if (d.differingChannel[k])
        out += std::string(", ") + kChannel[k] + ": " + std::to_string(d.differingChannel[k]) +
               " (largest " + std::to_string(d.maxChannelDifference[k]) + ")";
    out += "\n";
    for (const auto& c : d.firstColorDifferences)
      out += "  brick " + coordText(c.brick) + " sample " + coordText({c.x, c.y, c.z}) + ": " +
             colorText(c.a) + " vs " + colorText(c.b) + "\n";
  } else if (d.samplesCompared) {
    out += "colours: not stored\n";
  }
  out += d.identical() ? "result: identical\n" : "result: different\n";
  return out;
}

std::string diffToJson(const AtlasDiff& d) {
  nlohmann::json j;
  j["identical"] = d.identical();
  j["header_differences"] = d.headerDifferences;
  j["bricks_a"] = d.bricksA;
  j["bricks_b"] = d.bricksB;
  j["common"] = d.common;
  j["only_in_a_count"] = d.onlyInA.size();
  j["only_in_a"] = coordsJson(d.onlyInA, d.maxListed);
  j["only_in_b_count"] = d.onlyInB.size();
  j["only_in_b"] = coordsJson(d.onlyInB, d.maxListed);
  j["brick_order_differs"] = d.brickOrderDiffers;
  j["samples_compared"] = d.samplesCompared;
  j["differing_samples"] = d.differingSamples;
  j["max_difference_lsb"] = d.maxDifferenceLsb;
  nlohmann::json diffs = nlohmann::json::array();
  for (const auto& s : d.firstDifferences)
    diffs.push_back({{"brick", s.brick},
                     {"sample", {s.x, s.y, s.z}},
                     {"voxel", voxelOf(s)},
                     {"a", s.a},
                     {"b", s.b}});
  j["first_differences"] = diffs;
  j["colors_compared"] = d.colorsCompared;
  j["differing_colors"] = d.differingColors;
  j["differing_color_channels"] = {{"r", d.differingChannel[0]},
                                   {"g", d.differingChannel[1]},
                                   {"b", d.differingChannel[2]},
                                   {"a", d.differingChannel[3]}};
  nlohmann::json colors = nlohmann::json::array();
  for (const auto& c : d.firstColorDifferences)
    colors.push_back({{"brick", c.brick},
                      {"sample", {c.x, c.y, c.z}},
                      {"a", colorText(c.a)},
                      {"b", colorText(c.b)}});
  j["first_color_differences"] = colors;
  return j.dump();
}

}  // namespace bl
