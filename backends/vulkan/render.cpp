// render.cpp — the Vulkan frame replayer (see render.h).
#include "render.h"

#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "accel.h"
#include "buffer.h"
#include "debug.h"
#include "pipeline.h"
#include "render_pipeline.h"
#include "trace_layout.h"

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


// The pipeline stage a job of `kind` runs in.
VkPipelineStageFlags stageOf(render::FrameJobKind kind) {
  switch (kind) {
    case render::FrameJobKind::UploadCellHead:
    case render::FrameJobKind::ReadImage:
      return VK_PIPELINE_STAGE_TRANSFER_BIT;
    case render::FrameJobKind::BuildAccel:
      return VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR;
    case render::FrameJobKind::Dispatch:
      return VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
    case render::FrameJobKind::TraceRays:
      return VK_PIPELINE_STAGE_RAY_TRACING_SHADER_BIT_KHR;
  }
  return VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
}

bool isPass(render::FrameJobKind kind) {
  return kind == render::FrameJobKind::Dispatch || kind == render::FrameJobKind::TraceRays;
}

// The frame's own resources, made before recording.
struct FrameResources {
  ColorImage color;
  std::optional<Buffer> pixels, readback, cells, cellStaging;
  std::unique_ptr<BrickAccel> accel;
  uint64_t pixelBytes = 0, headBytes = 0;
};

// Makes every resource `frame`'s jobs name.
Status makeResources(const Device& device, const GpuBuild& build,
                     const render::RenderFrame& frame, const RenderTarget& target,
                     FrameResources& r) {
  const std::string label = tracePathName(frame.path);
  const uint64_t pixels = uint64_t(frame.width) * frame.height;
  if (Status s = r.color.create(device, frame.width, frame.height, label); !s) return s;
  r.pixelBytes = pixels * sizeof(glsl::TracePixel);
  Status s = take(r.pixels, Buffer::create(device, label + " pixels", r.pixelBytes,
                                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                           MemoryKind::DeviceLocal));
  if (s && target.readback)
    s = take(r.readback, Buffer::create(device, label + " readback", r.pixelBytes + pixels * 4,
                                        VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback));
  if (s && frame.uses(render::FrameResource::Tlas))
    s = take(r.accel, BrickAccel::create(device, build, frame.accel));
  const render::CellBuildDesc& cd = frame.cells;
  if (s && frame.uses(render::FrameResource::CellTable))
    s = take(r.cells, Buffer::create(device, cd.label + " table", cd.bytes,
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                         VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     MemoryKind::DeviceLocal));
  if (s && frame.hasJob(render::FrameJobKind::UploadCellHead)) {
    if (!cd.head) return Error{"internal: a cell table upload without its head"};
    r.headBytes = 4 * uint64_t(cd.head->size());
    s = take(r.cellStaging, Buffer::create(device, cd.label + " head staging", r.headBytes,
                                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload));
    if (s) std::memcpy(r.cellStaging->mapped(), cd.head->data(), r.headBytes);
  }
  return s;
}

// Writes the descriptors of `job`'s bindings into `set`.
Status writeSet(const Device& device, const GpuBuild& build, const TraceLayout& layout,
                const render::FrameJob& job, const FrameResources& r, VkDescriptorSet set) {
  std::vector<VkWriteDescriptorSet> writes;
  std::vector<VkDescriptorBufferInfo> buffers;
  std::vector<VkDescriptorImageInfo> images;
  // Reserved: the writes point into them.
  buffers.reserve(job.bindings.size());
  images.reserve(job.bindings.size());
  const VkAccelerationStructureKHR tlas = r.accel ? r.accel->tlas() : VK_NULL_HANDLE;
  auto asWrite = vkStruct<VkWriteDescriptorSetAccelerationStructureKHR>(
      VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_ACCELERATION_STRUCTURE_KHR);
  asWrite.accelerationStructureCount = 1;
  asWrite.pAccelerationStructures = &tlas;
  for (const render::FrameBinding& b : job.bindings) {
    const passes::SlotInfo* slot = passes::findSlot(b.slot);
    if (!slot) return Error{"internal: " + job.label + " binds an unknown slot"};
    auto wr = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
    wr.dstSet = set;
    wr.dstBinding = b.slot;
    wr.descriptorCount = 1;
    wr.descriptorType = descriptorType(slot->type);
    auto buffer = [&](VkBuffer handle) {
      buffers.push_back({handle, 0, VK_WHOLE_SIZE});
      wr.pBufferInfo = &buffers.back();
    };
    switch (b.resource) {
      case render::FrameResource::Build:
        if (slot->type == passes::SlotType::SampledImage3D) {
          if (b.build.index != build.plan.atlas.index)
            return Error{"internal: " + job.label + " samples a build resource that is no atlas"};
          images.push_back({layout.sampler(), build.atlas.sampledView(), VK_IMAGE_LAYOUT_GENERAL});
          wr.pImageInfo = &images.back();
        } else {
          buffer(build.buffer(b.build).handle());
        }
        break;
      case render::FrameResource::Tlas:
        if (!r.accel) return Error{"internal: " + job.label + " traces without a TLAS"};
        wr.pNext = &asWrite;
        break;
      case render::FrameResource::CellTable:
        buffer(r.cells->handle());
        break;
      case render::FrameResource::Picture:
        images.push_back({VK_NULL_HANDLE, r.color.view(), VK_IMAGE_LAYOUT_GENERAL});
        wr.pImageInfo = &images.back();
        break;
      case render::FrameResource::Pixels:
        buffer(r.pixels->handle());
        break;
    }
    writes.push_back(wr);
  }
  vkUpdateDescriptorSets(device.handle(), uint32_t(writes.size()), writes.data(), 0, nullptr);
  return Ok{};
}

