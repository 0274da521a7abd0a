#include "atlas_file.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <unordered_map>

#include "shaders/shared/bl_config.h"
#include "system_memory.h"

namespace bl {
namespace {

#if defined(__GNUC__)
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
#endif
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

using ull = unsigned long long;

// Little-endian byte writer/reader, one byte at a time, so the file is the same on any host.
struct ByteWriter {
  std::string out;
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(char(uint8_t(v >> (8 * i))));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(char(uint8_t(v >> (8 * i))));
  }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
};

struct ByteReader {
  const uint8_t* data;
  size_t pos = 0;
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t(data[pos++]) << (8 * i);
    return v;
  }
  uint64_t u64() {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= uint64_t(data[pos++]) << (8 * i);
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
};

uint64_t bytesPerBrick(uint32_t quantBits, bool color) {
  return kAtlasBrickRecordBytes + uint64_t(BL_BRICK_SAMPLE_COUNT) * (quantBits / 8) +
         (color ? uint64_t(BL_BRICK_SAMPLE_COUNT) * kAtlasColorBytes : 0);
}

// Header values, in the order a reader meets them in the file.
Status checkHeader(const BrickAtlas& a) {
  if (!std::isfinite(a.voxelSize) || a.voxelSize <= 0)
    return Error{format("voxel size %g is not a finite positive number", a.voxelSize)};
  // The range of the scene key voxel_size: what a build can write, and what keeps the world
  // bounds (origin + 7 * 4^leafLevel * voxel size <= 7.3e13 away) finite.
  if (!(a.voxelSize >= kMinSceneLength && a.voxelSize <= kMaxSceneLength))
    return Error{format("voxel size %g is outside [%g, %g] (the range of a scene's voxel_size)",
                        a.voxelSize, kMinSceneLength, kMaxSceneLength)};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(a.origin[i]))
      return Error{format("origin[%d] %g is not finite", i, a.origin[i])};
    if (std::fabs(a.origin[i]) > kMaxAtlasOrigin)
      return Error{format("origin[%d] %g is outside [-%g, %g] (no scene reaches that far)", i,
                          a.origin[i], kMaxAtlasOrigin, kMaxAtlasOrigin)};
  }
  if (a.leafLevel > BL_MAX_LEVELS)
    return Error{format("leaf level %u exceeds the maximum %u", a.leafLevel, BL_MAX_LEVELS)};
  if (!std::isfinite(a.band) || a.band <= 0)
    return Error{format("band %g is not a finite positive number", double(a.band))};
  if (a.quantBits != 8 && a.quantBits != 16)
    return Error{format("bad quantization bits %u (must be 8 or 16)", a.quantBits)};
  return Ok{};
}

// Coordinates and samples; the header must already be valid.
Status checkBricks(const BrickAtlas& a) {
  uint64_t expected = uint64_t(a.brickCount()) * BL_BRICK_SAMPLE_COUNT * a.bytesPerSample();
  if (a.samples.size() != expected)
    return Error{format("sample array holds %llu bytes, %llu bricks need %llu",
                        ull(a.samples.size()), ull(a.brickCount()), ull(expected))};
  const uint64_t limit = uint64_t(1) << (2 * a.leafLevel);  // 4^leafLevel
  std::unordered_map<uint64_t, size_t> seen;
  seen.reserve(a.brickCount());
  for (size_t b = 0; b < a.brickCount(); ++b) {
    const auto& c = a.coords[b];
    if (c[0] >= limit || c[1] >= limit || c[2] >= limit)
      return Error{
          format("brick %llu: coordinate (%u, %u, %u) out of range for level %u "
                 "(each must be < 4^%u = %llu)",
                 ull(b), c[0], c[1], c[2], a.leafLevel, a.leafLevel, ull(limit))};
    // Coordinates are < 4^10 = 2^20, so three of them pack into one 64-bit key.
    uint64_t key = uint64_t(c[0]) | uint64_t(c[1]) << 21 | uint64_t(c[2]) << 42;
    auto [it, inserted] = seen.emplace(key, b);
    if (!inserted)
      return Error{format("brick %llu: duplicate coordinate (%u, %u, %u) (also brick %llu)", ull(b),
                          c[0], c[1], c[2], ull(it->second))};
  }
  if (!a.colors.empty() && a.colors.size() != uint64_t(a.brickCount()) * BL_BRICK_SAMPLE_COUNT)
    return Error{format("colour array holds %llu entries, %llu bricks need %llu",
                        ull(a.colors.size()), ull(a.brickCount()),
                        ull(uint64_t(a.brickCount()) * BL_BRICK_SAMPLE_COUNT))};
  const int32_t qmax = a.quantBits == 16 ? 32767 : 127;
  for (size_t b = 0; b < a.brickCount(); ++b)
    for (uint32_t i = 0; i < BL_BRICK_SAMPLE_COUNT; ++i) {
      uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
      int32_t q = a.sample(b, x, y, z);
      if (q < -qmax || q > qmax)
        return Error{format("brick %llu sample (%u, %u, %u): value %d outside -%d..%d", ull(b), x,
                            y, z, q, qmax, qmax)};
    }
  return Ok{};
}

}  // namespace

