// trace_frame.cpp — see trace_frame.h.
#include "trace_frame.h"

#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "buffer.h"
#include "debug.h"
#include "pipeline.h"

namespace bl::vk {

namespace {

// The colour target: a 2D RGBA8 storage image (move-only, owns its memory and view).
class ColorImage {
 public:
  ColorImage() = default;
  ~ColorImage() {
    if (m_view) vkDestroyImageView(m_device, m_view, nullptr);
    if (m_image) vkDestroyImage(m_device, m_image, nullptr);
    if (m_memory) vkFreeMemory(m_device, m_memory, nullptr);
  }
  ColorImage(const ColorImage&) = delete;
  ColorImage& operator=(const ColorImage&) = delete;

  Status create(const Device& device, uint32_t w, uint32_t h, const std::string& label) {
    m_device = device.handle();
    auto ci = vkStruct<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = VK_FORMAT_R8G8B8A8_UNORM;
    ci.extent = {w, h, 1};
    ci.mipLevels = 1;
    ci.arrayLayers = 1;
    ci.samples = VK_SAMPLE_COUNT_1_BIT;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    BL_VK_TRY(vkCreateImage(m_device, &ci, nullptr, &m_image));
    device.name(VK_OBJECT_TYPE_IMAGE, m_image, label + " color");
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(m_device, m_image, &req);
    int type = findMemoryType(device, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (type < 0) return Error{"no suitable Vulkan memory type for the render image"};
    auto ai = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = uint32_t(type);
    BL_VK_TRY(vkAllocateMemory(m_device, &ai, nullptr, &m_memory));
    BL_VK_TRY(vkBindImageMemory(m_device, m_image, m_memory, 0));
    auto vi = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    vi.image = m_image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = VK_FORMAT_R8G8B8A8_UNORM;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    BL_VK_TRY(vkCreateImageView(m_device, &vi, nullptr, &m_view));
    device.name(VK_OBJECT_TYPE_IMAGE_VIEW, m_view, label + " color view");
    return Ok{};
  }
  VkImage image() const { return m_image; }
  VkImageView view() const { return m_view; }

 private:
  VkDevice m_device = VK_NULL_HANDLE;
  VkImage m_image = VK_NULL_HANDLE;
  VkDeviceMemory m_memory = VK_NULL_HANDLE;
  VkImageView m_view = VK_NULL_HANDLE;
};

}  // namespace

Result<std::unique_ptr<TraceLayout>> TraceLayout::create(const Device& device,
                                                         VkShaderStageFlags stages,
                                                         const render::TraceShader& pass) {
  const std::string label = pass.shader;
  std::unique_ptr<TraceLayout> t(new TraceLayout());
  t->m_device = &device;
  t->m_stages = stages;
  t->m_slots = passes::familySlots(pass.family);
  VkDevice d = device.handle();
  auto setLayout = createSetLayout(device, t->m_slots, stages, label + " set layout");
  if (!setLayout) return setLayout.failure();
  t->m_setLayout = *setLayout;
  auto layout = createPipelineLayout(device, t->m_setLayout, stages, pass.constantBytes,
                                     label + " pipeline layout");
  if (!layout) return layout.failure();
  t->m_layout = *layout;

  // Trilinear, clamped: the shaders keep coordinates inside the brick's texels anyway.
  auto smp = vkStruct<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
  smp.magFilter = VK_FILTER_LINEAR;
  smp.minFilter = VK_FILTER_LINEAR;
  smp.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  smp.addressModeU = smp.addressModeV = smp.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  smp.maxLod = 0.0f;
  BL_VK_TRY(vkCreateSampler(d, &smp, nullptr, &t->m_sampler));
  device.name(VK_OBJECT_TYPE_SAMPLER, t->m_sampler, label + " atlas trilinear sampler");
  return t;
}

TraceLayout::~TraceLayout() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_sampler) vkDestroySampler(d, m_sampler, nullptr);
  if (m_layout) vkDestroyPipelineLayout(d, m_layout, nullptr);
  if (m_setLayout) vkDestroyDescriptorSetLayout(d, m_setLayout, nullptr);
}

