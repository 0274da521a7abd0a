// construction.cpp — replays a ConstructionPlan (see construction.h).
#include "construction.h"

#include <algorithm>
#include <cstring>

#include "core/align_up.h"
#include "core/build_report.h"
#include "core/passes/atlas_readback.h"
#include "debug.h"

namespace bl::vk {

using passes::Barrier;
using passes::ConstructionPlan;
using passes::InitialData;
using passes::ResourceDesc;
using passes::ResourceId;
using passes::ResourceKind;
using passes::SlotType;

namespace {

// Owns the descriptor pool of one run and the sets allocated from it.
class DescriptorSets {
 public:
  explicit DescriptorSets(VkDevice device) : m_device(device) {}
  ~DescriptorSets() {
    if (m_pool) vkDestroyDescriptorPool(m_device, m_pool, nullptr);
  }
  DescriptorSets(const DescriptorSets&) = delete;
  DescriptorSets& operator=(const DescriptorSets&) = delete;

  Status create(const Device& device, const PassPipelines& pipelines, const ConstructionPlan& plan,
                const GpuBuild& build) {
    uint32_t buffers = 0, images = 0;
    for (const passes::Pass& p : plan.passes)
      for (const passes::Binding& b : p.bindings)
        (passes::findSlot(b.slot)->type == SlotType::StorageImage3D ? images : buffers)++;
    std::vector<VkDescriptorPoolSize> sizes;
    if (buffers) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, buffers});
    if (images) sizes.push_back({VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, images});
    auto pci = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
    pci.maxSets = uint32_t(plan.passes.size());
    pci.poolSizeCount = uint32_t(sizes.size());
    pci.pPoolSizes = sizes.data();
    BL_VK_TRY(vkCreateDescriptorPool(m_device, &pci, nullptr, &m_pool));
    device.name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, m_pool, "construction descriptors");

    std::vector<VkDescriptorSetLayout> layouts(plan.passes.size(), pipelines.setLayout());
    m_sets.resize(plan.passes.size());
    auto ai = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
    ai.descriptorPool = m_pool;
    ai.descriptorSetCount = uint32_t(layouts.size());
    ai.pSetLayouts = layouts.data();
    BL_VK_TRY(vkAllocateDescriptorSets(m_device, &ai, m_sets.data()));

    std::vector<VkWriteDescriptorSet> writes;
    std::vector<VkDescriptorBufferInfo> bufferInfos;
    std::vector<VkDescriptorImageInfo> imageInfos;
    bufferInfos.reserve(buffers);
    imageInfos.reserve(images);
    for (size_t i = 0; i < plan.passes.size(); ++i) {
      const passes::Pass& p = plan.passes[i];
      device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, m_sets[i], p.label);
      for (const passes::Binding& b : p.bindings) {
        auto w = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
        w.dstSet = m_sets[i];
        w.dstBinding = b.slot;
        w.descriptorCount = 1;
        if (passes::findSlot(b.slot)->type == SlotType::StorageImage3D) {
          BL_CHECK(plan.resource(b.resource).kind == ResourceKind::Image3D);
          imageInfos.push_back(
              {VK_NULL_HANDLE, build.atlas.storageView(), VK_IMAGE_LAYOUT_GENERAL});
          w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
          w.pImageInfo = &imageInfos.back();
        } else {
          BL_CHECK(plan.resource(b.resource).kind == ResourceKind::Buffer);
          bufferInfos.push_back({build.buffer(b.resource).handle(), 0, VK_WHOLE_SIZE});
          w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
          w.pBufferInfo = &bufferInfos.back();
        }
        writes.push_back(w);
      }
    }
    vkUpdateDescriptorSets(m_device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    return Ok{};
  }
  VkDescriptorSet set(size_t pass) const { return m_sets[pass]; }

 private:
  VkDevice m_device;
  VkDescriptorPool m_pool = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> m_sets;
};

}  // namespace