uint32_t atlasFileVersion(const BrickAtlas& atlas) {
  return atlas.colors.empty() ? 1 : 2;
}
uint32_t atlasChannels(const BrickAtlas& atlas) {
  return atlas.colors.empty() ? kAtlasChannels : kAtlasChannelsWithColor;
}

Status checkAtlas(const BrickAtlas& atlas) {
  if (Status s = checkHeader(atlas); !s) return s;
  return checkBricks(atlas);
}

uint64_t atlasFileBytes(const BrickAtlas& atlas) {
  return kAtlasHeaderBytes +
         uint64_t(atlas.brickCount()) * bytesPerBrick(atlas.quantBits, !atlas.colors.empty());
}

std::string encodeAtlas(const BrickAtlas& a) {
  ByteWriter w;
  w.out.reserve(size_t(atlasFileBytes(a)));
  w.out.append(kAtlasMagic, sizeof kAtlasMagic);
  w.u32(atlasFileVersion(a));
  w.u32(kAtlasHeaderBytes);
  w.f64(a.voxelSize);
  for (double o : a.origin) w.f64(o);
  w.u32(a.leafLevel);
  w.f32(a.band);
  w.u32(a.quantBits);
  w.u32(atlasChannels(a));
  w.u64(a.brickCount());
  for (const auto& c : a.coords) {
    w.u32(c[0]);
    w.u32(c[1]);
    w.u32(c[2]);
    w.u32(a.leafLevel);
  }
  // BrickAtlas already stores samples as int8 or int16 little-endian bytes: the file layout.
  w.out.append(reinterpret_cast<const char*>(a.samples.data()), a.samples.size());
  for (uint32_t c : a.colors) w.u32(c);  // r, g, b, a bytes in that order
  return std::move(w.out);
}

namespace {

// What the 72-byte header says: the atlas's header fields, its brick count, whether it has
// colours and the size of the whole file.
struct AtlasHeader {
  BrickAtlas atlas;  // no bricks yet
  uint64_t count = 0;
  bool color = false;
  uint64_t fileBytes = 0;
};

Error trailingBytesError(uint64_t found, uint64_t expected, uint64_t count) {
  return Error{format("%llu trailing bytes: expected %llu bytes for %llu bricks, found %llu",
                      ull(found - expected), ull(expected), ull(count), ull(found))};
}

// The header of the `size` bytes at data (the file's first bytes, or all of it), validated.
Result<AtlasHeader> decodeHeader(const uint8_t* data, size_t size) {
  const ull found = size;
  if (size > 0 && std::memcmp(data, kAtlasMagic, std::min(size, sizeof kAtlasMagic)) != 0)
    return Error{"bad magic (not a .brk atlas file: it does not start with \"BRKLAYER\")"};
  ByteReader r{data, sizeof kAtlasMagic};
  uint32_t version = 0;
  if (size >= 12) {
    version = r.u32();
    if (version < 1 || version > kAtlasFileVersion)
      return Error{format("unsupported version %u (this build reads versions 1 to %u)", version,
                          kAtlasFileVersion)};
  }
  if (size < kAtlasHeaderBytes)
    return Error{format("truncated file: expected at least %u bytes (the header), found %llu",
                        kAtlasHeaderBytes, found)};
  uint32_t headerBytes = r.u32();
  if (headerBytes != kAtlasHeaderBytes)
    return Error{
        format("bad header size %u (version %u has %u)", headerBytes, version, kAtlasHeaderBytes)};
  AtlasHeader h;
  BrickAtlas& a = h.atlas;
  a.voxelSize = r.f64();
  for (double& o : a.origin) o = r.f64();
  a.leafLevel = r.u32();
  a.band = r.f32();
  a.quantBits = r.u32();
  uint32_t channels = r.u32();
  h.count = r.u64();
  if (Status s = checkHeader(a); !s) return s.failure();
  if (version == 1 && channels != kAtlasChannels)
    return Error{format("unsupported channel count %u (version 1 stores %u: distance)", channels,
                        kAtlasChannels)};
  if (version == 2 && channels != kAtlasChannelsWithColor)
    return Error{format("unsupported channel count %u (version 2 stores %u: distance, colour)",
                        channels, kAtlasChannelsWithColor)};
  h.color = channels == kAtlasChannelsWithColor;
  // The writer stores an atlas without bricks (so without colours) as version 1: one file per
  // atlas, so that what is read writes back to the same bytes.
  if (h.color && h.count == 0)
    return Error{"version 2 with no bricks (an empty atlas is written as version 1)"};
  const uint64_t perBrick = bytesPerBrick(a.quantBits, h.color);
  if (h.count > (UINT64_MAX - kAtlasHeaderBytes) / perBrick)
    return Error{format("brick count %llu is too large", ull(h.count))};
  h.fileBytes = kAtlasHeaderBytes + h.count * perBrick;
  return h;
}

}  // namespace

