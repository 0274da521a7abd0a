// render_pipeline.cpp — the trace path choice and the ray-tracing pipeline (see render_pipeline.h).
#include "render_pipeline.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "accel.h"
#include "buffer.h"
#include "core/align_up.h"
#include "core/passes/spirv_blobs.h"
#include "debug.h"
#include "pipeline.h"

namespace bl::vk {

namespace {

// Shader modules for the pipeline's stages, destroyed once the pipeline exists.
class Modules {
 public:
  explicit Modules(VkDevice d) : m_device(d) {}
  ~Modules() {
    for (VkShaderModule m : m_modules) vkDestroyShaderModule(m_device, m, nullptr);
  }
  Modules(const Modules&) = delete;
  Modules& operator=(const Modules&) = delete;
  Result<VkShaderModule> load(const Device& device, const char* name) {
    auto module = createShaderModule(device, name);
    if (!module) return module.failure();
    VkShaderModule m = *module;
    m_modules.push_back(m);
    return m;
  }

 private:
  VkDevice m_device;
  std::vector<VkShaderModule> m_modules;
};

}  // namespace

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
  if (requested != TracePath::Auto) return requested;  // compute: every Vulkan 1.2 device
  // The fastest path measured per device class (docs/PERFORMANCE.md): on a CPU device
  // (lavapipe) compute is about 3.5x faster than ray queries; elsewhere ray tracing first.
  if (device.info().type == "cpu") return TracePath::Compute;
  if (rq.empty()) return TracePath::RayQuery;
  if (rt.empty()) return TracePath::Pipeline;
  return TracePath::Compute;  // no ray tracing at all
}

Result<std::unique_ptr<RtPipeline>> RtPipeline::create(const Device& device,
                                                       const TraceLayout& layout) {
  if (!device.rayTracingPipelineMissing().empty())
    return Error{"the Vulkan device " + device.info().name +
                 " has no ray-tracing pipeline (it lacks " + device.rayTracingPipelineMissing() +
                 ")"};
  std::unique_ptr<RtPipeline> r(new RtPipeline());
  r->m_device = &device;
  VkDevice d = device.handle();

  auto rtProps = vkStruct<VkPhysicalDeviceRayTracingPipelinePropertiesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_PROPERTIES_KHR);
  auto props2 =
      vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
  props2.pNext = &rtProps;
  vkGetPhysicalDeviceProperties2(device.physical(), &props2);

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
    auto m = modules.load(device, stageList[i].blob);
    if (!m) return m.failure();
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
  pci.layout = layout.pipelineLayout();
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
  BL_VK_TRY(vkGetRayTracingShaderGroupHandlesKHR(d, r->m_pipeline, 0, kGroupCount, handles.size(),
                                                 handles.data()));
  // base extra bytes: the buffer's address is aligned up to shaderGroupBaseAlignment.
  auto sbt =
      createAddressBuffer(device, "shader binding table", raygenBytes + missBytes + hitBytes + base,
                          VK_BUFFER_USAGE_SHADER_BINDING_TABLE_BIT_KHR,
                          /*hostVisible=*/true);
  if (!sbt) return sbt.failure();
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

  return r;
}

RtPipeline::~RtPipeline() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_pipeline) vkDestroyPipeline(d, m_pipeline, nullptr);
}

void RtPipeline::traceRays(VkCommandBuffer cmd, uint32_t width, uint32_t height) const {
  vkCmdTraceRaysKHR(cmd, &m_raygenRegion, &m_missRegion, &m_hitRegion, &m_callableRegion, width,
                    height, 1);
}

}  // namespace bl::vk
