// render_pipeline.cpp — the ray-tracing pipeline render step (see render_pipeline.h).
#include "render_pipeline.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "buffer.h"
#include "core/passes/spirv_blobs.h"
#include "debug.h"

namespace bl::vk {

namespace {

// Every stage of the pipeline may read the trace pass's bindings and push constants.
constexpr VkShaderStageFlags kStages =
    VK_SHADER_STAGE_RAYGEN_BIT_KHR | VK_SHADER_STAGE_INTERSECTION_BIT_KHR |
    VK_SHADER_STAGE_CLOSEST_HIT_BIT_KHR | VK_SHADER_STAGE_MISS_BIT_KHR;

uint64_t alignUp(uint64_t v, uint64_t a) { return a ? (v + a - 1) / a * a : v; }

VkDescriptorType descriptorType(render::TraceSlotType t) {
  switch (t) {
    case render::TraceSlotType::AccelerationStructure:
      return VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR;
    case render::TraceSlotType::SampledImage3D:
      return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case render::TraceSlotType::StorageBuffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case render::TraceSlotType::StorageImage2D:
      return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  }
  return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

// The colour target: a 2D RGBA8 storage image (as render.cpp's; move-only, owns its memory).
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

  Status create(const Device& device, uint32_t w, uint32_t h) {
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
    device.name(VK_OBJECT_TYPE_IMAGE, m_image, "render color (pipeline)");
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
    device.name(VK_OBJECT_TYPE_IMAGE_VIEW, m_view, "render color view (pipeline)");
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

class DescriptorPool {
 public:
  explicit DescriptorPool(VkDevice d) : m_device(d) {}
  ~DescriptorPool() {
    if (m_pool) vkDestroyDescriptorPool(m_device, m_pool, nullptr);
  }
  DescriptorPool(const DescriptorPool&) = delete;
  DescriptorPool& operator=(const DescriptorPool&) = delete;
  VkDescriptorPool* out() { return &m_pool; }
  VkDescriptorPool get() const { return m_pool; }

 private:
  VkDevice m_device;
  VkDescriptorPool m_pool = VK_NULL_HANDLE;
};

// Shader modules for the pipeline's stages, destroyed once the pipeline exists.
class Modules {
 public:
  explicit Modules(VkDevice d) : m_device(d) {}
  ~Modules() {
    for (VkShaderModule m : m_modules) vkDestroyShaderModule(m_device, m, nullptr);
  }
  Modules(const Modules&) = delete;
  Modules& operator=(const Modules&) = delete;
  Result<VkShaderModule> load(const char* name) {
    const passes::SpirvBlob* blob = passes::findSpirv(name);
    if (!blob) return Error{std::string("internal: no embedded SPIR-V for shader ") + name};
    auto mci = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
    mci.codeSize = blob->wordCount * 4;
    mci.pCode = blob->words;
    VkShaderModule module = VK_NULL_HANDLE;
    BL_VK_TRY(vkCreateShaderModule(m_device, &mci, nullptr, &module));
    m_modules.push_back(module);
    return module;
  }

 private:
  VkDevice m_device;
  std::vector<VkShaderModule> m_modules;
};

}  // namespace

const char* tracePathName(TracePath p) {
  switch (p) {
    case TracePath::Auto: return "auto";
    case TracePath::RayQuery: return "rayquery";
    case TracePath::Pipeline: return "pipeline";
  }
  return "auto";
}

Result<TracePath> parseTracePath(const std::string& s) {
  if (s == "auto") return TracePath::Auto;
  if (s == "rayquery") return TracePath::RayQuery;
  if (s == "pipeline") return TracePath::Pipeline;
  return Error{"unknown trace path '" + s + "' (expected rayquery, pipeline or auto)"};
}

Result<TracePath> chooseTracePath(const Device& device, TracePath requested) {
  const std::string& rq = device.rayQueryMissing();
  const std::string& rt = device.rayTracingPipelineMissing();
  const std::string& name = device.info().name;
  if (requested == TracePath::RayQuery && !rq.empty())
    return Error{"the Vulkan device " + name + " has no ray queries (it lacks " + rq +
                 "); try --trace pipeline"};
  if (requested == TracePath::Pipeline && !rt.empty())
    return Error{"the Vulkan device " + name + " has no ray-tracing pipeline (it lacks " + rt +
                 "); try --trace rayquery"};
  if (requested != TracePath::Auto) return requested;
  if (rq.empty()) return TracePath::RayQuery;
  if (rt.empty()) return TracePath::Pipeline;
  return Error{"the Vulkan device " + name + " has neither ray queries (it lacks " + rq +
               ") nor a ray-tracing pipeline (it lacks " + rt + ")"};
}

Result<std::unique_ptr<RtPipelineRenderer>> RtPipelineRenderer::create(const Device& device) {
  if (!device.rayTracingPipelineMissing().empty())
    return Error{"the Vulkan device " + device.info().name +
                 " has no ray-tracing pipeline (it lacks " + device.rayTracingPipelineMissing() +
                 ")"};
  std::unique_ptr<RtPipelineRenderer> r(new RtPipelineRenderer());
  r->m_device = &device;
  VkDevice d = device.handle();
  auto c = CommandContext::create(device);
  if (!c) return Error{c.error()};
  r->m_commands = std::move(*c);

  auto rtProps = vkStruct<VkPhysicalDeviceRayTracingPipelinePropertiesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_PROPERTIES_KHR);
  auto props2 = vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
  props2.pNext = &rtProps;
  vkGetPhysicalDeviceProperties2(device.physical(), &props2);

  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const render::TraceSlot& s : render::traceSlots()) {
    VkDescriptorSetLayoutBinding b{};
    b.binding = s.binding;
    b.descriptorType = descriptorType(s.type);
    b.descriptorCount = 1;
    b.stageFlags = kStages;
    bindings.push_back(b);
  }
  auto sci = vkStruct<VkDescriptorSetLayoutCreateInfo>(
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  sci.bindingCount = uint32_t(bindings.size());
  sci.pBindings = bindings.data();
  BL_VK_TRY(vkCreateDescriptorSetLayout(d, &sci, nullptr, &r->m_setLayout));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, r->m_setLayout, "trace pipeline set layout");
  VkPushConstantRange range{kStages, 0, sizeof(glsl::TraceConstants)};
  auto lci = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &r->m_setLayout;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &range;
  BL_VK_TRY(vkCreatePipelineLayout(d, &lci, nullptr, &r->m_layout));
  device.name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, r->m_layout, "trace pipeline layout (rt)");

