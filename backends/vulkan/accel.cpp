// accel.cpp — brick BLAS + one-instance TLAS (see accel.h).
#include "accel.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "buffer.h"
#include "commands.h"
#include "core/align_up.h"

namespace bl::vk {

namespace {
// Buffers are never empty (an atlas without bricks still gets a valid, empty BLAS).
constexpr uint64_t kMinBufferBytes = 256;

}  // namespace

Result<Buffer> createAddressBuffer(const Device& device, const std::string& name, uint64_t bytes,
                                   VkBufferUsageFlags usage, bool hostVisible) {
  return Buffer::create(device, name, std::max(bytes, kMinBufferBytes),
                        usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                        hostVisible ? MemoryKind::Upload : MemoryKind::DeviceLocal);
}

namespace {

VkAccelerationStructureGeometryKHR aabbGeometry(VkDeviceAddress data, uint32_t stride) {
  auto g = vkStruct<VkAccelerationStructureGeometryKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR);
  g.geometryType = VK_GEOMETRY_TYPE_AABBS_KHR;
  g.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
  g.geometry.aabbs = vkStruct<VkAccelerationStructureGeometryAabbsDataKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_AABBS_DATA_KHR);
  g.geometry.aabbs.data.deviceAddress = data;
  g.geometry.aabbs.stride = stride;
  return g;
}

VkAccelerationStructureGeometryKHR instanceGeometry(VkDeviceAddress data) {
  auto g = vkStruct<VkAccelerationStructureGeometryKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR);
  g.geometryType = VK_GEOMETRY_TYPE_INSTANCES_KHR;
  g.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
  g.geometry.instances = vkStruct<VkAccelerationStructureGeometryInstancesDataKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_INSTANCES_DATA_KHR);
  g.geometry.instances.arrayOfPointers = VK_FALSE;
  g.geometry.instances.data.deviceAddress = data;
  return g;
}

VkAccelerationStructureBuildGeometryInfoKHR buildInfo(VkAccelerationStructureTypeKHR type,
                                                      const VkAccelerationStructureGeometryKHR* g) {
  auto bi = vkStruct<VkAccelerationStructureBuildGeometryInfoKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR);
  bi.type = type;
  bi.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
  bi.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
  bi.geometryCount = 1;
  bi.pGeometries = g;
  return bi;
}

Result<VkAccelerationStructureKHR> createAs(const Device& device, const Buffer& storage,
                                            uint64_t bytes, VkAccelerationStructureTypeKHR type,
                                            const std::string& name) {
  auto ci = vkStruct<VkAccelerationStructureCreateInfoKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR);
  ci.buffer = storage.handle();
  ci.size = bytes;
  ci.type = type;
  VkAccelerationStructureKHR as = VK_NULL_HANDLE;
  BL_VK_TRY(vkCreateAccelerationStructureKHR(device.handle(), &ci, nullptr, &as));
  device.name(VK_OBJECT_TYPE_ACCELERATION_STRUCTURE_KHR, as, name);
  return as;
}

}  // namespace

