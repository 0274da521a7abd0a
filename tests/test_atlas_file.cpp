// The .brk file: round trips, exact bytes (host-endianness independent), every class of
// corrupt file, truncation at every offset and random header corruption (never a crash).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/atlas_file.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using namespace bl;

namespace {

// A small valid atlas built by hand: `count` distinct bricks, deterministic samples.
BrickAtlas makeAtlas(uint32_t bits, uint32_t count, uint32_t seed = 1) {
  BrickAtlas a;
  a.voxelSize = 0.02;
  a.origin = {-1.5, -1.0, 0.25};
  a.leafLevel = 3;  // coordinates < 64
  a.band = 0.08f;
  a.quantBits = bits;
  a.samples.resize(size_t(count) * 512 * (bits / 8));
  std::mt19937 rng(seed);
  const int32_t qmax = bits == 16 ? 32767 : 127;
  std::uniform_int_distribution<int32_t> value(-qmax, qmax);
  for (uint32_t b = 0; b < count; ++b) {
    a.coords.push_back({b % 64, (b / 64) % 64, (7 * b + 3) % 64});
    for (uint32_t i = 0; i < 512; ++i) a.setSample(b, i % 8, i / 8 % 8, i / 64, value(rng));
  }
  return a;
}

Result<BrickAtlas> decode(const std::string& bytes) {
  return decodeAtlas(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

void putU32(std::string& s, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + i] = char(uint8_t(v >> (8 * i)));
}
void putU64(std::string& s, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) s[at + i] = char(uint8_t(v >> (8 * i)));
}
void putF64(std::string& s, size_t at, double v) {
  putU64(s, at, std::bit_cast<uint64_t>(v));
}
void putF32(std::string& s, size_t at, float v) {
  putU32(s, at, std::bit_cast<uint32_t>(v));
}

// Header field offsets (docs/FORMATS.md).
constexpr size_t kVersionAt = 8, kHeaderSizeAt = 12, kVoxelAt = 16, kOriginAt = 24,
                 kLeafLevelAt = 48, kBandAt = 52, kQuantAt = 56, kChannelsAt = 60, kCountAt = 64,
                 kRecordsAt = 72;

// Decoding must fail with a one-line reason containing `expect`.
void expectRejected(const std::string& bytes, const std::string& expect) {
  auto r = decode(bytes);
  ASSERT_FALSE(r.ok()) << "accepted, expected: " << expect;
  EXPECT_NE(r.error().find(expect), std::string::npos) << r.error();
  EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
}

void expectSameAtlas(const BrickAtlas& a, const BrickAtlas& b) {
  EXPECT_EQ(a.voxelSize, b.voxelSize);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.leafLevel, b.leafLevel);
  EXPECT_EQ(a.band, b.band);
  EXPECT_EQ(a.quantBits, b.quantBits);
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_EQ(a.samples, b.samples);
}

}  // namespace

TEST(AtlasFile, RoundTrip8Bit) {
  BrickAtlas a = makeAtlas(8, 100);
  a.setSample(3, 1, 2, 3, -127);
  a.setSample(4, 7, 7, 7, 127);
  std::string path = tempPath("rt8.brk");
  ASSERT_TRUE(writeAtlas(path, a).ok());
  auto b = readAtlas(path);
  ASSERT_TRUE(b.ok()) << b.error();
  expectSameAtlas(a, *b);
  EXPECT_EQ(std::filesystem::file_size(path), atlasFileBytes(a));
  EXPECT_EQ(atlasFileBytes(a), 72u + 100u * (16 + 512));
}

TEST(AtlasFile, RoundTrip16Bit) {
  BrickAtlas a = makeAtlas(16, 70, 7);
  a.setSample(0, 0, 0, 0, -32767);
  a.setSample(69, 7, 7, 7, 32767);
  std::string path = tempPath("rt16.brk");
  ASSERT_TRUE(writeAtlas(path, a).ok());
  auto b = readAtlas(path);
  ASSERT_TRUE(b.ok()) << b.error();
  expectSameAtlas(a, *b);
  EXPECT_EQ(b->sample(0, 0, 0, 0), -32767);
  EXPECT_EQ(b->sample(69, 7, 7, 7), 32767);
  EXPECT_EQ(std::filesystem::file_size(path), 72u + 70u * (16 + 1024));
}

