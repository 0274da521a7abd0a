// render.cpp — the D3D12 frame replayer (see render.h).
#include "render.h"

#include <cstring>
#include <optional>
#include <string>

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

// The root signature and PSO of `pass` over its slot family's layout.
Result<TraceComputePass> createPass(const Device& device, const Dxc& dxc,
                                    const render::TraceShader& pass) {
  const char* shader = pass.shader;
  TraceComputePass p;
  p.layout = familyRootLayout(pass.family, pass.constantBytes / 4);
  auto root = createRootSignature(device, std::string(shader) + " root signature", p.layout);
  if (!root) return root.failure();
  p.root = *root;
  const passes::HlslSource* src = passes::findHlsl(shader);
  if (!src) return Error{std::string("internal: no embedded HLSL for ") + shader};
  auto dxil = dxc.compile(shader, src->text, L"cs_6_5");
  if (!dxil) return dxil.failure();
  auto pso = createComputePipeline(device, shader, p.root.Get(), *dxil);
  if (!pso) return pso.failure();
  p.pipeline = *pso;
  return p;
}

// Records one dispatch of `pass` with its constants (as many DWORDs as its root layout has) and
// its descriptor block at `block`.
void recordPass(ID3D12GraphicsCommandList* list, const TraceComputePass& pass,
                D3D12_GPU_DESCRIPTOR_HANDLE block, uint32_t increment, const void* constants,
                const std::array<uint32_t, 3>& groups) {
  const RootLayout& layout = pass.layout;
  list->SetComputeRootSignature(pass.root.Get());
  list->SetPipelineState(pass.pipeline.Get());
  list->SetComputeRoot32BitConstants(layout.parameterIndex(RootParameterKind::Constants),
                                     layout.parameter(RootParameterKind::Constants).constantCount,
                                     constants, 0);
  for (const RootParameter& p : layout.parameters)
    if (p.kind != RootParameterKind::Constants)
      list->SetComputeRootDescriptorTable(layout.parameterIndex(p.kind),
                                          {block.ptr + uint64_t(p.heapOffset) * increment});
  list->Dispatch(groups[0], groups[1], groups[2]);
}

// A frame resource's state (the build's are GpuBuild::require's).
struct Tracked {
  ID3D12Resource* resource = nullptr;
  D3D12_RESOURCE_STATES state = D3D12_RESOURCE_STATE_COMMON;
  void require(ID3D12GraphicsCommandList* list, D3D12_RESOURCE_STATES to) {
    if (state == to) return;
    transition(list, resource, state, to);
    state = to;
  }
};

// The frame's own resources, made before recording.
struct FrameResources {
  ComPtr<ID3D12Resource> color;
  std::optional<Buffer> pixels, readback, cells, cellUpload;
  std::unique_ptr<BrickAccel> accel;
  uint64_t pixelBytes = 0, rowPitch = 0, colorOffset = 0;
  Tracked colorState, pixelState, cellState;
};

// Makes every resource `frame`'s jobs name. The cell table's head and zeroed pages go up in one
// copy: D3D12 has no fill-buffer command short of a UAV clear, which needs a CPU descriptor heap
// too.
Status makeResources(const Device& device, GpuBuild& build, const render::RenderFrame& frame,
                     FrameResources& r) {
  const uint32_t w = frame.width, h = frame.height;
  Status s = take(r.color, createColor(device, w, h));
  r.colorState = {r.color.Get(), D3D12_RESOURCE_STATE_UNORDERED_ACCESS};
  r.pixelBytes = uint64_t(w) * h * sizeof(glsl::TracePixel);
  if (s) s = take(r.pixels, Buffer::create(device, "render pixels", r.pixelBytes,
                                           MemoryKind::DeviceLocal));
  r.rowPitch = alignUp(uint64_t(w) * 4, D3D12_TEXTURE_DATA_PITCH_ALIGNMENT);
  r.colorOffset = alignUp(r.pixelBytes, D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT);
  if (s) s = take(r.readback, Buffer::create(device, "render readback",
                                             r.colorOffset + r.rowPitch * h, MemoryKind::Readback));
  if (s && frame.uses(render::FrameResource::Tlas))
    s = take(r.accel, BrickAccel::create(device, build, frame.accel));
  const render::CellBuildDesc& cd = frame.cells;
  if (s && frame.uses(render::FrameResource::CellTable))
    s = take(r.cells, Buffer::create(device, cd.label + " table", cd.bytes,
                                     MemoryKind::DeviceLocal));
  if (s && frame.hasJob(render::FrameJobKind::UploadCellHead)) {
    if (!cd.head) return Error{"internal: a cell table upload without its head"};
    s = take(r.cellUpload, Buffer::create(device, cd.label + " upload", cd.bytes,
                                          MemoryKind::Upload));
    if (s) {
      const uint64_t headBytes = 4 * uint64_t(cd.head->size());
      std::memcpy(r.cellUpload->mapped(), cd.head->data(), headBytes);
      std::memset(static_cast<uint8_t*>(r.cellUpload->mapped()) + headBytes, 0,
                  cd.bytes - headBytes);
    }
  }
  if (!s) return s;
  r.pixelState = {r.pixels->handle(), D3D12_RESOURCE_STATE_COMMON};
  if (r.cells) r.cellState = {r.cells->handle(), D3D12_RESOURCE_STATE_COMMON};
  return Ok{};
}

