// accel.cpp — BLAS + TLAS builds (see accel.h).
#include "accel.h"

#include <algorithm>
#include <cstring>

#include "commands.h"
#include "core/align_up.h"

namespace bl::d3d12 {

namespace {
D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_INPUTS blasInputs(
    const D3D12_RAYTRACING_GEOMETRY_DESC* geometry) {
  D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_INPUTS in{};
  in.Type = D3D12_RAYTRACING_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL;
  in.Flags = D3D12_RAYTRACING_ACCELERATION_STRUCTURE_BUILD_FLAG_PREFER_FAST_TRACE;
  in.NumDescs = 1;
  in.DescsLayout = D3D12_ELEMENTS_LAYOUT_ARRAY;
  in.pGeometryDescs = geometry;
  return in;
}

D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_INPUTS tlasInputs(
    D3D12_GPU_VIRTUAL_ADDRESS instances) {
  D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_INPUTS in{};
  in.Type = D3D12_RAYTRACING_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL;
  in.Flags = D3D12_RAYTRACING_ACCELERATION_STRUCTURE_BUILD_FLAG_PREFER_FAST_TRACE;
  in.NumDescs = 1;
  in.DescsLayout = D3D12_ELEMENTS_LAYOUT_ARRAY;
  in.InstanceDescs = instances;
  return in;
}
}  // namespace

Result<std::unique_ptr<BrickAccel>> BrickAccel::create(const Device& device, const GpuBuild& build,
                                                       const render::AccelBuildDesc& desc) {
  if (!device.info().rayQuery)
    return Error{"D3D12: " + device.info().name +
                 " has no DXR 1.1 (D3D12_RAYTRACING_TIER_1_1: inline ray queries)"};
  static_assert(sizeof(D3D12_RAYTRACING_AABB) == 24, "the AABB buffer's layout");
  BL_CHECK(desc.strideBytes % D3D12_RAYTRACING_AABB_BYTE_ALIGNMENT == 0);
  std::unique_ptr<BrickAccel> a(new BrickAccel());
  const Buffer& aabbs = build.buffer(desc.aabbs);
  BL_CHECK(uint64_t(desc.primitiveCount) * desc.strideBytes <= aabbs.size());

  a->m_geometry.Type = D3D12_RAYTRACING_GEOMETRY_TYPE_PROCEDURAL_PRIMITIVE_AABBS;
  a->m_geometry.Flags = D3D12_RAYTRACING_GEOMETRY_FLAG_OPAQUE;
  a->m_geometry.AABBs.AABBCount = desc.primitiveCount;
  a->m_geometry.AABBs.AABBs = {aabbs.address(), desc.strideBytes};
  a->m_sizes.inputBytes = uint64_t(desc.primitiveCount) * desc.strideBytes;

  // One instance: identity rotation, translation world -> grid-relative (row-major 3 x 4).
  auto inst = Buffer::create(device, desc.label + " instance",
                             sizeof(D3D12_RAYTRACING_INSTANCE_DESC), MemoryKind::Upload);
  if (!inst) return inst.failure();
  a->m_instances = std::move(*inst);

  ID3D12Device5* d = device.handle();
  D3D12_RAYTRACING_ACCELERATION_STRUCTURE_PREBUILD_INFO blasInfo{}, tlasInfo{};
  const auto bin = blasInputs(&a->m_geometry);
  d->GetRaytracingAccelerationStructurePrebuildInfo(&bin, &blasInfo);
  const auto tin = tlasInputs(a->m_instances.address());
  d->GetRaytracingAccelerationStructurePrebuildInfo(&tin, &tlasInfo);
  const uint64_t align = D3D12_RAYTRACING_ACCELERATION_STRUCTURE_BYTE_ALIGNMENT;
  a->m_sizes.blasBytes = alignUp(std::max<uint64_t>(blasInfo.ResultDataMaxSizeInBytes, 16), align);
  a->m_sizes.tlasBytes = alignUp(std::max<uint64_t>(tlasInfo.ResultDataMaxSizeInBytes, 16), align);
  // One scratch buffer for both builds (the UAV barrier after the BLAS build orders the reuse).
  a->m_sizes.scratchBytes = alignUp(
      std::max<uint64_t>({blasInfo.ScratchDataSizeInBytes, tlasInfo.ScratchDataSizeInBytes, 16}),
      align);

  auto blas = Buffer::create(device, desc.label + " BLAS", a->m_sizes.blasBytes,
                             MemoryKind::DeviceLocal, true);
  if (!blas) return blas.failure();
  a->m_blas = std::move(*blas);
  auto tlas = Buffer::create(device, desc.label + " TLAS", a->m_sizes.tlasBytes,
                             MemoryKind::DeviceLocal, true);
  if (!tlas) return tlas.failure();
  a->m_tlas = std::move(*tlas);
  auto scratch = Buffer::create(device, desc.label + " scratch", a->m_sizes.scratchBytes,
                                MemoryKind::DeviceLocal);
  if (!scratch) return scratch.failure();
  a->m_scratch = std::move(*scratch);

  D3D12_RAYTRACING_INSTANCE_DESC instance{};
  for (int r = 0; r < 3; ++r) {
    instance.Transform[r][r] = 1.0f;
    instance.Transform[r][3] = desc.translation[size_t(r)];
  }
  instance.InstanceID = 0;
  instance.InstanceMask = 0xFF;
  instance.InstanceContributionToHitGroupIndex = 0;
  instance.Flags = D3D12_RAYTRACING_INSTANCE_FLAG_NONE;
  instance.AccelerationStructure = a->m_blas.address();
  std::memcpy(a->m_instances.mapped(), &instance, sizeof instance);
  return a;
}

void BrickAccel::record(ID3D12GraphicsCommandList4* list) const {
  // The scratch buffer was created in COMMON; AS builds need it in UNORDERED_ACCESS.
  transition(list, m_scratch.handle(), D3D12_RESOURCE_STATE_COMMON,
             D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
  D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_DESC b{};
  b.Inputs = blasInputs(&m_geometry);
  b.DestAccelerationStructureData = m_blas.address();
  b.ScratchAccelerationStructureData = m_scratch.address();
  list->BuildRaytracingAccelerationStructure(&b, 0, nullptr);
  uavBarrier(list, m_blas.handle());
  uavBarrier(list, m_scratch.handle());

  D3D12_BUILD_RAYTRACING_ACCELERATION_STRUCTURE_DESC t{};
  t.Inputs = tlasInputs(m_instances.address());
  t.DestAccelerationStructureData = m_tlas.address();
  t.ScratchAccelerationStructureData = m_scratch.address();
  list->BuildRaytracingAccelerationStructure(&t, 0, nullptr);
  uavBarrier(list, m_tlas.handle());
}

}  // namespace bl::d3d12
