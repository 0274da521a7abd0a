// construction.cpp — replays a ConstructionPlan (see construction.h).
#include "construction.h"

#include <algorithm>
#include <cstring>

#include "core/build_report.h"
#include "core/passes/atlas_readback.h"
#include "debug.h"

namespace bl::d3d12 {

using passes::ConstructionPlan;
using passes::InitialData;
using passes::ResourceDesc;
using passes::ResourceId;
using passes::ResourceKind;

static_assert(uint32_t(StateUnorderedAccess) == uint32_t(D3D12_RESOURCE_STATE_UNORDERED_ACCESS));
static_assert(uint32_t(StateNonPixelShaderResource) ==
              uint32_t(D3D12_RESOURCE_STATE_NON_PIXEL_SHADER_RESOURCE));
static_assert(uint32_t(StateIndirectArgument) == uint32_t(D3D12_RESOURCE_STATE_INDIRECT_ARGUMENT));
static_assert(uint32_t(StateCopyDest) == uint32_t(D3D12_RESOURCE_STATE_COPY_DEST));
static_assert(uint32_t(StateCopySource) == uint32_t(D3D12_RESOURCE_STATE_COPY_SOURCE));
static_assert(uint32_t(StateCommon) == uint32_t(D3D12_RESOURCE_STATE_COMMON));

namespace {

// One shader-visible CBV/SRV/UAV heap per build: a block of RootLayout::descriptorsPerPass
// descriptors per pass, every entry written (null descriptors where the pass binds nothing).
class PassDescriptors {
 public:
  Status create(const Device& device, const RootLayout& layout, const ConstructionPlan& plan,
                const GpuBuild& build) {
    ID3D12Device5* d = device.handle();
    m_perPass = layout.descriptorsPerPass;
    D3D12_DESCRIPTOR_HEAP_DESC hd{};
    hd.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
    hd.NumDescriptors = UINT(std::max<size_t>(1, plan.passes.size() * m_perPass));
    hd.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
    BL_D3D_TRY(d->CreateDescriptorHeap(&hd, IID_PPV_ARGS(&m_heap)));
    setName(m_heap.Get(), "construction descriptors");
    m_increment = d->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV);
    const D3D12_CPU_DESCRIPTOR_HANDLE base = cpuHeapStart(m_heap.Get());
    const D3D12_SHADER_RESOURCE_VIEW_DESC nullSrv = rawSrvDesc(4);
    const D3D12_UNORDERED_ACCESS_VIEW_DESC nullRawUav = rawUavDesc(4);
    const D3D12_UNORDERED_ACCESS_VIEW_DESC nullImageUav =
        Image3D::storageViewDesc(plan.resource(plan.atlas).format);

    for (size_t i = 0; i < plan.passes.size(); ++i) {
      const passes::Pass& p = plan.passes[i];
      for (const RootParameter& rp : layout.parameters) {
        if (rp.kind == RootParameterKind::Constants) continue;
        for (size_t e = 0; e < rp.entries.size(); ++e) {
          const TableEntry& entry = rp.entries[e];
          D3D12_CPU_DESCRIPTOR_HANDLE h{base.ptr +
                                        (i * m_perPass + rp.heapOffset + e) * m_increment};
          auto bound =
              std::find_if(p.bindings.begin(), p.bindings.end(),
                           [&](const passes::Binding& b) { return b.slot == entry.binding; });
          const bool has = entry.used && bound != p.bindings.end();
          if (rp.kind == RootParameterKind::SrvTable) {
            if (has) {
              const Buffer& buf = build.buffer(bound->resource);
              const D3D12_SHADER_RESOURCE_VIEW_DESC v = rawSrvDesc(buf.size());
              d->CreateShaderResourceView(buf.handle(), &v, h);
            } else {
              d->CreateShaderResourceView(nullptr, &nullSrv, h);
            }
          } else if (entry.view == ViewKind::Texture3DSint) {
            if (has) {
              BL_CHECK(plan.resource(bound->resource).kind == ResourceKind::Image3D);
              const D3D12_UNORDERED_ACCESS_VIEW_DESC v = build.atlas.storageViewDesc();
              d->CreateUnorderedAccessView(build.atlas.handle(), nullptr, &v, h);
            } else {
              d->CreateUnorderedAccessView(nullptr, nullptr, &nullImageUav, h);
            }
          } else if (has) {
            const Buffer& buf = build.buffer(bound->resource);
            const D3D12_UNORDERED_ACCESS_VIEW_DESC v = rawUavDesc(buf.size());
            d->CreateUnorderedAccessView(buf.handle(), nullptr, &v, h);
          } else {
            d->CreateUnorderedAccessView(nullptr, nullptr, &nullRawUav, h);
          }
        }
      }
    }
    return Ok{};
  }
  ID3D12DescriptorHeap* heap() const { return m_heap.Get(); }
  D3D12_GPU_DESCRIPTOR_HANDLE table(size_t pass, uint32_t heapOffset) const {
    return {gpuHeapStart(m_heap.Get()).ptr + (pass * m_perPass + heapOffset) * m_increment};
  }

