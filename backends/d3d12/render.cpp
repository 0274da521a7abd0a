// render.cpp — the ray-query render step (see render.h).
#include "render.h"

#include <cstring>

#include "core/align_up.h"
#include "core/passes/hlsl_sources.h"
#include "debug.h"
#include "pipeline.h"
#include "swapchain.h"

namespace bl::d3d12 {

namespace {
// The colour target: a 2D R8G8B8A8_UNORM texture the trace pass writes as a UAV.
Result<ComPtr<ID3D12Resource>> createColor(const Device& device, uint32_t w, uint32_t h) {
  D3D12_HEAP_PROPERTIES heap{};
  heap.Type = D3D12_HEAP_TYPE_DEFAULT;
  D3D12_RESOURCE_DESC desc{};
  desc.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE2D;
  desc.Width = w;
  desc.Height = h;
  desc.DepthOrArraySize = 1;
  desc.MipLevels = 1;
  desc.Format = DXGI_FORMAT_R8G8B8A8_UNORM;
  desc.SampleDesc.Count = 1;
  desc.Layout = D3D12_TEXTURE_LAYOUT_UNKNOWN;
  desc.Flags = D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS;
  ComPtr<ID3D12Resource> color;
  BL_D3D_TRY(device.handle()->CreateCommittedResource(&heap, D3D12_HEAP_FLAG_NONE, &desc,
                                                      D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
                                                      nullptr, IID_PPV_ARGS(&color)));
  setName(color.Get(), "render color");
  return color;
}
}  // namespace

Result<std::unique_ptr<RayQueryRenderer>> RayQueryRenderer::create(const Device& device,
                                                                   const Dxc& dxc) {
  if (!device.info().rayQuery)
    return Error{
        "D3D12: " + device.info().name +
        " has no DXR 1.1 (D3D12_RAYTRACING_TIER_1_1: inline ray queries); use --backend cpu"};
  std::unique_ptr<RayQueryRenderer> r(new RayQueryRenderer());
  r->m_device = &device;
  auto c = CommandContext::create(device);
  if (!c) return c.failure();
  r->m_commands = std::move(*c);
  r->m_layout = traceRootLayout();
  const RootLayout& layout = r->m_layout;

  auto root = createRootSignature(device, "trace root signature", layout);
  if (!root) return root.failure();
  r->m_root = *root;

  const render::TracePassDesc pass;
  const passes::HlslSource* src = passes::findHlsl(pass.shader);
  if (!src) return Error{std::string("internal: no embedded HLSL for ") + pass.shader};
  auto dxil = dxc.compile(pass.shader, src->text, L"cs_6_5");
  if (!dxil) return dxil.failure();
  auto pso = createComputePipeline(device, pass.shader, r->m_root.Get(), *dxil);
  if (!pso) return pso.failure();
  r->m_pipeline = *pso;
  return r;
}

Result<GpuRenderResult> RayQueryRenderer::render(GpuBuild& build, const render::RenderStep& step,
                                                 const RenderTarget& target) {
  const Device& device = *m_device;
  ID3D12Device5* d = device.handle();
  const glsl::TraceConstants& pc = step.trace.constants;
  const uint32_t w = pc.width, h = pc.height;
  const uint64_t pixels = uint64_t(w) * h;

  auto accel = BrickAccel::create(device, build, step.accel);
  if (!accel) return accel.failure();
  auto color = createColor(device, w, h);
  if (!color) return color.failure();
  const uint64_t pixelBytes = pixels * sizeof(glsl::TracePixel);
  auto pixelBuffer = Buffer::create(device, "render pixels", pixelBytes, MemoryKind::DeviceLocal);
  if (!pixelBuffer) return pixelBuffer.failure();
  const uint64_t rowPitch = alignUp(uint64_t(w) * 4, D3D12_TEXTURE_DATA_PITCH_ALIGNMENT);
  const uint64_t colorOffset = alignUp(pixelBytes, D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT);
  auto readback =
      Buffer::create(device, "render readback", colorOffset + rowPitch * h, MemoryKind::Readback);
  if (!readback) return readback.failure();

  // Descriptors: one block of m_layout.descriptorsPerPass, every entry written.
  ComPtr<ID3D12DescriptorHeap> heap;
  D3D12_DESCRIPTOR_HEAP_DESC hd{};
  hd.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
  hd.NumDescriptors = m_layout.descriptorsPerPass;
  hd.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
  BL_D3D_TRY(d->CreateDescriptorHeap(&hd, IID_PPV_ARGS(&heap)));
  setName(heap.Get(), step.trace.label + " descriptors");
  const uint32_t inc = d->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
  auto at = [&](uint32_t binding) {
    return D3D12_CPU_DESCRIPTOR_HANDLE{cpuHeapStart(heap.Get()).ptr +
                                       m_layout.descriptorIndex(binding) * inc};
  };
  {
    D3D12_SHADER_RESOURCE_VIEW_DESC tlas{};
    tlas.ViewDimension = D3D12_SRV_DIMENSION_RAYTRACING_ACCELERATION_STRUCTURE;
    tlas.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
    tlas.RaytracingAccelerationStructure.Location = (*accel)->tlas();
    d->CreateShaderResourceView(nullptr, &tlas, at(BL_SLOT_TLAS));
    const D3D12_SHADER_RESOURCE_VIEW_DESC atlas = build.atlas.sampledViewDesc();
    d->CreateShaderResourceView(build.atlas.handle(), &atlas, at(BL_SLOT_ATLAS_TEXTURE));
    const Buffer& bricks = build.buffer(build.plan.leafBricks);
    const D3D12_SHADER_RESOURCE_VIEW_DESC bricksView = rawSrvDesc(bricks.size());
    d->CreateShaderResourceView(bricks.handle(), &bricksView, at(BL_SLOT_SRC_BRICKS));
    D3D12_UNORDERED_ACCESS_VIEW_DESC colorView{};
    colorView.Format = DXGI_FORMAT_R8G8B8A8_UNORM;
    colorView.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE2D;
    d->CreateUnorderedAccessView(color->Get(), nullptr, &colorView, at(BL_SLOT_PICTURE));
    const Buffer& colors = build.buffer(build.plan.colors);
    const D3D12_SHADER_RESOURCE_VIEW_DESC colorsView = rawSrvDesc(colors.size());
    d->CreateShaderResourceView(colors.handle(), &colorsView, at(BL_SLOT_SRC_COLORS));
    const D3D12_UNORDERED_ACCESS_VIEW_DESC pixelView = rawUavDesc(pixelBytes);
    d->CreateUnorderedAccessView(pixelBuffer->handle(), nullptr, &pixelView,
                                 at(BL_SLOT_PIXELS));
  }
  // Every table entry is a slot of the ray-tracing family (its SRV and UAV slots are
  // consecutive in bl_slots.h: no gaps to fill with null descriptors).
  for (const RootParameter& p : m_layout.parameters)
    for (const TableEntry& e : p.entries) BL_CHECK(e.used);

  std::unique_ptr<TimestampQueries> queries;
  if (device.timestampFrequency() > 0) {
    auto q = TimestampQueries::create(device, 3);
    if (!q) return q.failure();
    queries = std::move(*q);
  }

  // ---- Record: AS build, trace, readback ----
  auto listResult = m_commands->begin();
  if (!listResult) return listResult.failure();
  ID3D12GraphicsCommandList4* list = *listResult;
  build.require(list, build.plan.aabbs, StateNonPixelShaderResource);
  build.require(list, build.plan.leafBricks, StateNonPixelShaderResource);
  build.require(list, build.plan.colors, StateNonPixelShaderResource);
  build.require(list, build.plan.atlas, StateNonPixelShaderResource);
  transition(list, pixelBuffer->handle(), D3D12_RESOURCE_STATE_COMMON,
             D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
  if (queries) queries->write(list, 0);
  beginEvent(list, step.accel.label);
  (*accel)->record(list);
  endEvent(list);
  if (queries) queries->write(list, 1);

  beginEvent(list, step.trace.label);
  ID3D12DescriptorHeap* heaps[] = {heap.Get()};
  list->SetDescriptorHeaps(1, heaps);
  list->SetComputeRootSignature(m_root.Get());
  list->SetPipelineState(m_pipeline.Get());
  list->SetComputeRoot32BitConstants(m_layout.parameterIndex(RootParameterKind::Constants),
                                     UINT(sizeof(glsl::TraceConstants) / 4), &pc, 0);
  const D3D12_GPU_DESCRIPTOR_HANDLE base = gpuHeapStart(heap.Get());
  for (RootParameterKind kind : {RootParameterKind::SrvTable, RootParameterKind::UavTable}) {
    const uint32_t index = m_layout.parameterIndex(kind);
    list->SetComputeRootDescriptorTable(index,
                                        {base.ptr + m_layout.parameters[index].heapOffset * inc});
  }
  list->Dispatch(step.trace.groups[0], step.trace.groups[1], step.trace.groups[2]);
  endEvent(list);
  if (queries) queries->write(list, 2);

  beginEvent(list, "read image");
  transition(list, color->Get(), D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
             D3D12_RESOURCE_STATE_COPY_SOURCE);
  transition(list, pixelBuffer->handle(), D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
             D3D12_RESOURCE_STATE_COPY_SOURCE);
  if (target.readback) {
    list->CopyBufferRegion(readback->handle(), 0, pixelBuffer->handle(), 0, pixelBytes);
    D3D12_TEXTURE_COPY_LOCATION src{};
    src.pResource = color->Get();
    src.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    src.SubresourceIndex = 0;
    D3D12_TEXTURE_COPY_LOCATION dst{};
    dst.pResource = readback->handle();
    dst.Type = D3D12_TEXTURE_COPY_TYPE_PLACED_FOOTPRINT;
    dst.PlacedFootprint.Offset = colorOffset;
    dst.PlacedFootprint.Footprint = {DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, UINT(rowPitch)};
    list->CopyTextureRegion(&dst, 0, 0, 0, &src, nullptr);
  }
  if (target.present) target.present->recordCopy(list, color->Get(), w, h, target.overlay);
  if (queries) queries->resolve(list);
  endEvent(list);
  if (auto s = m_commands->submitAndWait(); !s) return s.failure();

  GpuRenderResult out;
  out.width = int(w);
  out.height = int(h);
  out.accelSizes = (*accel)->sizes();
  if (queries) {
    const std::vector<uint64_t> ticks = queries->read();
    const double msPerTick = 1000.0 / double(device.timestampFrequency());
    out.asBuildMs = double(ticks[1] - ticks[0]) * msPerTick;
    out.traceMs = double(ticks[2] - ticks[1]) * msPerTick;
  }
  if (!target.readback) return out;
  out.pixels.resize(pixels);
  out.rgba.resize(pixels * 4);
  const uint8_t* mapped = static_cast<const uint8_t*>(readback->mapped());
  std::memcpy(out.pixels.data(), mapped, pixelBytes);
  for (uint32_t y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + size_t(y) * w * 4, mapped + colorOffset + y * rowPitch,
                size_t(w) * 4);
  for (const glsl::TracePixel& p : out.pixels) {
    out.hitPixels += p.flags & 1u;
    out.rays += 1 + ((p.flags >> 1) & 1u);
  }
  return out;
}

}  // namespace bl::d3d12