TEST(AtlasFile, EmptyAtlasRoundTrips) {
  BrickAtlas a = makeAtlas(8, 0);
  auto b = decode(encodeAtlas(a));
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(b->brickCount(), 0u);
  EXPECT_EQ(encodeAtlas(a).size(), 72u);
}

// The exact bytes of a one-brick file: little-endian whatever the host.
TEST(AtlasFile, ExactBytes) {
  BrickAtlas a;
  a.voxelSize = 0.5;             // 0x3FE0000000000000
  a.origin = {1.0, -2.0, 0.25};  // 0x3FF0..., 0xC000..., 0x3FD0...
  a.leafLevel = 2;
  a.band = 0.5f;  // 0x3F000000
  a.quantBits = 16;
  a.coords = {{1, 2, 3}};
  a.samples.assign(1024, 0);
  a.setSample(0, 0, 0, 0, -2);      // FE FF
  a.setSample(0, 1, 0, 0, 0x1234);  // 34 12
  a.setSample(0, 7, 7, 7, -32767);  // 01 80 at sample index 511
  std::string s = encodeAtlas(a);
  ASSERT_EQ(s.size(), 72u + 16u + 1024u);
  // clang-format off
  const std::vector<uint8_t> header = {
      'B', 'R', 'K', 'L', 'A', 'Y', 'E', 'R',             // magic
      1, 0, 0, 0,                                         // version
      72, 0, 0, 0,                                        // header size
      0, 0, 0, 0, 0, 0, 0xE0, 0x3F,                       // voxel size 0.5
      0, 0, 0, 0, 0, 0, 0xF0, 0x3F,                       // origin x 1.0
      0, 0, 0, 0, 0, 0, 0x00, 0xC0,                       // origin y -2.0
      0, 0, 0, 0, 0, 0, 0xD0, 0x3F,                       // origin z 0.25
      2, 0, 0, 0,                                         // leaf level
      0, 0, 0, 0x3F,                                      // band 0.5f
      16, 0, 0, 0,                                        // quant bits
      1, 0, 0, 0,                                         // channels
      1, 0, 0, 0, 0, 0, 0, 0,                             // brick count
      1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 2, 0, 0, 0,     // record {1, 2, 3, level 2}
      0xFE, 0xFF, 0x34, 0x12};                            // samples 0 and 1
  // clang-format on
  for (size_t i = 0; i < header.size(); ++i) EXPECT_EQ(uint8_t(s[i]), header[i]) << "byte " << i;
  EXPECT_EQ(uint8_t(s[88 + 2 * 511]), 0x01);
  EXPECT_EQ(uint8_t(s[88 + 2 * 511 + 1]), 0x80);
  for (size_t i = 88 + 4; i < 88 + 2 * 511; ++i) EXPECT_EQ(s[i], 0) << "byte " << i;

  // And an 8-bit sample is one two's complement byte.
  a.quantBits = 8;
  a.samples.assign(512, 0);
  a.setSample(0, 0, 0, 0, -1);
  a.setSample(0, 0, 1, 0, -127);  // index 8
  s = encodeAtlas(a);
  ASSERT_EQ(s.size(), 72u + 16u + 512u);
  EXPECT_EQ(uint8_t(s[kQuantAt]), 8);
  EXPECT_EQ(uint8_t(s[88]), 0xFF);
  EXPECT_EQ(uint8_t(s[88 + 8]), 0x81);
}

TEST(AtlasFile, RejectsBadMagic) {
  std::string s = encodeAtlas(makeAtlas(8, 2));
  s[0] = 'X';
  expectRejected(s, "bad magic");
  expectRejected("PNG", "bad magic");
  expectRejected(std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, '\0'), "bad magic");
}

TEST(AtlasFile, RejectsUnsupportedVersion) {
  std::string s = encodeAtlas(makeAtlas(8, 2));
  putU32(s, kVersionAt, 3);
  expectRejected(s, "unsupported version 3");
  putU32(s, kVersionAt, 0);
  expectRejected(s, "unsupported version 0");
  // Reported even when the rest of the header is missing (a later version may be longer).
  expectRejected(s.substr(0, 20), "unsupported version");
}