// The barrier before `job`, after `prev` (null: the first job). Earlier submissions (the
// construction's writes) are made visible by the picture's first barrier, a memory barrier too.
void barrierBefore(VkCommandBuffer cmd, const render::FrameJob* prev, const render::FrameJob& job,
                   const FrameResources& r) {
  const VkPipelineStageFlags stage = stageOf(job.kind);
  if (prev) {
    switch (prev->kind) {
      case render::FrameJobKind::UploadCellHead:
        memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, stage,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
        break;
      case render::FrameJobKind::BuildAccel:
        // BrickAccel::record ends with TLAS -> compute shaders; other stages need their own.
        if (stage != VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT)
          memoryBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                        VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR, stage,
                        VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
        break;
      case render::FrameJobKind::Dispatch:
      case render::FrameJobKind::TraceRays:
        if (isPass(job.kind))
          memoryBarrier(cmd, stageOf(prev->kind), VK_ACCESS_SHADER_WRITE_BIT, stage,
                        VK_ACCESS_SHADER_READ_BIT);
        break;
      case render::FrameJobKind::ReadImage:
        break;
    }
  }
  if (isPass(job.kind) && job.binds(render::FrameResource::Picture))
    // The colour image to GENERAL for the shader's writes; also the construction's atlas writes
    // (an earlier submission) -> sampling.
    imageLayoutBarrier(cmd, r.color.image(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                       VK_ACCESS_SHADER_WRITE_BIT,
                       VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, stage, true);
  if (job.kind == render::FrameJobKind::ReadImage)
    // Shader writes -> copies; the image to TRANSFER_SRC_OPTIMAL for its copy.
    imageLayoutBarrier(cmd, r.color.image(), VK_IMAGE_LAYOUT_GENERAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_SHADER_WRITE_BIT,
                       VK_ACCESS_TRANSFER_READ_BIT,
                       prev ? stageOf(prev->kind)
                            : VkPipelineStageFlags(VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT),
                       VK_PIPELINE_STAGE_TRANSFER_BIT, true);
}

}  // namespace

Result<std::unique_ptr<FrameReplayer>> FrameReplayer::create(const Device& device) {
  std::unique_ptr<FrameReplayer> r(new FrameReplayer());
  r->m_device = &device;
  if (Status s = take(r->m_commands, CommandContext::create(device)); !s) return s.failure();
  return r;
}

FrameReplayer::~FrameReplayer() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  for (auto& [name, p] : m_passes)
    if (p.compute) vkDestroyPipeline(d, p.compute, nullptr);
}

Result<const FrameReplayer::PassObjects*> FrameReplayer::pass(const render::FrameJob& job) {
  if (auto it = m_passes.find(job.shader.shader); it != m_passes.end()) return &it->second;
  const bool rays = job.kind == render::FrameJobKind::TraceRays;
  const VkShaderStageFlags stages =
      rays ? kRtPipelineStages : VkShaderStageFlags(VK_SHADER_STAGE_COMPUTE_BIT);
  PassObjects p;
  Status s = take(p.layout, TraceLayout::create(*m_device, stages, job.shader));
  if (s && rays) s = take(p.rays, RtPipeline::create(*m_device, *p.layout));
  if (s && !rays) s = take(p.compute, createComputePipeline(*m_device, job.shader.shader,
                                                            p.layout->pipelineLayout()));
  if (!s) return s.failure();
  return &m_passes.emplace(job.shader.shader, std::move(p)).first->second;
}