Result<VkDescriptorSet> allocateSet(const Device& device, const TraceLayout& layout,
                                    DescriptorPool& pool, const std::string& label) {
  VkDevice d = device.handle();
  std::vector<VkDescriptorPoolSize> sizes;
  for (const passes::SlotInfo& s : layout.slots()) sizes.push_back({descriptorType(s.type), 1});
  auto pci = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  pci.maxSets = 1;
  pci.poolSizeCount = uint32_t(sizes.size());
  pci.pPoolSizes = sizes.data();
  BL_VK_TRY(vkCreateDescriptorPool(d, &pci, nullptr, pool.out()));
  VkDescriptorSet set = VK_NULL_HANDLE;
  const VkDescriptorSetLayout setLayout = layout.setLayout();
  auto dai = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  dai.descriptorPool = pool.get();
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = &setLayout;
  BL_VK_TRY(vkAllocateDescriptorSets(d, &dai, &set));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, set, label);
  return set;
}

Result<TraceStructure> accelStructure(const Device& device, const GpuBuild& build,
                                      const render::RenderStep& step,
                                      VkPipelineStageFlags traceStage,
                                      std::unique_ptr<BrickAccel>& accel) {
  auto made = BrickAccel::create(device, build, step.accel);
  if (!made) return made.failure();
  accel = std::move(*made);
  TraceStructure s;
  s.label = step.accel.label;
  s.tlas = accel->tlas();
  BrickAccel* a = accel.get();
  s.record = [a, traceStage](VkCommandBuffer cmd) {
    a->record(cmd);
    // record() ends with TLAS -> compute shaders; other trace stages need their own barrier.
    if (traceStage != VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT)
      memoryBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                    VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR, traceStage,
                    VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
  };
  return s;
}