Result<BrickAtlas> decodeAtlas(const uint8_t* data, size_t size) {
  auto header = decodeHeader(data, size);
  if (!header) return header.failure();
  const ull found = size;
  const uint64_t count = header->count, expected = header->fileBytes;
  const bool color = header->color;
  BrickAtlas a = std::move(header->atlas);
  ByteReader r{data, kAtlasHeaderBytes};
  if (found < expected)
    return Error{format("truncated file: expected %llu bytes for %llu bricks, found %llu",
                        ull(expected), ull(count), found)};
  if (found > expected) return trailingBytesError(found, expected, count);
  a.coords.resize(size_t(count));
  for (size_t b = 0; b < count; ++b) {
    auto& c = a.coords[b];
    c = {r.u32(), r.u32(), r.u32()};
    uint32_t level = r.u32();
    if (level != a.leafLevel)
      return Error{format("brick %llu: level %u != leaf level %u", ull(b), level, a.leafLevel)};
  }
  const size_t sampleBytes = size_t(count) * BL_BRICK_SAMPLE_COUNT * a.bytesPerSample();
  a.samples.assign(data + r.pos, data + r.pos + sampleBytes);
  r.pos += sampleBytes;
  if (color) {
    a.colors.resize(size_t(count) * BL_BRICK_SAMPLE_COUNT);
    for (uint32_t& c : a.colors) c = r.u32();
  }
  if (Status s = checkBricks(a); !s) return Error{s.error()};
  return a;
}

Status writeAtlas(const std::string& path, const BrickAtlas& atlas) {
  auto fail = [&](const std::string& reason) {
    return Status(Error{path + ": cannot write: " + reason});
  };
  try {
    if (Status s = checkAtlas(atlas); !s) return fail("invalid atlas: " + s.error());
    std::string bytes = encodeAtlas(atlas);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return fail(std::strerror(errno));
    bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    int writeErrno = errno;
    bool closed = std::fclose(f) == 0;
    if (!written) return fail(std::strerror(writeErrno));
    if (!closed) return fail(std::strerror(errno));
    return Ok{};
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

Result<BrickAtlas> readAtlas(const std::string& path) {
  try {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return Error{path + ": cannot open: " + std::strerror(errno)};
    // Read in chunks rather than trusting a reported size (pipes, /dev/stdin), and never more
    // than the header implies, plus one byte to tell that more follows: an endless pipe
    // (`cat /dev/zero`) after a valid header is an error once that size is passed.
    std::vector<uint8_t> bytes;
    uint8_t chunk[1 << 16];
    auto readUpTo = [&](uint64_t want) {
      while (bytes.size() < want) {
        size_t n = std::fread(chunk, 1, size_t(std::min<uint64_t>(sizeof chunk, want - bytes.size())), f);
        if (n == 0) break;
        bytes.insert(bytes.end(), chunk, chunk + n);
      }
    };
    auto finish = [&]() -> Status {
      int readErrno = errno;
      bool failed = std::ferror(f) != 0;
      std::fclose(f);
      f = nullptr;
      if (failed) return Error{path + ": cannot read: " + std::strerror(readErrno)};
      return Ok{};
    };
    readUpTo(kAtlasHeaderBytes);
    if (bytes.size() == kAtlasHeaderBytes) {
      auto header = decodeHeader(bytes.data(), bytes.size());
      if (!header) {
        std::fclose(f);
        return header.failure(path + ": ");
      }
      const MemoryLimit memory = availableMemory();
      if (header->fileBytes > memory.bytes) {
        std::fclose(f);
        return Error{path + ": the header's " + std::to_string(header->count) + " bricks need " +
                     bytesText(header->fileBytes) + ", more than the " + bytesText(memory.bytes) +
                     " available (" + memory.source + ")"};
      }
      readUpTo(std::min<uint64_t>(header->fileBytes, UINT64_MAX - 1) + 1);
      if (bytes.size() > header->fileBytes) {
        std::fclose(f);
        // A file: how much follows (its size); a pipe: only that something does.
        std::error_code ec;
        const bool regular = std::filesystem::is_regular_file(path, ec);
        const uint64_t found = regular ? std::filesystem::file_size(path, ec) : 0;
        if (regular && !ec && found > header->fileBytes)
          return Error{path + ": " +
                       trailingBytesError(found, header->fileBytes, header->count).message};
        return Error{path + ": " +
                     format("trailing bytes: the input goes on past the %llu bytes the header "
                            "implies for %llu bricks",
                            ull(header->fileBytes), ull(header->count))};
      }
    }
    if (Status s = finish(); !s) return s.failure();
    auto atlas = decodeAtlas(bytes.data(), bytes.size());
    if (!atlas) return atlas.failure(path + ": ");
    return atlas;
  } catch (const std::exception& e) {
    return Error{path + ": cannot read: " + e.what()};
  }
}

}  // namespace bl
