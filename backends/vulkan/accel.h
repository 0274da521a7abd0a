// accel.h — the render step's acceleration structures: a BLAS of opaque AABB geometry, one
// AABB per leaf brick, built on the GPU from the AABB buffer of the construction (copied on
// the GPU into a build-input buffer: the construction's pools are plain storage buffers without
// device addresses), and a TLAS of one instance of it. Always rebuilt from scratch (no refit):
// each construction may change the brick set.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "buffer.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/render_step.h"
#include "device.h"

namespace bl::vk {

// A buffer with a device address (acceleration structure storage, build inputs, scratch).
// A device-address buffer for acceleration-structure builds and shader binding tables: at
// least 256 bytes (never empty: an atlas without bricks still gets a valid, empty BLAS),
// host-visible (mapped) or device-local.
Result<Buffer> createAddressBuffer(const Device& device, const std::string& name, uint64_t bytes,
                                   VkBufferUsageFlags usage, bool hostVisible);

// AccelSizes: core/gpu/trace_path.h.

class BrickAccel {
 public:
  // Creates the buffers and acceleration structure objects for `desc` over `build`'s AABBs.
  // Requires a device with acceleration structures (Device::hasAccelerationStructures()).
  static Result<std::unique_ptr<BrickAccel>> create(const Device& device, const GpuBuild& build,
                                                    const render::AccelBuildDesc& desc);
  ~BrickAccel();
  BrickAccel(const BrickAccel&) = delete;
  BrickAccel& operator=(const BrickAccel&) = delete;

  // Records the AABB copy, the BLAS build and the TLAS build, with the barriers before each and
  // one after that makes the TLAS readable by compute shaders.
  void record(VkCommandBuffer cmd) const;

  VkAccelerationStructureKHR tlas() const { return m_tlas; }
  const AccelSizes& sizes() const { return m_sizes; }

 private:
  BrickAccel() = default;
  VkDevice m_device = VK_NULL_HANDLE;
  VkBuffer m_sourceAabbs = VK_NULL_HANDLE;  // the construction's AABB buffer
  uint32_t m_primitives = 0;
  uint32_t m_stride = 24;
  Buffer m_input, m_instances, m_scratch, m_blasBuffer, m_tlasBuffer;
  VkDeviceAddress m_scratchAddress =
      0;  // aligned to minAccelerationStructureScratchOffsetAlignment
  VkAccelerationStructureKHR m_blas = VK_NULL_HANDLE, m_tlas = VK_NULL_HANDLE;
  AccelSizes m_sizes;
};

}  // namespace bl::vk