TEST(AtlasFile, RejectsBadHeaderFields) {
  const std::string good = encodeAtlas(makeAtlas(8, 3));
  auto with = [&](auto edit) {
    std::string s = good;
    edit(s);
    return s;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  expectRejected(with([](std::string& s) { putU32(s, kHeaderSizeAt, 64); }), "header size 64");
  for (double v : {0.0, -0.02, nan, inf, -inf})
    expectRejected(with([&](std::string& s) { putF64(s, kVoxelAt, v); }), "voxel size");
  expectRejected(with([&](std::string& s) { putF64(s, kOriginAt + 8, nan); }), "origin[1]");
  expectRejected(with([&](std::string& s) { putF64(s, kOriginAt + 16, inf); }), "origin[2]");
  expectRejected(with([](std::string& s) { putU32(s, kLeafLevelAt, 11); }), "leaf level 11");
  for (float v : {0.0f, -1.0f, float(nan), float(inf)})
    expectRejected(with([&](std::string& s) { putF32(s, kBandAt, v); }), "band");
  for (uint32_t bits : {0u, 4u, 12u, 32u, 0xFFFFFFFFu})
    expectRejected(with([&](std::string& s) { putU32(s, kQuantAt, bits); }),
                   "bad quantization bits " + std::to_string(bits));
  expectRejected(with([](std::string& s) { putU32(s, kChannelsAt, 4); }), "channel count 4");
  expectRejected(with([](std::string& s) { putU64(s, kCountAt, ~uint64_t(0)); }), "brick count");
  // A count that fits in memory arithmetic but not in the file: truncated, no huge allocation.
  expectRejected(with([](std::string& s) { putU64(s, kCountAt, uint64_t(1) << 40); }),
                 "truncated file");
}

// Issue 13, defect 5: a voxel size of DBL_MAX passed (finite, > 0), gave infinite world bounds
// in `info`, and `render` then failed on the camera ("--eye and --target must differ").
TEST(AtlasFile, RejectsVoxelSizeAndOriginOutsideTheSceneRange) {
  const std::string good = encodeAtlas(makeAtlas(8, 3));
  auto with = [&](size_t at, double v) {
    std::string s = good;
    putF64(s, at, v);
    return s;
  };
  const double max = std::numeric_limits<double>::max();
  for (double v : {max, 1e8, 9.9e-7, std::numeric_limits<double>::denorm_min()})
    expectRejected(with(kVoxelAt, v), "is outside [1e-06, 1e+07]");
  for (double v : {1e-6, 1e7}) EXPECT_TRUE(decode(with(kVoxelAt, v)).ok()) << v;
  expectRejected(with(kOriginAt, max), "origin[0]");
  expectRejected(with(kOriginAt + 16, -1.5e15), "origin[2]");
  EXPECT_TRUE(decode(with(kOriginAt + 8, -1e15)).ok());
  // Nothing that readAtlas rejects gets written either.
  BrickAtlas a = makeAtlas(8, 3);
  a.voxelSize = max;
  EXPECT_FALSE(writeAtlas(tempPath("dbl_max.brk"), a).ok());
}

TEST(AtlasFile, RejectsTruncationAtEveryOffset) {
  const BrickAtlas a = makeAtlas(16, 3);
  const std::string good = encodeAtlas(a);
  for (size_t n = 0; n < good.size(); ++n) {
    auto r = decode(good.substr(0, n));
    ASSERT_FALSE(r.ok()) << "accepted a file cut to " << n << " bytes";
    EXPECT_NE(r.error().find("truncated file"), std::string::npos) << n << ": " << r.error();
    EXPECT_NE(r.error().find("found " + std::to_string(n)), std::string::npos) << r.error();
    if (n >= 72) {
      EXPECT_NE(r.error().find("expected " + std::to_string(good.size()) + " bytes"),
                std::string::npos)
          << r.error();
    }
  }
}

TEST(AtlasFile, RejectsTrailingBytes) {
  std::string s = encodeAtlas(makeAtlas(8, 2)) + std::string(5, '\0');
  expectRejected(s, "5 trailing bytes");
}

TEST(AtlasFile, RejectsBadBrickRecords) {
  const std::string good = encodeAtlas(makeAtlas(8, 5));
  std::string s = good;
  putU32(s, kRecordsAt + 16 * 2 + 12, 2);  // brick 2's level
  expectRejected(s, "brick 2: level 2 != leaf level 3");
  s = good;
  putU32(s, kRecordsAt + 16 * 4 + 4, 64);  // brick 4's y = 4^3
  expectRejected(s, "brick 4: coordinate (4, 64, ");
  expectRejected(s, "out of range for level 3");
  s = good;
  putU32(s, kRecordsAt + 16 * 1, 0xFFFFFFFFu);
  expectRejected(s, "out of range");
  s = good;
  for (int i = 0; i < 3; ++i)  // brick 3 := brick 1's coordinate
    putU32(s, kRecordsAt + 16 * 3 + 4 * i, good[kRecordsAt + 16 + 4 * i]);
  expectRejected(s, "brick 3: duplicate coordinate");
  expectRejected(s, "(also brick 1)");
}

TEST(AtlasFile, RejectsSamplesOutsideQmax) {
  std::string s = encodeAtlas(makeAtlas(8, 2));
  s[72 + 32 + 512 + 9] = char(0x80);  // brick 1, sample index 9 = (1, 1, 0): -128
  expectRejected(s, "brick 1 sample (1, 1, 0): value -128 outside -127..127");
  s = encodeAtlas(makeAtlas(16, 2));
  s[72 + 32 + 2 * 64] = 0;
  s[72 + 32 + 2 * 64 + 1] = char(0x80);  // brick 0, index 64 = (0, 0, 1): -32768
  expectRejected(s, "value -32768 outside -32767..32767");
}

// Random bit flips in the header and records: every outcome is a valid atlas or a one-line error.
TEST(AtlasFile, RandomCorruptionNeverCrashes) {
  const std::string good = encodeAtlas(makeAtlas(8, 4));
  std::mt19937 rng(1234);
  int rejected = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string s = good;
    int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      size_t at = rng() % (kRecordsAt + 16 * 4);
      s[at] = char(uint8_t(s[at]) ^ uint8_t(1u << (rng() % 8)));
    }
    auto r = decode(s);
    if (!r.ok()) {
      ++rejected;
      EXPECT_FALSE(r.error().empty());
      EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
    } else {
      EXPECT_TRUE(checkAtlas(*r).ok());
    }
  }
  EXPECT_GT(rejected, 10000);  // most flips hit a checked field
}