Result<GpuRenderResult> traceFrame(const Device& device, CommandContext& commands,
                                   const TraceLayout& layout, const GpuBuild& build,
                                   const render::RenderStep& step, const RenderTarget& target,
                                   VkPipelineStageFlags traceStage, const std::string& label,
                                   const TraceStructure& structure,
                                   const RecordTrace& recordTrace) {
  VkDevice d = device.handle();
  const glsl::TraceConstants& pc = step.trace.constants;
  const uint32_t w = pc.width, h = pc.height;
  const uint64_t pixels = uint64_t(w) * h;

  ColorImage color;
  if (auto s = color.create(device, w, h, label); !s) return s.failure();
  const uint64_t pixelBytes = pixels * sizeof(glsl::TracePixel);
  auto pixelBuffer =
      Buffer::create(device, label + " pixels", pixelBytes,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     MemoryKind::DeviceLocal);
  if (!pixelBuffer) return pixelBuffer.failure();
  std::optional<Buffer> readback;
  if (target.readback) {
    auto rb = Buffer::create(device, label + " readback", pixelBytes + pixels * 4,
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback);
    if (!rb) return rb.failure();
    readback = std::move(*rb);
  }

  // Descriptors: one set of the layout's trace bindings.
  DescriptorPool pool(d);
  auto allocated = allocateSet(device, layout, pool, label);
  if (!allocated) return allocated.failure();
  const VkDescriptorSet set = *allocated;

  VkAccelerationStructureKHR tlas = structure.tlas;
  auto asWrite = vkStruct<VkWriteDescriptorSetAccelerationStructureKHR>(
      VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR);
  asWrite.accelerationStructureCount = 1;
  asWrite.pAccelerationStructures = &tlas;
  const VkDescriptorImageInfo atlasInfo{layout.sampler(), build.atlas.sampledView(),
                                        VK_IMAGE_LAYOUT_GENERAL};
  const VkDescriptorImageInfo colorInfo{VK_NULL_HANDLE, color.view(), VK_IMAGE_LAYOUT_GENERAL};
  const VkDescriptorBufferInfo bricksInfo{build.leafBricks(), 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo pixelsInfo{pixelBuffer->handle(), 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo albedoInfo{build.colors(), 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo cellsInfo{structure.cells, 0, VK_WHOLE_SIZE};
  // The LOD bricks (the level above the leaves); a build without LOD binds its leaves there (the
  // trace then never reads them: every brick index is a leaf's).
  const VkDescriptorBufferInfo coarseInfo{
      build.plan.coarseBricks.valid() ? build.buffer(build.plan.coarseBricks).handle()
                                      : build.leafBricks(),
      0, VK_WHOLE_SIZE};
  std::vector<VkWriteDescriptorSet> writes;
  for (const passes::SlotInfo& s : layout.slots()) {
    auto wr = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
    wr.dstSet = set;
    wr.dstBinding = s.binding;
    wr.descriptorCount = 1;
    wr.descriptorType = descriptorType(s.type);
    switch (s.binding) {
      case BL_SLOT_TLAS:
        wr.pNext = &asWrite;
        break;
      case BL_SLOT_ATLAS_TEXTURE:
        wr.pImageInfo = &atlasInfo;
        break;
      case BL_SLOT_SRC_BRICKS:
        wr.pBufferInfo = &bricksInfo;
        break;
      case BL_SLOT_SRC_COLORS:
        wr.pBufferInfo = &albedoInfo;
        break;
      case BL_SLOT_PICTURE:
        wr.pImageInfo = &colorInfo;
        break;
      case BL_SLOT_PIXELS:
        wr.pBufferInfo = &pixelsInfo;
        break;
      case BL_SLOT_SRC_CELLS:
        wr.pBufferInfo = &cellsInfo;
        break;
      case BL_SLOT_COARSE_BRICKS:
        wr.pBufferInfo = &coarseInfo;
        break;
      default:
        return Error{"internal: trace slot without a resource"};
    }
    writes.push_back(wr);
  }
  vkUpdateDescriptorSets(d, uint32_t(writes.size()), writes.data(), 0, nullptr);

  std::unique_ptr<TimestampQueries> queries;
  if (device.limits().timestampPeriodNs > 0) {
    auto q = TimestampQueries::create(device, 3);
    if (!q) return q.failure();
    queries = std::move(*q);
  }

  // ---- Record: AS build, trace, readback ----
  auto cmdResult = commands.begin();
  if (!cmdResult) return cmdResult.failure();
  VkCommandBuffer cmd = *cmdResult;
  if (queries) queries->reset(cmd);
  if (queries) queries->write(cmd, 0);
  beginLabel(cmd, structure.label.c_str());
  structure.record(cmd);
  endLabel(cmd);
  if (queries) queries->write(cmd, 1);

  beginLabel(cmd, label.c_str());
  // The colour image to GENERAL for the shader's writes; also the construction's atlas writes
  // (an earlier submission) -> sampling.
  imageLayoutBarrier(cmd, color.image(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                     VK_ACCESS_SHADER_WRITE_BIT,
                     VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                     VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, traceStage, true);
  recordTrace(cmd, set);
  endLabel(cmd);
  if (queries) queries->write(cmd, 2);

  beginLabel(cmd, "read image");
  // Shader writes -> copies; the image to TRANSFER_SRC_OPTIMAL for its copy.
  imageLayoutBarrier(cmd, color.image(), VK_IMAGE_LAYOUT_GENERAL,
                     VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_SHADER_WRITE_BIT,
                     VK_ACCESS_TRANSFER_READ_BIT, traceStage, VK_PIPELINE_STAGE_TRANSFER_BIT, true);
  if (readback) {
    VkBufferCopy region{0, 0, pixelBytes};
    vkCmdCopyBuffer(cmd, pixelBuffer->handle(), readback->handle(), 1, &region);
    VkBufferImageCopy ic{};
    ic.bufferOffset = pixelBytes;
    ic.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    ic.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, color.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback->handle(), 1, &ic);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  }
  if (target.recordCopy) target.recordCopy(cmd, color.image(), w, h);
  endLabel(cmd);
  if (auto s = commands.submitAndWait(); !s) return s.failure();

  GpuRenderResult out;
  out.width = int(w);
  out.height = int(h);
  if (readback) {
    out.pixels.resize(pixels);
    out.rgba.resize(pixels * 4);
    const uint8_t* base = static_cast<const uint8_t*>(readback->mapped());
    std::memcpy(out.pixels.data(), base, pixelBytes);
    std::memcpy(out.rgba.data(), base + pixelBytes, pixels * 4);
    for (const glsl::TracePixel& p : out.pixels) {
      out.hitPixels += p.flags & 1u;
      out.rays += 1 + ((p.flags >> 1) & 1u);
    }
  }
  if (queries) {
    auto ticks = queries->read();
    if (!ticks) return ticks.failure();
    const uint32_t bits = device.limits().timestampValidBits;
    const uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    const double period = device.limits().timestampPeriodNs;
    out.asBuildMs = double(((*ticks)[1] - (*ticks)[0]) & mask) * period * 1e-6;
    out.traceMs = double(((*ticks)[2] - (*ticks)[1]) & mask) * period * 1e-6;
  }
  return out;
}

}  // namespace bl::vk