  // Stages 0..4 and groups: 0 raygen, 1 miss, 2 and 3 the procedural hit groups 0 and 1 of
  // trace_pipeline.glsl (closest hit + intersection: the brick march, the next brick; opaque
  // geometry, so no any-hit).
  Modules modules(d);
  const struct {
    const char* blob;
    VkShaderStageFlagBits stage;
  } stageList[] = {{"trace_pipeline_rgen", VK_SHADER_STAGE_RAYGEN_BIT_KHR},
                   {"trace_pipeline_rmiss", VK_SHADER_STAGE_MISS_BIT_KHR},
                   {"trace_pipeline_rchit", VK_SHADER_STAGE_CLOSEST_HIT_BIT_KHR},
                   {"trace_pipeline_rint", VK_SHADER_STAGE_INTERSECTION_BIT_KHR},
                   {"trace_pipeline_next_rint", VK_SHADER_STAGE_INTERSECTION_BIT_KHR}};
  constexpr uint32_t kStageCount = 5, kGroupCount = 4;
  VkPipelineShaderStageCreateInfo stages[kStageCount];
  for (uint32_t i = 0; i < kStageCount; ++i) {
    auto m = modules.load(stageList[i].blob);
    if (!m) return Error{m.error()};
    stages[i] = vkStruct<VkPipelineShaderStageCreateInfo>(
        VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
    stages[i].stage = stageList[i].stage;
    stages[i].module = *m;
    stages[i].pName = "main";
  }
  VkRayTracingShaderGroupCreateInfoKHR groups[kGroupCount];
  for (auto& g : groups) {
    g = vkStruct<VkRayTracingShaderGroupCreateInfoKHR>(
        VK_STRUCTURE_TYPE_RAY_TRACING_SHADER_GROUP_CREATE_INFO_KHR);
    g.generalShader = g.closestHitShader = g.anyHitShader = g.intersectionShader =
        VK_SHADER_UNUSED_KHR;
  }
  groups[0].type = VK_RAY_TRACING_SHADER_GROUP_TYPE_GENERAL_KHR;
  groups[0].generalShader = 0;
  groups[1].type = VK_RAY_TRACING_SHADER_GROUP_TYPE_GENERAL_KHR;
  groups[1].generalShader = 1;
  groups[2].type = VK_RAY_TRACING_SHADER_GROUP_TYPE_PROCEDURAL_HIT_GROUP_KHR;
  groups[2].closestHitShader = 2;
  groups[2].intersectionShader = 3;
  groups[3].type = VK_RAY_TRACING_SHADER_GROUP_TYPE_PROCEDURAL_HIT_GROUP_KHR;
  groups[3].closestHitShader = 2;
  groups[3].intersectionShader = 4;
  auto pci = vkStruct<VkRayTracingPipelineCreateInfoKHR>(
      VK_STRUCTURE_TYPE_RAY_TRACING_PIPELINE_CREATE_INFO_KHR);
  pci.stageCount = kStageCount;
  pci.pStages = stages;
  pci.groupCount = kGroupCount;
  pci.pGroups = groups;
  pci.maxPipelineRayRecursionDepth = 1;  // raygen traces; hit and miss shaders do not
  pci.layout = r->m_layout;
  BL_VK_TRY(vkCreateRayTracingPipelinesKHR(d, VK_NULL_HANDLE, VK_NULL_HANDLE, 1, &pci, nullptr,
                                           &r->m_pipeline));
  device.name(VK_OBJECT_TYPE_PIPELINE, r->m_pipeline, "trace_pipeline");

  // The shader binding table: regions raygen (group 0), miss (group 1), hit (groups 2, 3: hit
  // group indices 0 and 1), each starting at a multiple of shaderGroupBaseAlignment, records
  // shaderGroupHandleSize rounded up to shaderGroupHandleAlignment (no shader record data).
  const uint32_t handleSize = rtProps.shaderGroupHandleSize;
  const uint64_t handleStride = alignUp(handleSize, rtProps.shaderGroupHandleAlignment);
  const uint64_t base = std::max<uint64_t>(rtProps.shaderGroupBaseAlignment, 1);
  const uint64_t raygenBytes = alignUp(handleStride, base);
  const uint64_t missBytes = alignUp(handleStride, base);
  const uint64_t hitBytes = alignUp(2 * handleStride, base);
  std::vector<uint8_t> handles(size_t(handleSize) * kGroupCount);
  BL_VK_TRY(vkGetRayTracingShaderGroupHandlesKHR(d, r->m_pipeline, 0, kGroupCount,
                                                 handles.size(), handles.data()));
  // base extra bytes: the buffer's address is aligned up to shaderGroupBaseAlignment.
  auto sbt = AddressBuffer::create(device, "shader binding table",
                                   raygenBytes + missBytes + hitBytes + base,
                                   VK_BUFFER_USAGE_SHADER_BINDING_TABLE_BIT_KHR,
                                   /*hostVisible=*/true);
  if (!sbt) return Error{sbt.error()};
  r->m_sbt = std::move(*sbt);
  const VkDeviceAddress start = alignUp(r->m_sbt.address(), base);
  uint8_t* mapped = static_cast<uint8_t*>(r->m_sbt.mapped()) + (start - r->m_sbt.address());
  const uint64_t recordOffset[kGroupCount] = {0, raygenBytes, raygenBytes + missBytes,
                                              raygenBytes + missBytes + handleStride};
  for (uint32_t g = 0; g < kGroupCount; ++g)
    std::memcpy(mapped + recordOffset[g], handles.data() + size_t(g) * handleSize, handleSize);
  // (raygen: size must equal stride.)
  r->m_raygenRegion = {start, raygenBytes, raygenBytes};
  r->m_missRegion = {start + raygenBytes, handleStride, missBytes};
  r->m_hitRegion = {start + raygenBytes + missBytes, handleStride, hitBytes};
  r->m_callableRegion = {0, 0, 0};

  auto smp = vkStruct<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
  smp.magFilter = VK_FILTER_LINEAR;
  smp.minFilter = VK_FILTER_LINEAR;
  smp.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  smp.addressModeU = smp.addressModeV = smp.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  smp.maxLod = 0.0f;
  BL_VK_TRY(vkCreateSampler(d, &smp, nullptr, &r->m_sampler));
  device.name(VK_OBJECT_TYPE_SAMPLER, r->m_sampler, "atlas trilinear sampler (pipeline)");
  return r;
}

RtPipelineRenderer::~RtPipelineRenderer() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_sampler) vkDestroySampler(d, m_sampler, nullptr);
  if (m_pipeline) vkDestroyPipeline(d, m_pipeline, nullptr);
  if (m_layout) vkDestroyPipelineLayout(d, m_layout, nullptr);
  if (m_setLayout) vkDestroyDescriptorSetLayout(d, m_setLayout, nullptr);
}