// Writes the view of `b` (a binding of `job`) at `at`.
Status writeView(ID3D12Device5* d, const GpuBuild& build, const FrameResources& r,
                 const render::FrameJob& job, const render::FrameBinding& b,
                 D3D12_CPU_DESCRIPTOR_HANDLE at) {
  const passes::SlotInfo* slot = passes::findSlot(b.slot);
  if (!slot) return Error{"internal: " + job.label + " binds an unknown slot"};
  const bool uav = slot->slotClass() == passes::SlotClass::Uav;
  auto rawView = [&](const Buffer& buffer) {
    if (uav) {
      const D3D12_UNORDERED_ACCESS_VIEW_DESC v = rawUavDesc(buffer.size());
      d->CreateUnorderedAccessView(buffer.handle(), nullptr, &v, at);
    } else {
      const D3D12_SHADER_RESOURCE_VIEW_DESC v = rawSrvDesc(buffer.size());
      d->CreateShaderResourceView(buffer.handle(), &v, at);
    }
  };
  switch (b.resource) {
    case render::FrameResource::Build:
      if (uav) return Error{"internal: " + job.label + " writes a resource of the build"};
      if (slot->type == passes::SlotType::SampledImage3D) {
        if (b.build.index != build.plan.atlas.index)
          return Error{"internal: " + job.label + " samples a build resource that is no atlas"};
        const D3D12_SHADER_RESOURCE_VIEW_DESC atlas = build.atlas.sampledViewDesc();
        d->CreateShaderResourceView(build.atlas.handle(), &atlas, at);
      } else {
        rawView(build.buffer(b.build));
      }
      return Ok{};
    case render::FrameResource::Tlas: {
      if (!r.accel) return Error{"internal: " + job.label + " traces without a TLAS"};
      D3D12_SHADER_RESOURCE_VIEW_DESC tlas{};
      tlas.ViewDimension = D3D12_SRV_DIMENSION_RAYTRACING_ACCELERATION_STRUCTURE;
      tlas.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
      tlas.RaytracingAccelerationStructure.Location = r.accel->tlas();
      d->CreateShaderResourceView(nullptr, &tlas, at);
      return Ok{};
    }
    case render::FrameResource::CellTable:
      rawView(*r.cells);
      return Ok{};
    case render::FrameResource::Picture: {
      D3D12_UNORDERED_ACCESS_VIEW_DESC colorView{};
      colorView.Format = DXGI_FORMAT_R8G8B8A8_UNORM;
      colorView.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE2D;
      d->CreateUnorderedAccessView(r.color.Get(), nullptr, &colorView, at);
      return Ok{};
    }
    case render::FrameResource::Pixels:
      rawView(*r.pixels);
      return Ok{};
  }
  return Error{"internal: " + job.label + " binds an unknown resource"};
}

// The state transitions before a pass: what it reads to NON_PIXEL_SHADER_RESOURCE, what it
// writes to UNORDERED_ACCESS.
void requireBindings(ID3D12GraphicsCommandList* list, GpuBuild& build, FrameResources& r,
                     const render::FrameJob& job) {
  for (const render::FrameBinding& b : job.bindings) {
    const passes::SlotInfo* slot = passes::findSlot(b.slot);
    const bool uav = slot && slot->slotClass() == passes::SlotClass::Uav;
    const D3D12_RESOURCE_STATES state = uav ? D3D12_RESOURCE_STATE_UNORDERED_ACCESS
                                            : D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE;
    switch (b.resource) {
      case render::FrameResource::Build:
        build.require(list, b.build, StateNonPixelShaderResource);
        break;
      case render::FrameResource::CellTable:
        r.cellState.require(list, state);
        break;
      case render::FrameResource::Picture:
        r.colorState.require(list, state);
        break;
      case render::FrameResource::Pixels:
        r.pixelState.require(list, state);
        break;
      case render::FrameResource::Tlas:
        break;  // acceleration structures stay in their state
    }
  }
}
}  // namespace