Result<RunResult> Construction::run(const ConstructionPlan& plan,
                                    std::optional<AtlasReadback> readback) {
  static_assert(sizeof(VkDispatchIndirectCommand) == 12, "DispatchArgs.groups.xyz");
  auto build = std::make_unique<GpuBuild>();
  build->plan = plan;

  // ---- Resources ----
  Status made = createPlanResources(
      *build,
      [&](const ResourceDesc& d) { return Image3D::create(m_device, d.name, d.extent, d.format); },
      [&](const ResourceDesc& d) {
        VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_DST_BIT;
        if (d.indirectArgs) usage |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
        return Buffer::create(m_device, d.name, d.bytes, usage, MemoryKind::DeviceLocal);
      });
  if (!made) return made.failure();
  const UploadLayout uploads = uploadLayout(plan);
  Buffer staging;
  if (uploads.bytes) {
    auto s = Buffer::create(m_device, "upload staging", uploads.bytes,
                            VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload);
    if (!s) return s.failure();
    staging = std::move(*s);
  }
  auto counterReadback = Buffer::create(m_device, "counters readback", BL_CTR_COUNT * 4,
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback);
  if (!counterReadback) return counterReadback.failure();

  DescriptorSets sets(m_device.handle());
  if (auto s = sets.create(m_device, m_pipelines, plan, *build); !s) return s.failure();

  const bool timestamps = m_device.limits().timestampPeriodNs > 0;
  std::unique_ptr<TimestampQueries> queries;
  if (timestamps) {
    auto q = TimestampQueries::create(m_device, uint32_t(plan.passes.size() + 1));
    if (!q) return q.failure();
    queries = std::move(*q);
  }

  // ---- Record ----
  auto cmdResult = m_commands.begin();
  if (!cmdResult) return cmdResult.failure();
  VkCommandBuffer cmd = *cmdResult;
  if (queries) queries->reset(cmd);

  beginLabel(cmd, "upload");
  for (const UploadSlot& u : uploads.slots) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped()) + u.offset,
                plan.resources[u.resource].data.data(), u.bytes);
    VkBufferCopy region{u.offset, 0, u.bytes};
    vkCmdCopyBuffer(cmd, staging.handle(), build->buffers[u.resource].handle(), 1, &region);
  }
  {
    auto ib = vkStruct<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
    ib.srcAccessMask = 0;
    ib.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    ib.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    ib.newLayout = VK_IMAGE_LAYOUT_GENERAL;
    ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    ib.image = build->atlas.handle();
    ib.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    auto mb = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    mb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                       VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                         0, 1, &mb, 0, nullptr, 1, &ib);
  }
  endLabel(cmd);

  if (queries) queries->write(cmd, 0);
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const passes::Pass& p = plan.passes[i];
    if (p.barrier == Barrier::Compute)
      memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                    VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    else if (p.barrier == Barrier::ComputeAndIndirect)
      memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT,
                    VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT |
                        VK_ACCESS_INDIRECT_COMMAND_READ_BIT);
    beginLabel(cmd, p.label.c_str());
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_pipelines.pipeline(p.shader));
    VkDescriptorSet set = sets.set(i);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, m_pipelines.layout(), 0, 1, &set,
                            0, nullptr);
    vkCmdPushConstants(cmd, m_pipelines.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       sizeof(glsl::PassConstants), &p.constants);
    if (p.dispatch.indirect())
      vkCmdDispatchIndirect(cmd, build->buffer(p.dispatch.argsBuffer).handle(),
                            p.dispatch.argsOffset);
    else
      vkCmdDispatch(cmd, p.dispatch.groups[0], p.dispatch.groups[1], p.dispatch.groups[2]);
    endLabel(cmd);
    if (queries) queries->write(cmd, uint32_t(i + 1));
  }

  beginLabel(cmd, "read counters");
  memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  VkBufferCopy region{0, 0, BL_CTR_COUNT * 4};
  vkCmdCopyBuffer(cmd, build->buffer(plan.counters).handle(), counterReadback->handle(), 1,
                  &region);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  endLabel(cmd);
  if (auto s = m_commands.submit(); !s) return s.failure();
  // While the GPU builds: the readback buffer, for at most every slot of the atlas.
  Status reserved = Ok{};
  if (readback) {
    uint64_t bytes = uint64_t(plan.capacities.bricks) * sizeof(glsl::Brick);
    if (*readback == AtlasReadback::Samples) {
      const passes::ResourceDesc& atlas = plan.resource(plan.atlas);
      bytes += atlas.sizeInBytes();
    }
    reserved = reserveReadback(bytes);
  }
  if (auto s = m_commands.wait(); !s) return s.failure();
  if (!reserved) return reserved.failure();

  // ---- Results ----
  std::vector<std::pair<std::string, double>> timings;
  if (queries) {
    auto ticks = queries->read();
    if (!ticks) return ticks.failure();
    timings = passTimings(plan, *ticks, m_device.limits().timestampValidBits,
                          m_device.limits().timestampPeriodNs);
  }
  return finishRun(std::move(build), counterReadback->mapped(), std::move(timings));
}