Result<GpuRenderResult> RtPipelineRenderer::render(const GpuBuild& build,
                                                   const render::RenderStep& step,
                                                   const RenderTarget& target) {
  const Device& device = *m_device;
  VkDevice d = device.handle();
  const glsl::TraceConstants& pc = step.trace.constants;
  const uint32_t w = pc.size.x, h = pc.size.y;
  const uint64_t pixels = uint64_t(w) * h;

  auto accel = BrickAccel::create(device, build, step.accel);
  if (!accel) return Error{accel.error()};
  ColorImage color;
  if (auto s = color.create(device, w, h); !s) return Error{s.error()};
  const uint64_t pixelBytes = pixels * sizeof(glsl::TracePixel);
  auto pixelBuffer =
      Buffer::create(device, "render pixels (pipeline)", pixelBytes,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     MemoryKind::DeviceLocal);
  if (!pixelBuffer) return Error{pixelBuffer.error()};
  std::optional<Buffer> readback;
  if (target.readback) {
    auto rb = Buffer::create(device, "render readback (pipeline)", pixelBytes + pixels * 4,
                             VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback);
    if (!rb) return Error{rb.error()};
    readback = std::move(*rb);
  }

  DescriptorPool pool(d);
  const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR, 1},
                                        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2},
                                        {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}};
  auto dpci = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  dpci.maxSets = 1;
  dpci.poolSizeCount = 4;
  dpci.pPoolSizes = sizes;
  BL_VK_TRY(vkCreateDescriptorPool(d, &dpci, nullptr, pool.out()));
  VkDescriptorSet set = VK_NULL_HANDLE;
  auto dai = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  dai.descriptorPool = pool.get();
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = &m_setLayout;
  BL_VK_TRY(vkAllocateDescriptorSets(d, &dai, &set));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, set, "trace_pipeline");

  VkAccelerationStructureKHR tlas = (*accel)->tlas();
  auto asWrite = vkStruct<VkWriteDescriptorSetAccelerationStructureKHR>(
      VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR);
  asWrite.accelerationStructureCount = 1;
  asWrite.pAccelerationStructures = &tlas;
  const VkDescriptorImageInfo atlasInfo{m_sampler, build.atlas.sampledView(),
                                        VK_IMAGE_LAYOUT_GENERAL};
  const VkDescriptorImageInfo colorInfo{VK_NULL_HANDLE, color.view(), VK_IMAGE_LAYOUT_GENERAL};
  const VkDescriptorBufferInfo bricksInfo{build.leafBricks(), 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo pixelsInfo{pixelBuffer->handle(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[5];
  for (const render::TraceSlot& s : render::traceSlots()) {
    auto& wr = writes[s.binding];
    wr = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
    wr.dstSet = set;
    wr.dstBinding = s.binding;
    wr.descriptorCount = 1;
    wr.descriptorType = descriptorType(s.type);
  }
  writes[BL_TRACE_BINDING_TLAS].pNext = &asWrite;
  writes[BL_TRACE_BINDING_ATLAS].pImageInfo = &atlasInfo;
  writes[BL_TRACE_BINDING_BRICKS].pBufferInfo = &bricksInfo;
  writes[BL_TRACE_BINDING_COLOR].pImageInfo = &colorInfo;
  writes[BL_TRACE_BINDING_PIXELS].pBufferInfo = &pixelsInfo;
  static_assert(BL_TRACE_BINDING_PIXELS == 4u);
  vkUpdateDescriptorSets(d, 5, writes, 0, nullptr);

  std::unique_ptr<TimestampQueries> queries;
  if (device.limits().timestampPeriodNs > 0) {
    auto q = TimestampQueries::create(device, 3);
    if (!q) return Error{q.error()};
    queries = std::move(*q);
  }

  auto cmdResult = m_commands->begin();
  if (!cmdResult) return Error{cmdResult.error()};
  VkCommandBuffer cmd = *cmdResult;
  if (queries) queries->reset(cmd);
  if (queries) queries->write(cmd, 0);
  beginLabel(cmd, step.accel.label.c_str());
  (*accel)->record(cmd);
  // (record() ends with TLAS -> compute shaders; the ray-tracing stages need their own.)
  memoryBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                VK_PIPELINE_STAGE_RAY_TRACING_SHADER_BIT_KHR,
                VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
  endLabel(cmd);
  if (queries) queries->write(cmd, 1);

  beginLabel(cmd, "trace_pipeline");
  {
    auto ib = vkStruct<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
    ib.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    ib.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    ib.newLayout = VK_IMAGE_LAYOUT_GENERAL;
    ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    ib.image = color.image();
    ib.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    // Also: the construction's atlas writes (an earlier submission) -> sampling.
    auto mb = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_RAY_TRACING_SHADER_BIT_KHR, 0, 1, &mb, 0, nullptr, 1,
                         &ib);
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_RAY_TRACING_KHR, m_pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_RAY_TRACING_KHR, m_layout, 0, 1, &set, 0,
                          nullptr);
  vkCmdPushConstants(cmd, m_layout, kStages, 0, sizeof pc, &pc);
  vkCmdTraceRaysKHR(cmd, &m_raygenRegion, &m_missRegion, &m_hitRegion, &m_callableRegion, w, h,
                    1);
  endLabel(cmd);
  if (queries) queries->write(cmd, 2);

  beginLabel(cmd, "read image");
  {
    auto ib = vkStruct<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
    ib.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    ib.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    ib.oldLayout = VK_IMAGE_LAYOUT_GENERAL;
    ib.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    ib.image = color.image();
    ib.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    auto mb = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
    mb.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    mb.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_RAY_TRACING_SHADER_BIT_KHR,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &mb, 0, nullptr, 1, &ib);
  }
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
  if (auto s = m_commands->submitAndWait(); !s) return Error{s.error()};

  GpuRenderResult out;
  out.width = int(w);
  out.height = int(h);
  if (readback) {
    out.pixels.resize(pixels);
    out.rgba.resize(pixels * 4);
    const uint8_t* bytes = static_cast<const uint8_t*>(readback->mapped());
    std::memcpy(out.pixels.data(), bytes, pixelBytes);
    std::memcpy(out.rgba.data(), bytes + pixelBytes, pixels * 4);
    for (const glsl::TracePixel& p : out.pixels) {
      out.hitPixels += p.flags & 1u;
      out.rays += 1 + ((p.flags >> 1) & 1u);
    }
  }
  out.accelSizes = (*accel)->sizes();
  if (queries) {
    auto ticks = queries->read();
    if (!ticks) return Error{ticks.error()};
    const uint32_t bits = device.limits().timestampValidBits;
    const uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    const double period = device.limits().timestampPeriodNs;
    out.asBuildMs = double(((*ticks)[1] - (*ticks)[0]) & mask) * period * 1e-6;
    out.traceMs = double(((*ticks)[2] - (*ticks)[1]) & mask) * period * 1e-6;
  }
  return out;
}

}  // namespace bl::vk
