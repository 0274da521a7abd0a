// render.cpp — the render step's two D3D12 paths (see render.h).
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
}  // namespace

Result<std::unique_ptr<TraceRenderer>> TraceRenderer::create(const Device& device, const Dxc& dxc,
                                                             TracePath path) {
  if (path == TracePath::RayQuery && !device.info().rayQuery)
    return Error{"D3D12: " + device.info().name +
                 " has no DXR 1.1 (D3D12_RAYTRACING_TIER_1_1: inline ray queries); use --trace "
                 "compute"};
  if (path != TracePath::RayQuery && path != TracePath::Compute)
    return Error{std::string("internal: D3D12 has no ") + tracePathName(path) + " trace path"};
  std::unique_ptr<TraceRenderer> r(new TraceRenderer());
  r->m_device = &device;
  r->m_path = path;
  auto c = CommandContext::create(device);
  if (!c) return c.failure();
  r->m_commands = std::move(*c);
  static_assert(sizeof(glsl::TraceConstants) % 4 == 0 && sizeof(glsl::TraceCellGrid) % 4 == 0);
  auto trace = createPass(device, dxc, render::traceShader(path));
  if (!trace) return trace.failure();
  r->m_trace = std::move(*trace);
  if (path == TracePath::Compute) {
    auto cells = createPass(device, dxc, render::cellShader());
    if (!cells) return cells.failure();
    r->m_cells = std::move(*cells);
  }
  return r;
}

