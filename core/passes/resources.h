// resources.h — the GPU resources of a construction, described without any graphics API:
// each backend creates them from these descriptions (backends/<api>/construction.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bl::passes {

// Typed index into ConstructionPlan::resources.
struct ResourceId {
  uint32_t index = UINT32_MAX;
  bool valid() const { return index != UINT32_MAX; }
  friend bool operator==(ResourceId, ResourceId) = default;
};

enum class ResourceKind : uint8_t { Buffer, Image3D };

// The atlas is a signed-normalized image for sampling; passes store the quantized integers
// through an integer view of the same format class (R8_SINT / R16_SINT), so the stored bits are
// exact (a float -> snorm conversion may round either way).
enum class ImageFormat : uint8_t { R8Snorm, R16Snorm };

enum class InitialData : uint8_t {
  Undefined,  // every byte a pass reads was written by an earlier pass
  Upload,     // ResourceDesc::data is copied in before the first pass (the rest is undefined)
};

struct ResourceDesc {
  std::string name;                   // debug name, and the key of BuildReport::memoryBytes
  ResourceKind kind = ResourceKind::Buffer;
  uint64_t bytes = 0;                 // buffers: size in bytes (at least 16, never 0)
  std::array<uint32_t, 3> extent{};   // images: texels per axis
  ImageFormat format = ImageFormat::R8Snorm;
  bool indirectArgs = false;          // read as indirect dispatch arguments
  bool readback = false;              // copied back to the CPU after the build
  InitialData initial = InitialData::Undefined;
  std::vector<uint8_t> data;          // Upload: the first data.size() bytes

  uint64_t sizeInBytes() const {
    if (kind == ResourceKind::Buffer) return bytes;
    uint64_t texelBytes = format == ImageFormat::R16Snorm ? 2 : 1;
    return uint64_t(extent[0]) * extent[1] * extent[2] * texelBytes;
  }
};

}  // namespace bl::passes