 private:
  ComPtr<ID3D12DescriptorHeap> m_heap;
  uint32_t m_perPass = 0, m_increment = 0;
};

void applyTransitions(ID3D12GraphicsCommandList* list, GpuBuild& build,
                      const std::vector<Transition>& ts) {
  std::vector<D3D12_RESOURCE_BARRIER> barriers;
  for (const Transition& t : ts) {
    BL_CHECK(build.states[t.resource.index] == t.before);
    D3D12_RESOURCE_BARRIER b{};
    b.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
    b.Transition.pResource = build.resource(t.resource);
    b.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
    b.Transition.StateBefore = D3D12_RESOURCE_STATES(t.before);
    b.Transition.StateAfter = D3D12_RESOURCE_STATES(t.after);
    barriers.push_back(b);
    build.states[t.resource.index] = t.after;
  }
  if (!barriers.empty()) list->ResourceBarrier(UINT(barriers.size()), barriers.data());
}

}  // namespace

ID3D12Resource* GpuBuild::resource(ResourceId id) const {
  return plan.resource(id).kind == ResourceKind::Image3D ? atlas.handle()
                                                         : buffers[id.index].handle();
}

void GpuBuild::require(ID3D12GraphicsCommandList* list, ResourceId id, uint32_t state) {
  uint32_t& current = states[id.index];
  if (current == state) return;
  transition(list, resource(id), D3D12_RESOURCE_STATES(current), D3D12_RESOURCE_STATES(state));
  current = state;
}

