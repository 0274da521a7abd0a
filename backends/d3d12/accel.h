// accel.h — the render step's acceleration structures on DXR 1.1: a BLAS of opaque procedural
// AABB geometry (D3D12_RAYTRACING_GEOMETRY_TYPE_PROCEDURAL_PRIMITIVE_AABBS, one AABB per leaf
// brick, read in place from the construction's AABB buffer, whose layout — minX minY minZ maxX
// maxY maxZ floats — is D3D12_RAYTRACING_AABB's), and a TLAS of one instance of it translated
// to grid-relative space. Always rebuilt from scratch, as on Vulkan (backends/vulkan/accel.h).
#pragma once
#include <cstdint>
#include <memory>

#include "buffer.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/render_step.h"

namespace bl::d3d12 {

// AccelSizes: core/gpu/trace_path.h.

class BrickAccel {
 public:
  // Creates the result, scratch and instance buffers for `desc` over `build`'s AABBs. Fails
  // with a clear line when the device has no DXR 1.1.
  static Result<std::unique_ptr<BrickAccel>> create(const Device& device, const GpuBuild& build,
                                                    const render::AccelBuildDesc& desc);

  // Records (once: the scratch buffer leaves COMMON) the BLAS build and the TLAS build, with
  // the UAV barriers after each; the AABB
  // buffer must be in NON_PIXEL_SHADER_RESOURCE (GpuBuild::require) before.
  void record(ID3D12GraphicsCommandList4* list) const;

  D3D12_GPU_VIRTUAL_ADDRESS tlas() const { return m_tlas.address(); }
  const AccelSizes& sizes() const { return m_sizes; }

 private:
  BrickAccel() = default;
  D3D12_RAYTRACING_GEOMETRY_DESC m_geometry{};
  Buffer m_instances, m_scratch, m_blas, m_tlas;
  AccelSizes m_sizes;
};

}  // namespace bl::d3d12
