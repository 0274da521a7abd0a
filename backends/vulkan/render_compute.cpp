// render_compute.cpp — the compute-only render step (see render_compute.h).
#include "render_compute.h"

#include <cstring>
#include <string>
#include <utility>

#include "buffer.h"
#include "debug.h"
#include "pipeline.h"
#include "trace_frame.h"

namespace bl::vk {

Result<std::unique_ptr<ComputeRenderer>> ComputeRenderer::create(const Device& device) {
  std::unique_ptr<ComputeRenderer> r(new ComputeRenderer());
  r->m_device = &device;
  auto c = CommandContext::create(device);
  if (!c) return c.failure();
  r->m_commands = std::move(*c);
  const render::TraceShader tracePass = render::traceShader(TracePath::Compute);
  const render::TraceShader cellPass = render::cellShader();
  auto trace = TraceLayout::create(device, VK_SHADER_STAGE_COMPUTE_BIT, tracePass);
  if (!trace) return trace.failure();
  r->m_traceLayout = std::move(*trace);
  auto cells = TraceLayout::create(device, VK_SHADER_STAGE_COMPUTE_BIT, cellPass);
  if (!cells) return cells.failure();
  r->m_cellLayout = std::move(*cells);
  auto tracePipeline =
      createComputePipeline(device, tracePass.shader, r->m_traceLayout->pipelineLayout());
  if (!tracePipeline) return tracePipeline.failure();
  r->m_trace = *tracePipeline;
  auto cellPipeline =
      createComputePipeline(device, cellPass.shader, r->m_cellLayout->pipelineLayout());
  if (!cellPipeline) return cellPipeline.failure();
  r->m_cells = *cellPipeline;
  return r;
}

ComputeRenderer::~ComputeRenderer() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_trace) vkDestroyPipeline(d, m_trace, nullptr);
  if (m_cells) vkDestroyPipeline(d, m_cells, nullptr);
}

Result<GpuRenderResult> ComputeRenderer::render(const GpuBuild& build,
                                                const render::RenderStep& step,
                                                const RenderTarget& target) {
  const render::CellBuildDesc& cd = step.cells;
  if (Status fits = render::computeTraceFits(cd); !fits) return fits.failure();
  // The header and top grid from the CPU (render_step.cpp), the pages zero-filled after them.
  const uint64_t headBytes = 4 * uint64_t(cd.head->size());
  auto staging = Buffer::create(*m_device, cd.label + " top grid staging", headBytes,
                                VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload);
  if (!staging) return staging.failure();
  std::memcpy(staging->mapped(), cd.head->data(), headBytes);
  auto cellBuffer =
      Buffer::create(*m_device, cd.label + " table", cd.bytes,
                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryKind::DeviceLocal);
  if (!cellBuffer) return cellBuffer.failure();
  DescriptorPool pool(m_device->handle());
  auto set = allocateSet(*m_device, *m_cellLayout, pool, cd.label);
  if (!set) return set.failure();
  const VkDescriptorBufferInfo bricksInfo{build.leafBricks(), 0, VK_WHOLE_SIZE};
  const VkDescriptorBufferInfo cellsInfo{cellBuffer->handle(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[2];
  for (int i = 0; i < 2; ++i) {
    writes[i] = vkStruct<VkWriteDescriptorSet>(VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET);
    writes[i].dstSet = *set;
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  }
  writes[0].dstBinding = BL_SLOT_SRC_BRICKS;
  writes[0].pBufferInfo = &bricksInfo;
  writes[1].dstBinding = BL_SLOT_CELLS;
  writes[1].pBufferInfo = &cellsInfo;
  vkUpdateDescriptorSets(m_device->handle(), 2, writes, 0, nullptr);

  TraceStructure structure;
  structure.label = cd.label;
  structure.cells = cellBuffer->handle();
  const TraceLayout& cellLayout = *m_cellLayout;
  const VkPipeline cellPipeline = m_cells;
  const VkBuffer cellHandle = cellBuffer->handle();
  const VkDescriptorSet cellSet = *set;
  const VkBuffer stagingHandle = staging->handle();
  structure.record = [&](VkCommandBuffer cmd) {
    // The head, zeros (empty masks) after it, then one thread per leaf ORs its slots in; the
    // construction's leaf bricks (an earlier submission) are visible to compute already.
    const VkBufferCopy head{0, 0, headBytes};
    vkCmdCopyBuffer(cmd, stagingHandle, cellHandle, 1, &head);
    if (cd.bytes > headBytes) vkCmdFillBuffer(cmd, cellHandle, headBytes, VK_WHOLE_SIZE, 0u);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cellPipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cellLayout.pipelineLayout(), 0, 1,
                            &cellSet, 0, nullptr);
    vkCmdPushConstants(cmd, cellLayout.pipelineLayout(), cellLayout.stages(), 0, sizeof cd.grid,
                       &cd.grid);
    vkCmdDispatch(cmd, cd.groups[0], cd.groups[1], cd.groups[2]);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  };

  const TraceLayout& layout = *m_traceLayout;
  const VkPipeline pipeline = m_trace;
  auto out = traceFrame(
      *m_device, *m_commands, layout, build, step, target, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
      "trace_compute", structure, [&](VkCommandBuffer cmd, VkDescriptorSet traceSet) {
        const glsl::TraceConstants& pc = step.trace.constants;
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.pipelineLayout(), 0, 1,
                                &traceSet, 0, nullptr);
        vkCmdPushConstants(cmd, layout.pipelineLayout(), layout.stages(), 0, sizeof pc, &pc);
        vkCmdDispatch(cmd, step.trace.groups[0], step.trace.groups[1], step.trace.groups[2]);
      });
  if (out) out->cellBytes = cd.bytes;
  return out;
}

}  // namespace bl::vk
