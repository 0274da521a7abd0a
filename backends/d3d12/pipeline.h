// pipeline.h — the construction's root signature (built from layout.h's RootLayout, which
// follows the binding scheme of shaders/shared/bl_slots.h: one root signature for every pass),
// one compute PSO per shader variant (embedded HLSL compiled by dxc.h), and the command
// signature of every indirect dispatch (ExecuteIndirect, layout.h's CommandSignatureLayout).
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "core/passes/pass_list.h"
#include "device.h"
#include "dxc.h"
#include "layout.h"

namespace bl::d3d12 {

// Serializes a version 1.1 root signature and creates it.
Result<ComPtr<ID3D12RootSignature>> createRootSignature(const Device& device,
                                                        const std::string& name,
                                                        const D3D12_ROOT_SIGNATURE_DESC1& desc);
// The root signature of `layout` (root_layout.h: the passes' or the trace's), one to one.
Result<ComPtr<ID3D12RootSignature>> createRootSignature(const Device& device,
                                                        const std::string& name,
                                                        const RootLayout& layout);
// A compute PSO from DXIL.
Result<ComPtr<ID3D12PipelineState>> createComputePipeline(const Device& device,
                                                          const std::string& name,
                                                          ID3D12RootSignature* root,
                                                          const std::vector<uint8_t>& dxil);

class PassPipelines {
 public:
  static Result<std::unique_ptr<PassPipelines>> create(const Device& device, const Dxc& dxc);

  const RootLayout& layout() const { return m_layout; }
  ID3D12RootSignature* rootSignature() const { return m_root.Get(); }
  ID3D12PipelineState* pipeline(passes::ShaderId id) const {
    return m_pipelines[uint32_t(id)].Get();
  }
  ID3D12CommandSignature* dispatchSignature() const { return m_dispatch.Get(); }

 private:
  PassPipelines() = default;
  RootLayout m_layout;
  ComPtr<ID3D12RootSignature> m_root;
  std::array<ComPtr<ID3D12PipelineState>, passes::kShaderCount> m_pipelines{};
  ComPtr<ID3D12CommandSignature> m_dispatch;
};

}  // namespace bl::d3d12