Result<GpuRenderResult> TraceRenderer::render(GpuBuild& build, const render::RenderStep& step,
                                              const RenderTarget& target) {
  const Device& device = *m_device;
  ID3D12Device5* d = device.handle();
  const bool compute = m_path == TracePath::Compute;
  const render::CellBuildDesc& cd = step.cells;
  if (compute)
    if (Status fits = render::computeTraceFits(cd); !fits) return fits.failure();
  const glsl::TraceConstants& pc = step.trace.constants;
  const uint32_t w = pc.width, h = pc.height;
  const uint64_t pixels = uint64_t(w) * h;

  // The structure the path walks: the acceleration structures, or the cell table (its head
  // and zeroed pages uploaded in one copy: D3D12 has no fill-buffer command short of a UAV
  // clear, which needs a CPU descriptor heap too).
  std::unique_ptr<BrickAccel> accel;
  std::optional<Buffer> cells, cellUpload;
  if (compute) {
    auto table = Buffer::create(device, cd.label + " table", cd.bytes, MemoryKind::DeviceLocal);
    if (!table) return table.failure();
    cells = std::move(*table);
    auto upload = Buffer::create(device, cd.label + " upload", cd.bytes, MemoryKind::Upload);
    if (!upload) return upload.failure();
    cellUpload = std::move(*upload);
    const uint64_t headBytes = 4 * uint64_t(cd.head->size());
    std::memcpy(cellUpload->mapped(), cd.head->data(), headBytes);
    std::memset(static_cast<uint8_t*>(cellUpload->mapped()) + headBytes, 0, cd.bytes - headBytes);
  } else {
    auto made = BrickAccel::create(device, build, step.accel);
    if (!made) return made.failure();
    accel = std::move(*made);
  }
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

  // Descriptors: the trace pass's block, then trace_cells' (compute), every entry written.
  const uint32_t cellBlock = m_trace.layout.descriptorsPerPass;
  ComPtr<ID3D12DescriptorHeap> heap;
  D3D12_DESCRIPTOR_HEAP_DESC hd{};
  hd.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
  hd.NumDescriptors = cellBlock + (compute ? m_cells.layout.descriptorsPerPass : 0);
  hd.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
  BL_D3D_TRY(d->CreateDescriptorHeap(&hd, IID_PPV_ARGS(&heap)));
  setName(heap.Get(), step.trace.label + " descriptors");
  const uint32_t inc = d->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
  const Buffer& bricks = build.buffer(build.plan.leafBricks);
  const Buffer& colors = build.buffer(build.plan.colors);
  // A build without LOD binds its leaves as the coarse bricks (the trace never reads them).
  const Buffer& coarse =
      build.plan.coarseBricks.valid() ? build.buffer(build.plan.coarseBricks) : bricks;
  // The view of `binding` (a slot of the trace families) at `at`.
  auto writeView = [&](uint32_t binding, D3D12_CPU_DESCRIPTOR_HANDLE at) -> Status {
    auto rawSrv = [&](const Buffer& b) {
      const D3D12_SHADER_RESOURCE_VIEW_DESC v = rawSrvDesc(b.size());
      d->CreateShaderResourceView(b.handle(), &v, at);
    };
    auto rawUav = [&](const Buffer& b) {
      const D3D12_UNORDERED_ACCESS_VIEW_DESC v = rawUavDesc(b.size());
      d->CreateUnorderedAccessView(b.handle(), nullptr, &v, at);
    };
    switch (binding) {
      case BL_SLOT_TLAS: {
        D3D12_SHADER_RESOURCE_VIEW_DESC tlas{};
        tlas.ViewDimension = D3D12_SRV_DIMENSION_RAYTRACING_ACCELERATION_STRUCTURE;
        tlas.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
        tlas.RaytracingAccelerationStructure.Location = accel->tlas();
        d->CreateShaderResourceView(nullptr, &tlas, at);
        return Ok{};
      }
      case BL_SLOT_ATLAS_TEXTURE: {
        const D3D12_SHADER_RESOURCE_VIEW_DESC atlas = build.atlas.sampledViewDesc();
        d->CreateShaderResourceView(build.atlas.handle(), &atlas, at);
        return Ok{};
      }
      case BL_SLOT_SRC_BRICKS:
        rawSrv(bricks);
        return Ok{};
      case BL_SLOT_SRC_COLORS:
        rawSrv(colors);
        return Ok{};
      case BL_SLOT_SRC_CELLS:
        rawSrv(*cells);
        return Ok{};
      case BL_SLOT_COARSE_BRICKS:
        rawSrv(coarse);
        return Ok{};
      case BL_SLOT_PICTURE: {
        D3D12_UNORDERED_ACCESS_VIEW_DESC colorView{};
        colorView.Format = DXGI_FORMAT_R8G8B8A8_UNORM;
        colorView.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE2D;
        d->CreateUnorderedAccessView(color->Get(), nullptr, &colorView, at);
        return Ok{};
      }
      case BL_SLOT_PIXELS:
        rawUav(*pixelBuffer);
        return Ok{};
      case BL_SLOT_CELLS:
        rawUav(*cells);
        return Ok{};
      default:
        return Error{"internal: trace slot " + std::to_string(binding) + " without a resource"};
    }
  };
  // Every table entry of a trace family is one of its slots (their SRV and UAV slots are
  // consecutive in bl_slots.h: no gaps to fill with null descriptors).
  auto writeBlock = [&](const RootLayout& layout, uint32_t first) -> Status {
    for (const RootParameter& p : layout.parameters)
      for (const TableEntry& e : p.entries) {
        BL_CHECK(e.used);
        const uint64_t index = first + layout.descriptorIndex(e.binding);
        const D3D12_CPU_DESCRIPTOR_HANDLE at{cpuHeapStart(heap.Get()).ptr + index * inc};
        if (Status s = writeView(e.binding, at); !s) return s;
      }
    return Ok{};
  };
  if (Status s = writeBlock(m_trace.layout, 0); !s) return s.failure();
  if (compute)
    if (Status s = writeBlock(m_cells.layout, cellBlock); !s) return s.failure();

  std::unique_ptr<TimestampQueries> queries;
  if (device.timestampFrequency() > 0) {
    auto q = TimestampQueries::create(device, 3);
    if (!q) return q.failure();
    queries = std::move(*q);
  }

  // ---- Record: the structure, the trace, the readback ----
  auto listResult = m_commands->begin();
  if (!listResult) return listResult.failure();
  ID3D12GraphicsCommandList4* list = *listResult;
  if (!compute) build.require(list, build.plan.aabbs, StateNonPixelShaderResource);
  build.require(list, build.plan.leafBricks, StateNonPixelShaderResource);
  build.require(list, build.plan.colors, StateNonPixelShaderResource);
  build.require(list, build.plan.atlas, StateNonPixelShaderResource);
  if (compute && build.plan.coarseBricks.valid())
    build.require(list, build.plan.coarseBricks, StateNonPixelShaderResource);
  transition(list, pixelBuffer->handle(), D3D12_RESOURCE_STATE_COMMON,
             D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
  ID3D12DescriptorHeap* heaps[] = {heap.Get()};
  list->SetDescriptorHeaps(1, heaps);
  const D3D12_GPU_DESCRIPTOR_HANDLE base = gpuHeapStart(heap.Get());
  if (queries) queries->write(list, 0);
  if (compute) {
    // The head and zeroed pages, then one thread per leaf ORs its slot in (trace_cells), then
    // the table is read-only for the trace.
    beginEvent(list, cd.label);
    transition(list, cells->handle(), D3D12_RESOURCE_STATE_COMMON,
               D3D12_RESOURCE_STATE_COPY_DEST);
    list->CopyBufferRegion(cells->handle(), 0, cellUpload->handle(), 0, cd.bytes);
    transition(list, cells->handle(), D3D12_RESOURCE_STATE_COPY_DEST,
               D3D12_RESOURCE_STATE_UNORDERED_ACCESS);
    recordPass(list, m_cells, {base.ptr + uint64_t(cellBlock) * inc}, inc, &cd.grid, cd.groups);
    transition(list, cells->handle(), D3D12_RESOURCE_STATE_UNORDERED_ACCESS,
               D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE);
    endEvent(list);
  } else {
    beginEvent(list, step.accel.label);
    accel->record(list);
    endEvent(list);
  }
  if (queries) queries->write(list, 1);

  beginEvent(list, step.trace.label);
  recordPass(list, m_trace, base, inc, &pc, step.trace.groups);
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
  if (accel) out.accelSizes = accel->sizes();
  if (compute) out.cellBytes = cd.bytes;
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