TEST(AtlasFile, ReadErrorsNameThePath) {
  std::string missing = tempPath("does_not_exist.brk");
  std::filesystem::remove(missing);
  auto r = readAtlas(missing);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind(missing + ": cannot open: ", 0), 0u) << r.error();

  std::string bad = tempPath("bad_magic.brk");
  std::FILE* f = std::fopen(bad.c_str(), "wb");
  ASSERT_TRUE(f);
  std::fputs("not an atlas at all, just some text\n", f);
  std::fclose(f);
  r = readAtlas(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind(bad + ": bad magic", 0), 0u) << r.error();

  std::string dir = tempPath("a_directory.brk");
  std::filesystem::create_directories(dir);
  r = readAtlas(dir);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind(dir + ": ", 0), 0u) << r.error();
}

TEST(AtlasFile, WriteErrors) {
  std::string path = tempPath("no_such_dir/x.brk");
  Status s = writeAtlas(path, makeAtlas(8, 1));
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().rfind(path + ": cannot write: ", 0), 0u) << s.error();

  // An inconsistent atlas is refused rather than written as a file readAtlas would reject.
  BrickAtlas a = makeAtlas(8, 2);
  a.samples.pop_back();
  path = tempPath("inconsistent.brk");
  s = writeAtlas(path, a);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cannot write: invalid atlas: sample array"), std::string::npos)
      << s.error();
  a = makeAtlas(8, 2);
  a.coords[1] = a.coords[0];
  EXPECT_NE(writeAtlas(path, a).error().find("duplicate coordinate"), std::string::npos);
  a = makeAtlas(8, 2);
  a.quantBits = 12;
  EXPECT_NE(writeAtlas(path, a).error().find("bad quantization bits 12"), std::string::npos);
}