Result<GpuRenderResult> FrameReplayer::render(const GpuBuild& build,
                                              const render::RenderFrame& frame,
                                              const RenderTarget& target) {
  if (auto path = chooseTracePath(*m_device, frame.path); !path) return path.failure();
  if (frame.jobs.empty()) return Error{"internal: a frame without jobs"};
  const Device& device = *m_device;
  FrameResources r;
  if (Status s = makeResources(device, build, frame, target, r); !s) return s.failure();

  // The passes' pipelines and one descriptor set each.
  std::vector<const PassObjects*> objects(frame.jobs.size(), nullptr);
  std::vector<std::unique_ptr<DescriptorPool>> pools;
  std::vector<VkDescriptorSet> sets(frame.jobs.size(), VK_NULL_HANDLE);
  for (size_t i = 0; i < frame.jobs.size(); ++i) {
    const render::FrameJob& job = frame.jobs[i];
    if (!isPass(job.kind)) continue;
    auto p = pass(job);
    if (!p) return p.failure();
    objects[i] = *p;
    pools.push_back(std::make_unique<DescriptorPool>(device.handle()));
    auto set = allocateSet(device, *objects[i]->layout, *pools.back(), job.label);
    if (!set) return set.failure();
    sets[i] = *set;
    if (Status s = writeSet(device, build, *objects[i]->layout, job, r, sets[i]); !s)
      return s.failure();
  }

  std::unique_ptr<TimestampQueries> queries;
  if (device.limits().timestampPeriodNs > 0)
    if (Status s = take(queries, TimestampQueries::create(device, 3)); !s) return s.failure();

  auto begun = m_commands->begin();
  if (!begun) return begun.failure();
  VkCommandBuffer cmd = *begun;
  if (queries) queries->reset(cmd);
  if (queries) queries->write(cmd, 0);
  render::FramePhase phase = frame.jobs.front().phase;
  const render::FrameJob* prev = nullptr;
  for (size_t i = 0; i < frame.jobs.size(); ++i) {
    const render::FrameJob& job = frame.jobs[i];
    // Timestamp k where phase k begins: 1 = the trace, 2 = the readback.
    if (job.phase != phase && queries) queries->write(cmd, uint32_t(job.phase));
    phase = job.phase;
    beginLabel(cmd, job.label.c_str());
    barrierBefore(cmd, prev, job, r);
    switch (job.kind) {
      case render::FrameJobKind::UploadCellHead: {
        // The head, then zeros (empty masks) in the pages, which trace_cells fills.
        const VkBufferCopy head{0, 0, r.headBytes};
        vkCmdCopyBuffer(cmd, r.cellStaging->handle(), r.cells->handle(), 1, &head);
        if (frame.cells.bytes > r.headBytes)
          vkCmdFillBuffer(cmd, r.cells->handle(), r.headBytes, VK_WHOLE_SIZE, 0u);
        break;
      }
      case render::FrameJobKind::BuildAccel:
        r.accel->record(cmd);
        break;
      case render::FrameJobKind::Dispatch:
      case render::FrameJobKind::TraceRays: {
        const TraceLayout& layout = *objects[i]->layout;
        const bool rays = job.kind == render::FrameJobKind::TraceRays;
        const VkPipelineBindPoint point =
            rays ? VK_PIPELINE_BIND_POINT_RAY_TRACING_KHR : VK_PIPELINE_BIND_POINT_COMPUTE;
        vkCmdBindPipeline(cmd, point, rays ? objects[i]->rays->pipeline() : objects[i]->compute);
        vkCmdBindDescriptorSets(cmd, point, layout.pipelineLayout(), 0, 1, &sets[i], 0, nullptr);
        vkCmdPushConstants(cmd, layout.pipelineLayout(), layout.stages(), 0,
                           job.shader.constantBytes, job.constants.data());
        if (rays)
          objects[i]->rays->traceRays(cmd, frame.width, frame.height);
        else
          vkCmdDispatch(cmd, job.groups[0], job.groups[1], job.groups[2]);
        break;
      }
      case render::FrameJobKind::ReadImage:
        if (r.readback) {
          const VkBufferCopy region{0, 0, r.pixelBytes};
          vkCmdCopyBuffer(cmd, r.pixels->handle(), r.readback->handle(), 1, &region);
          VkBufferImageCopy ic{};
          ic.bufferOffset = r.pixelBytes;
          ic.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          ic.imageExtent = {frame.width, frame.height, 1};
          vkCmdCopyImageToBuffer(cmd, r.color.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                 r.readback->handle(), 1, &ic);
          memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
        }
        if (target.recordCopy) target.recordCopy(cmd, r.color.image(), frame.width, frame.height);
        break;
    }
    endLabel(cmd);
    prev = &job;
  }
  if (auto s = m_commands->submitAndWait(); !s) return s.failure();

  GpuRenderResult out;
  out.width = int(frame.width);
  out.height = int(frame.height);
  if (r.accel) out.accelSizes = r.accel->sizes();
  if (r.cells) out.cellBytes = frame.cells.bytes;
  if (r.readback) {
    const uint64_t pixels = uint64_t(frame.width) * frame.height;
    out.pixels.resize(pixels);
    out.rgba.resize(pixels * 4);
    const uint8_t* base = static_cast<const uint8_t*>(r.readback->mapped());
    std::memcpy(out.pixels.data(), base, r.pixelBytes);
    std::memcpy(out.rgba.data(), base + r.pixelBytes, pixels * 4);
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