Result<RunResult> Construction::run(const ConstructionPlan& plan, std::optional<AtlasReadback>) {
  auto statePlan = planStates(plan);
  if (!statePlan) return statePlan.failure();
  auto build = std::make_unique<GpuBuild>();
  build->plan = plan;
  build->states = statePlan->initial;

  // ---- Resources ----
  Status made = createPlanResources(
      *build,
      [&](const ResourceDesc& d) { return Image3D::create(m_device, d.name, d.extent, d.format); },
      [&](const ResourceDesc& d) {
        return Buffer::create(m_device, d.name, d.bytes, MemoryKind::DeviceLocal);
      });
  if (!made) return made.failure();
  const UploadLayout uploads = uploadLayout(plan);
  Buffer staging;
  if (uploads.bytes) {
    auto s = Buffer::create(m_device, "upload staging", uploads.bytes, MemoryKind::Upload);
    if (!s) return s.failure();
    staging = std::move(*s);
  }
  auto counterReadback =
      Buffer::create(m_device, "counters readback", BL_CTR_COUNT * 4, MemoryKind::Readback);
  if (!counterReadback) return counterReadback.failure();

  PassDescriptors descriptors;
  if (auto s = descriptors.create(m_device, m_pipelines.layout(), plan, *build); !s)
    return s.failure();
  const RootLayout& layout = m_pipelines.layout();
  const uint32_t constantsIndex = layout.parameterIndex(RootParameterKind::Constants);
  const uint32_t srvIndex = layout.parameterIndex(RootParameterKind::SrvTable);
  const uint32_t uavIndex = layout.parameterIndex(RootParameterKind::UavTable);
  const uint32_t srvOffset = layout.parameter(RootParameterKind::SrvTable).heapOffset;
  const uint32_t uavOffset = layout.parameter(RootParameterKind::UavTable).heapOffset;

  std::unique_ptr<TimestampQueries> queries;
  if (m_device.timestampFrequency() > 0) {
    auto q = TimestampQueries::create(m_device, uint32_t(plan.passes.size() + 1));
    if (!q) return q.failure();
    queries = std::move(*q);
  }

  // ---- Record ----
  auto listResult = m_commands.begin();
  if (!listResult) return listResult.failure();
  ID3D12GraphicsCommandList4* list = *listResult;

  beginEvent(list, "upload");
  applyTransitions(list, *build, statePlan->upload);
  for (const UploadSlot& u : uploads.slots) {
    std::memcpy(static_cast<uint8_t*>(staging.mapped()) + u.offset,
                plan.resources[u.resource].data.data(), u.bytes);
    list->CopyBufferRegion(build->buffers[u.resource].handle(), 0, staging.handle(), u.offset,
                           u.bytes);
  }
  endEvent(list);

  ID3D12DescriptorHeap* heaps[] = {descriptors.heap()};
  list->SetDescriptorHeaps(1, heaps);
  list->SetComputeRootSignature(m_pipelines.rootSignature());
  if (queries) queries->write(list, 0);
  for (size_t i = 0; i < plan.passes.size(); ++i) {
    const passes::Pass& p = plan.passes[i];
    const PassBarriers& pb = statePlan->passes[i];
    applyTransitions(list, *build, pb.transitions);
    if (pb.uavBarrier) uavBarrier(list);
    beginEvent(list, p.label);
    list->SetPipelineState(m_pipelines.pipeline(p.shader));
    list->SetComputeRoot32BitConstants(constantsIndex, UINT(sizeof(glsl::PassConstants) / 4),
                                       &p.constants, 0);
    list->SetComputeRootDescriptorTable(srvIndex, descriptors.table(i, srvOffset));
    list->SetComputeRootDescriptorTable(uavIndex, descriptors.table(i, uavOffset));
    if (p.dispatch.indirect())
      list->ExecuteIndirect(m_pipelines.dispatchSignature(), 1,
                            build->buffer(p.dispatch.argsBuffer).handle(), p.dispatch.argsOffset,
                            nullptr, 0);
    else
      list->Dispatch(p.dispatch.groups[0], p.dispatch.groups[1], p.dispatch.groups[2]);
    endEvent(list);
    if (queries) queries->write(list, uint32_t(i + 1));
  }

  beginEvent(list, "read counters");
  applyTransitions(list, *build, statePlan->readback);
  list->CopyBufferRegion(counterReadback->handle(), 0, build->buffer(plan.counters).handle(), 0,
                         BL_CTR_COUNT * 4);
  if (queries) queries->resolve(list);
  endEvent(list);
  if (auto s = m_commands.submitAndWait(); !s) return s.failure();
  BL_CHECK(build->states == statePlan->final);

  // ---- Results ----
  std::vector<std::pair<std::string, double>> timings;
  if (queries)
    timings = passTimings(plan, queries->read(), 64, 1e9 / double(m_device.timestampFrequency()));
  return finishRun(std::move(build), counterReadback->mapped(), std::move(timings));
}

