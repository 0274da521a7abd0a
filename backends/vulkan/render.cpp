// render.cpp — the ray-query render step (see render.h).
#include "render.h"

#include <cstring>
#include <optional>
#include <utility>

#include "buffer.h"
#include "core/passes/spirv_blobs.h"
#include "debug.h"
#include "pipeline.h"
#include "trace_frame.h"

namespace bl::vk {

Result<std::unique_ptr<RayQueryRenderer>> RayQueryRenderer::create(const Device& device) {
  if (!device.rayQueryMissing().empty())
    return Error{"the Vulkan device " + device.info().name + " has no ray queries (it lacks " +
                 device.rayQueryMissing() +
                 "); the ray-tracing-pipeline fallback of the render step is not implemented yet"};
  std::unique_ptr<RayQueryRenderer> r(new RayQueryRenderer());
  r->m_device = &device;
  auto c = CommandContext::create(device);
  if (!c) return c.failure();
  r->m_commands = std::move(*c);

  const render::TraceShader pass = render::traceShader(TracePath::RayQuery);
  auto layout = TraceLayout::create(device, VK_SHADER_STAGE_COMPUTE_BIT, pass);
  if (!layout) return layout.failure();
  r->m_traceLayout = std::move(*layout);

  auto pipeline = createComputePipeline(device, pass.shader, r->m_traceLayout->pipelineLayout());
  if (!pipeline) return pipeline.failure();
  r->m_pipeline = *pipeline;

  return r;
}

RayQueryRenderer::~RayQueryRenderer() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_pipeline) vkDestroyPipeline(d, m_pipeline, nullptr);
}

Result<GpuRenderResult> RayQueryRenderer::render(const GpuBuild& build,
                                                 const render::RenderStep& step,
                                                 const RenderTarget& target) {
  const TraceLayout& layout = *m_traceLayout;
  const VkPipeline pipeline = m_pipeline;
  std::unique_ptr<BrickAccel> accel;
  auto structure =
      accelStructure(*m_device, build, step, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, accel);
  if (!structure) return structure.failure();
  auto out = traceFrame(
      *m_device, *m_commands, layout, build, step, target, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
      step.trace.label, *structure, [&](VkCommandBuffer cmd, VkDescriptorSet set) {
        const glsl::TraceConstants& pc = step.trace.constants;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.pipelineLayout(), 0, 1,
                                &set, 0, nullptr);
        vkCmdPushConstants(cmd, layout.pipelineLayout(), layout.stages(), 0, sizeof pc, &pc);
        vkCmdDispatch(cmd, step.trace.groups[0], step.trace.groups[1], step.trace.groups[2]);
      });
  if (out) out->accelSizes = accel->sizes();
  return out;
}

}  // namespace bl::vk