Result<std::vector<uint8_t>> Construction::readBuffer(const GpuBuild& build, ResourceId id,
                                                      uint64_t offset, uint64_t bytes) {
  std::vector<uint8_t> out(bytes);
  if (!bytes) return out;
  auto rb = Buffer::create(m_device, "readback " + build.plan.resource(id).name, bytes,
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback);
  if (!rb) return rb.failure();
  auto cmd = m_commands.begin();
  if (!cmd) return cmd.failure();
  VkBufferCopy region{offset, 0, bytes};
  vkCmdCopyBuffer(*cmd, build.buffer(id).handle(), rb->handle(), 1, &region);
  memoryBarrier(*cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  if (auto s = m_commands.submitAndWait(); !s) return s.failure();
  std::memcpy(out.data(), rb->mapped(), bytes);
  return out;
}

Status Construction::reserveReadback(uint64_t bytes) {
  if (m_readback.size() >= bytes) return Ok{};
  m_readback = Buffer();  // free the smaller one first
  // Whole MiB, so that bench's or the viewer's similar builds reuse it.
  const uint64_t size = alignUp(std::max<uint64_t>(bytes, 1), uint64_t(1) << 20);
  auto rb = Buffer::create(m_device, "readback", size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           MemoryKind::Readback);
  if (!rb) return rb.failure();
  m_readback = std::move(*rb);
  return Ok{};
}

Status Construction::readBack(const GpuBuild& build, bool samples, uint32_t extraSlots,
                              std::vector<glsl::Brick>& leaves, BrickAtlas& atlas) {
  const uint32_t count = build.leafBrickCount;
  const uint32_t slots = passes::startReadback(count, samples, extraSlots, leaves, atlas);
  if (count == 0 && slots == 0) return Ok{};

  const uint32_t texelBytes = build.atlas.texelBytes();
  const uint64_t brickBytes = uint64_t(count) * sizeof(glsl::Brick);  // a multiple of 32
  const passes::AtlasBox box =
      samples ? passes::usedAtlasBox(slots, build.plan.atlasSlots) : passes::AtlasBox{};
  const uint64_t imageBytes = uint64_t(box.width) * box.height * box.depth * texelBytes;
  if (auto s = reserveReadback(brickBytes + imageBytes); !s) return s;

  auto cmd = m_commands.begin();
  if (!cmd) return cmd.failure();
  beginLabel(*cmd, samples ? "read atlas" : "read leaf bricks");
  // The construction's writes (this submission follows its wait) -> the copies.
  memoryBarrier(*cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  if (brickBytes) {
    VkBufferCopy region{0, 0, brickBytes};
    vkCmdCopyBuffer(*cmd, build.buffer(build.plan.leafBricks).handle(), m_readback.handle(), 1,
                    &region);
  }
  if (slots) {
    // GENERAL (storage writes, later sampling) -> TRANSFER_SRC_OPTIMAL for the copy, and back.
    auto layoutBarrier = [&](VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess,
                             VkAccessFlags dstAccess, VkPipelineStageFlags src,
                             VkPipelineStageFlags dst) {
      imageLayoutBarrier(*cmd, build.atlas.handle(), from, to, srcAccess, dstAccess, src, dst);
    };
    layoutBarrier(VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    // One region: the used box, rows tightly packed.
    VkBufferImageCopy ic{};
    ic.bufferOffset = brickBytes;  // a multiple of 32, so of the texel size too
    ic.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    ic.imageExtent = {box.width, box.height, box.depth};
    vkCmdCopyImageToBuffer(*cmd, build.atlas.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           m_readback.handle(), 1, &ic);
    layoutBarrier(VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL, 0, 0,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
  }
  memoryBarrier(*cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  endLabel(*cmd);
  if (auto s = m_commands.submitAndWait(); !s) return s.failure();

  const uint8_t* base = static_cast<const uint8_t*>(m_readback.mapped());
  passes::takeLeafBricks(base, count, leaves, atlas);
  if (slots) {
    atlas.samples.resize(size_t(slots) * BL_BRICK_SAMPLE_COUNT * texelBytes);  // not zeroed
    const uint64_t row = uint64_t(box.width) * texelBytes;
    passes::unpackAtlasSlots({.texels = base + brickBytes,
                              .rowPitch = row,
                              .slicePitch = row * box.height,
                              .texelBytes = texelBytes},
                             slots, build.plan.atlasSlots, atlas.samples.data());
  }
  return Ok{};
}

}  // namespace bl::vk