Result<std::vector<uint8_t>> Construction::readBuffer(GpuBuild& build, ResourceId id,
                                                      uint64_t offset, uint64_t bytes) {
  std::vector<uint8_t> out(bytes);
  if (!bytes) return out;
  BL_CHECK(build.plan.resource(id).kind == ResourceKind::Buffer);
  auto rb = Buffer::create(m_device, "readback " + build.plan.resource(id).name, bytes,
                           MemoryKind::Readback);
  if (!rb) return rb.failure();
  auto list = m_commands.begin();
  if (!list) return list.failure();
  build.require(*list, id, StateCopySource);
  (*list)->CopyBufferRegion(rb->handle(), 0, build.buffer(id).handle(), offset, bytes);
  if (auto s = m_commands.submitAndWait(); !s) return s.failure();
  std::memcpy(out.data(), rb->mapped(), bytes);
  return out;
}

Status Construction::readBack(GpuBuild& build, bool samples, uint32_t extraSlots,
                              std::vector<glsl::Brick>& leaves, BrickAtlas& atlas) {
  const uint32_t count = build.leafBrickCount;
  const uint32_t slots = passes::startReadback(count, samples, extraSlots, leaves, atlas);
  if (count == 0 && slots == 0) return Ok{};

  // The buffer's layout (bricks, then the texture's used box as a placed footprint): layout.h.
  static_assert(kTexturePitchAlignment == D3D12_TEXTURE_DATA_PITCH_ALIGNMENT);
  static_assert(kTexturePlacementAlignment == D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT);
  const uint32_t texelBytes = build.atlas.texelBytes();
  const AtlasReadbackLayout l =
      atlasReadbackLayout(count, slots, build.plan.atlasSlots, texelBytes);
  const uint64_t brickBytes = l.brickBytes;
  const uint64_t needed = samples ? l.totalBytes : brickBytes;
  if (m_readback.size() < needed) {
    m_readback = Buffer();  // free the smaller one first
    const uint64_t size = (needed + (1u << 20) - 1) & ~uint64_t((1u << 20) - 1);  // whole MiB
    auto rb = Buffer::create(m_device, "readback", size, MemoryKind::Readback);
    if (!rb) return rb.failure();
    m_readback = std::move(*rb);
  }
  auto listResult = m_commands.begin();
  if (!listResult) return listResult.failure();
  ID3D12GraphicsCommandList4* list = *listResult;
  beginEvent(list, samples ? "read atlas" : "read leaf bricks");
  if (brickBytes) {
    build.require(list, build.plan.leafBricks, StateCopySource);
    list->CopyBufferRegion(m_readback.handle(), 0, build.buffer(build.plan.leafBricks).handle(), 0,
                           brickBytes);
  }
  if (slots) {
    build.require(list, build.plan.atlas, StateCopySource);
    D3D12_TEXTURE_COPY_LOCATION src{};
    src.pResource = build.atlas.handle();
    src.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    src.SubresourceIndex = 0;
    D3D12_TEXTURE_COPY_LOCATION dst{};
    dst.pResource = m_readback.handle();
    dst.Type = D3D12_TEXTURE_COPY_TYPE_PLACED_FOOTPRINT;
    dst.PlacedFootprint.Offset = l.textureOffset;
    dst.PlacedFootprint.Footprint = {build.atlas.typelessFormat(), l.width, l.height, l.depth,
                                     UINT(l.rowPitch)};
    D3D12_BOX box{0, 0, 0, l.width, l.height, l.depth};
    list->CopyTextureRegion(&dst, 0, 0, 0, &src, &box);
  }
  endEvent(list);
  if (auto s = m_commands.submitAndWait(); !s) return s.failure();

  const uint8_t* base = static_cast<const uint8_t*>(m_readback.mapped());
  passes::takeLeafBricks(base, count, leaves, atlas);
  if (slots) {
    atlas.samples.resize(size_t(slots) * BL_BRICK_SAMPLE_COUNT * texelBytes);  // not zeroed
    unpackAtlasSamples(l, base, atlas.samples.data());
  }
  return Ok{};
}

}  // namespace bl::d3d12