Result<std::unique_ptr<BrickAccel>> BrickAccel::create(const Device& device, const GpuBuild& build,
                                                       const render::AccelBuildDesc& desc) {
  if (!device.hasAccelerationStructures())
    return Error{"the Vulkan device lacks " + device.rayQueryMissing() + " (ray queries) and " +
                 device.rayTracingPipelineMissing() + " (ray-tracing pipeline)"};
  std::unique_ptr<BrickAccel> a(new BrickAccel());
  a->m_device = device.handle();
  if (!desc.aabbs.valid()) return Error{"internal: an acceleration structure without AABBs"};
  a->m_sourceAabbs = build.buffer(desc.aabbs).handle();
  a->m_primitives = desc.primitiveCount;
  a->m_stride = desc.strideBytes;
  BL_CHECK(uint64_t(desc.primitiveCount) * desc.strideBytes <=
           build.buffer(desc.aabbs).size());

  auto asProps = vkStruct<VkPhysicalDeviceAccelerationStructurePropertiesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR);
  auto props =
      vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
  props.pNext = &asProps;
  vkGetPhysicalDeviceProperties2(device.physical(), &props);
  const uint64_t scratchAlign = asProps.minAccelerationStructureScratchOffsetAlignment;

  const uint64_t inputBytes = uint64_t(desc.primitiveCount) * desc.strideBytes;
  auto input =
      createAddressBuffer(device, desc.label + " aabbs", inputBytes,
                          VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR |
                              VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          false);
  if (!input) return input.failure();
  a->m_input = std::move(*input);
  auto instances = createAddressBuffer(
      device, desc.label + " instance", sizeof(VkAccelerationStructureInstanceKHR),
      VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR, true);
  if (!instances) return instances.failure();
  a->m_instances = std::move(*instances);

  // Sizes.
  const VkAccelerationStructureGeometryKHR blasGeom =
      aabbGeometry(a->m_input.address(), desc.strideBytes);
  VkAccelerationStructureBuildGeometryInfoKHR blasInfo =
      buildInfo(VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR, &blasGeom);
  auto blasSizes = vkStruct<VkAccelerationStructureBuildSizesInfoKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR);
  vkGetAccelerationStructureBuildSizesKHR(device.handle(),
                                          VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR,
                                          &blasInfo, &desc.primitiveCount, &blasSizes);
  const VkAccelerationStructureGeometryKHR tlasGeom = instanceGeometry(a->m_instances.address());
  VkAccelerationStructureBuildGeometryInfoKHR tlasInfo =
      buildInfo(VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR, &tlasGeom);
  auto tlasSizes = vkStruct<VkAccelerationStructureBuildSizesInfoKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR);
  const uint32_t one = 1;
  vkGetAccelerationStructureBuildSizesKHR(device.handle(),
                                          VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR,
                                          &tlasInfo, &one, &tlasSizes);

  // One scratch buffer for both builds (a barrier separates them).
  const uint64_t scratchBytes = std::max(blasSizes.buildScratchSize, tlasSizes.buildScratchSize);
  auto scratch = createAddressBuffer(device, desc.label + " scratch", scratchBytes + scratchAlign,
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  if (!scratch) return scratch.failure();
  a->m_scratch = std::move(*scratch);
  a->m_scratchAddress = alignUp(a->m_scratch.address(), scratchAlign);

  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR;
  auto blasBuffer = createAddressBuffer(device, desc.label + " blas",
                                        blasSizes.accelerationStructureSize, storage, false);
  if (!blasBuffer) return blasBuffer.failure();
  a->m_blasBuffer = std::move(*blasBuffer);
  auto tlasBuffer = createAddressBuffer(device, desc.label + " tlas",
                                        tlasSizes.accelerationStructureSize, storage, false);
  if (!tlasBuffer) return tlasBuffer.failure();
  a->m_tlasBuffer = std::move(*tlasBuffer);

  auto blas = createAs(device, a->m_blasBuffer, blasSizes.accelerationStructureSize,
                       VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR, desc.label + " (BLAS)");
  if (!blas) return blas.failure();
  a->m_blas = *blas;
  auto tlas = createAs(device, a->m_tlasBuffer, tlasSizes.accelerationStructureSize,
                       VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR, desc.label + " (TLAS)");
  if (!tlas) return tlas.failure();
  a->m_tlas = *tlas;

  // The one instance: world -> grid-relative translation, the BLAS.
  VkAccelerationStructureInstanceKHR inst{};
  const float t[3] = {desc.translation[0], desc.translation[1], desc.translation[2]};
  for (int r = 0; r < 3; ++r) {
    inst.transform.matrix[r][r] = 1.0f;
    inst.transform.matrix[r][3] = t[r];
  }
  inst.instanceCustomIndex = 0;
  inst.mask = 0xFF;
  inst.instanceShaderBindingTableRecordOffset = 0;
  inst.flags = VK_GEOMETRY_INSTANCE_FORCE_OPAQUE_BIT_KHR;
  auto ai = vkStruct<VkAccelerationStructureDeviceAddressInfoKHR>(
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_DEVICE_ADDRESS_INFO_KHR);
  ai.accelerationStructure = a->m_blas;
  inst.accelerationStructureReference =
      vkGetAccelerationStructureDeviceAddressKHR(device.handle(), &ai);
  std::memcpy(a->m_instances.mapped(), &inst, sizeof inst);

  a->m_sizes.blasBytes = blasSizes.accelerationStructureSize;
  a->m_sizes.tlasBytes = tlasSizes.accelerationStructureSize;
  a->m_sizes.scratchBytes = scratchBytes;
  a->m_sizes.inputBytes = inputBytes;
  return a;
}

BrickAccel::~BrickAccel() {
  if (m_tlas) vkDestroyAccelerationStructureKHR(m_device, m_tlas, nullptr);
  if (m_blas) vkDestroyAccelerationStructureKHR(m_device, m_blas, nullptr);
}

void BrickAccel::record(VkCommandBuffer cmd) const {
  // The construction's writes (an earlier submission) -> the copy.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  const uint64_t bytes = uint64_t(m_primitives) * m_stride;
  if (bytes) {
    VkBufferCopy region{0, 0, bytes};
    vkCmdCopyBuffer(cmd, m_sourceAabbs, m_input.handle(), 1, &region);
  }
  memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, VK_ACCESS_SHADER_READ_BIT);

  const VkAccelerationStructureGeometryKHR blasGeom = aabbGeometry(m_input.address(), m_stride);
  VkAccelerationStructureBuildGeometryInfoKHR blas =
      buildInfo(VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR, &blasGeom);
  blas.dstAccelerationStructure = m_blas;
  blas.scratchData.deviceAddress = m_scratchAddress;
  VkAccelerationStructureBuildRangeInfoKHR blasRange{m_primitives, 0, 0, 0};
  const VkAccelerationStructureBuildRangeInfoKHR* blasRanges = &blasRange;
  vkCmdBuildAccelerationStructuresKHR(cmd, 1, &blas, &blasRanges);

  // BLAS written (and the scratch reused) -> TLAS build.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR |
                    VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR);
  const VkAccelerationStructureGeometryKHR tlasGeom = instanceGeometry(m_instances.address());
  VkAccelerationStructureBuildGeometryInfoKHR tlas =
      buildInfo(VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR, &tlasGeom);
  tlas.dstAccelerationStructure = m_tlas;
  tlas.scratchData.deviceAddress = m_scratchAddress;
  VkAccelerationStructureBuildRangeInfoKHR tlasRange{1, 0, 0, 0};
  const VkAccelerationStructureBuildRangeInfoKHR* tlasRanges = &tlasRange;
  vkCmdBuildAccelerationStructuresKHR(cmd, 1, &tlas, &tlasRanges);

  // TLAS -> ray queries in the trace pass.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
}

}  // namespace bl::vk