TraceCaps traceCaps(const Device& device) {
  const DeviceInfo& info = device.info();
  return {.name = info.name, .rayQuery = info.rayQuery, .software = info.type != "hardware"};
}

Result<std::unique_ptr<FrameReplayer>> FrameReplayer::create(const Device& device,
                                                             const Dxc& dxc) {
  std::unique_ptr<FrameReplayer> r(new FrameReplayer());
  r->m_device = &device;
  r->m_dxc = &dxc;
  if (Status s = take(r->m_commands, CommandContext::create(device)); !s) return s.failure();
  return r;
}

Result<const TraceComputePass*> FrameReplayer::pass(const render::FrameJob& job) {
  if (auto it = m_passes.find(job.shader.shader); it != m_passes.end()) return &it->second;
  static_assert(sizeof(glsl::TraceConstants) % 4 == 0 && sizeof(glsl::TraceCellGrid) % 4 == 0);
  auto made = createPass(*m_device, *m_dxc, job.shader);
  if (!made) return made.failure();
  return &m_passes.emplace(job.shader.shader, std::move(*made)).first->second;
}

Result<GpuRenderResult> FrameReplayer::render(GpuBuild& build, const render::RenderFrame& frame,
                                              const RenderTarget& target) {
  if (auto path = chooseTracePath(traceCaps(*m_device), frame.path); !path)
    return path.failure();
  if (frame.jobs.empty()) return Error{"internal: a frame without jobs"};
  const Device& device = *m_device;
  ID3D12Device5* d = device.handle();
  const uint32_t w = frame.width, h = frame.height;
  const uint64_t pixels = uint64_t(w) * h;
  FrameResources r;
  if (Status s = makeResources(device, build, frame, r); !s) return s.failure();

  // Every pass's pipeline and its block of the descriptor heap, every entry written (the trace
  // families' SRV and UAV slots are consecutive in bl_slots.h: no gaps to fill).
  std::vector<const TraceComputePass*> passes(frame.jobs.size(), nullptr);
  std::vector<uint32_t> blocks(frame.jobs.size(), 0);
  uint32_t descriptors = 0;
  for (size_t i = 0; i < frame.jobs.size(); ++i) {
    const render::FrameJob& job = frame.jobs[i];
    if (job.kind == render::FrameJobKind::TraceRays)
      return Error{"internal: D3D12 has no ray-tracing-pipeline trace path"};
    if (job.kind != render::FrameJobKind::Dispatch) continue;
    auto p = pass(job);
    if (!p) return p.failure();
    passes[i] = *p;
    blocks[i] = descriptors;
    descriptors += passes[i]->layout.descriptorsPerPass;
  }
  ComPtr<ID3D12DescriptorHeap> heap;
  D3D12_DESCRIPTOR_HEAP_DESC hd{};
  hd.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
  hd.NumDescriptors = descriptors;
  hd.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
  BL_D3D_TRY(d->CreateDescriptorHeap(&hd, IID_PPV_ARGS(&heap)));
  setName(heap.Get(), std::string(tracePathName(frame.path)) + " frame descriptors");
  const uint32_t inc = d->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
  for (size_t i = 0; i < frame.jobs.size(); ++i) {
    if (!passes[i]) continue;
    const render::FrameJob& job = frame.jobs[i];
    const RootLayout& layout = passes[i]->layout;
    for (const RootParameter& p : layout.parameters)
      for (const TableEntry& e : p.entries) {
        BL_CHECK(e.used);
        const render::FrameBinding* b = job.binding(e.binding);
        if (!b)
          return Error{"internal: " + job.label + " leaves slot " + std::to_string(e.binding) +
                       " unbound"};
        const uint64_t index = blocks[i] + layout.descriptorIndex(e.binding);
        const D3D12_CPU_DESCRIPTOR_HANDLE at{cpuHeapStart(heap.Get()).ptr + index * inc};
        if (Status s = writeView(d, build, r, job, *b, at); !s) return s.failure();
      }
  }

  std::unique_ptr<TimestampQueries> queries;
  if (device.timestampFrequency() > 0)
    if (Status s = take(queries, TimestampQueries::create(device, 3)); !s) return s.failure();

  auto listResult = m_commands->begin();
  if (!listResult) return listResult.failure();
  ID3D12GraphicsCommandList4* list = *listResult;
  ID3D12DescriptorHeap* heaps[] = {heap.Get()};
  list->SetDescriptorHeaps(1, heaps);
  const D3D12_GPU_DESCRIPTOR_HANDLE base = gpuHeapStart(heap.Get());
  if (queries) queries->write(list, 0);
  render::FramePhase phase = frame.jobs.front().phase;
  for (size_t i = 0; i < frame.jobs.size(); ++i) {
    const render::FrameJob& job = frame.jobs[i];
    // Timestamp k where phase k begins: 1 = the trace, 2 = the readback.
    if (job.phase != phase && queries) queries->write(list, uint32_t(job.phase));
    phase = job.phase;
    beginEvent(list, job.label);
    switch (job.kind) {
      case render::FrameJobKind::UploadCellHead:
        r.cellState.require(list, D3D12_RESOURCE_STATE_COPY_DEST);
        list->CopyBufferRegion(r.cells->handle(), 0, r.cellUpload->handle(), 0,
                               frame.cells.bytes);
        break;
      case render::FrameJobKind::BuildAccel:
        build.require(list, frame.accel.aabbs, StateNonPixelShaderResource);
        r.accel->record(list);
        break;
      case render::FrameJobKind::Dispatch:
        requireBindings(list, build, r, job);
        recordPass(list, *passes[i], {base.ptr + uint64_t(blocks[i]) * inc}, inc,
                   job.constants.data(), job.groups);
        break;
      case render::FrameJobKind::TraceRays:
        break;  // refused above
      case render::FrameJobKind::ReadImage:
        r.colorState.require(list, D3D12_RESOURCE_STATE_COPY_SOURCE);
        r.pixelState.require(list, D3D12_RESOURCE_STATE_COPY_SOURCE);
        if (target.readback) {
          list->CopyBufferRegion(r.readback->handle(), 0, r.pixels->handle(), 0, r.pixelBytes);
          D3D12_TEXTURE_COPY_LOCATION src{};
          src.pResource = r.color.Get();
          src.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
          src.SubresourceIndex = 0;
          D3D12_TEXTURE_COPY_LOCATION dst{};
          dst.pResource = r.readback->handle();
          dst.Type = D3D12_TEXTURE_COPY_TYPE_PLACED_FOOTPRINT;
          dst.PlacedFootprint.Offset = r.colorOffset;
          dst.PlacedFootprint.Footprint = {DXGI_FORMAT_R8G8B8A8_UNORM, w, h, 1, UINT(r.rowPitch)};
          list->CopyTextureRegion(&dst, 0, 0, 0, &src, nullptr);
        }
        if (target.present)
          target.present->recordCopy(list, r.color.Get(), w, h, target.overlay);
        break;
    }
    endEvent(list);
  }
  if (queries) queries->resolve(list);
  if (auto s = m_commands->submitAndWait(); !s) return s.failure();

  GpuRenderResult out;
  out.width = int(w);
  out.height = int(h);
  if (r.accel) out.accelSizes = r.accel->sizes();
  if (r.cells) out.cellBytes = frame.cells.bytes;
  if (queries) {
    const std::vector<uint64_t> ticks = queries->read();
    const double msPerTick = 1000.0 / double(device.timestampFrequency());
    out.asBuildMs = double(ticks[1] - ticks[0]) * msPerTick;
    out.traceMs = double(ticks[2] - ticks[1]) * msPerTick;
  }
  if (!target.readback) return out;
  out.pixels.resize(pixels);
  out.rgba.resize(pixels * 4);
  const uint8_t* mapped = static_cast<const uint8_t*>(r.readback->mapped());
  std::memcpy(out.pixels.data(), mapped, r.pixelBytes);
  for (uint32_t y = 0; y < h; ++y)
    std::memcpy(out.rgba.data() + size_t(y) * w * 4, mapped + r.colorOffset + y * r.rowPitch,
                size_t(w) * 4);
  for (const glsl::TracePixel& p : out.pixels) {
    out.hitPixels += p.flags & 1u;
    out.rays += 1 + ((p.flags >> 1) & 1u);
  }
  return out;
}

}  // namespace bl::d3d12
