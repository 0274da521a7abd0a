// pipeline.cpp — root signature, PSOs and command signature (see pipeline.h).
#include "pipeline.h"

#include "core/passes/hlsl_sources.h"

namespace bl::d3d12 {

Result<ComPtr<ID3D12RootSignature>> createRootSignature(const Device& device,
                                                        const std::string& name,
                                                        const D3D12_ROOT_SIGNATURE_DESC1& desc) {
  D3D12_VERSIONED_ROOT_SIGNATURE_DESC versioned{};
  versioned.Version = D3D_ROOT_SIGNATURE_VERSION_1_1;
  versioned.Desc_1_1 = desc;
  ComPtr<ID3DBlob> blob, errors;
  HRESULT hr = D3D12SerializeVersionedRootSignature(&versioned, &blob, &errors);
  if (FAILED(hr)) {
    std::string why = errors ? std::string(static_cast<const char*>(errors->GetBufferPointer()),
                                           errors->GetBufferSize())
                             : hresultText(hr);
    while (!why.empty() && (why.back() == '\n' || why.back() == '\0')) why.pop_back();
    return Error{"D3D12: cannot serialize the " + name + ": " + why};
  }
  ComPtr<ID3D12RootSignature> root;
  BL_D3D_TRY(device.handle()->CreateRootSignature(0, blob->GetBufferPointer(),
                                                  blob->GetBufferSize(), IID_PPV_ARGS(&root)));
  setName(root.Get(), name);
  return root;
}

Result<ComPtr<ID3D12RootSignature>> createRootSignature(const Device& device,
                                                        const std::string& name,
                                                        const RootLayout& layout) {
  // root_layout.h's parameters, one to one. Descriptors are written once per build (or render)
  // before the command list runs (static descriptors); SRV data is written by earlier passes
  // only (DATA_STATIC_WHILE_SET_AT_EXECUTE), UAV data by the pass itself (DATA_VOLATILE).
  std::vector<D3D12_DESCRIPTOR_RANGE1> ranges(layout.parameters.size());  // one per table
  std::vector<D3D12_ROOT_PARAMETER1> params(layout.parameters.size());
  for (size_t i = 0; i < layout.parameters.size(); ++i) {
    const RootParameter& rp = layout.parameters[i];
    D3D12_ROOT_PARAMETER1& out = params[i];
    out.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    if (rp.kind == RootParameterKind::Constants) {
      out.ParameterType = D3D12_ROOT_PARAMETER_TYPE_32BIT_CONSTANTS;
      out.Constants = {rp.baseRegister, rp.space, rp.constantCount};
      continue;
    }
    D3D12_DESCRIPTOR_RANGE1& r = ranges[i];
    r.RangeType = rp.kind == RootParameterKind::SrvTable ? D3D12_DESCRIPTOR_RANGE_TYPE_SRV
                                                         : D3D12_DESCRIPTOR_RANGE_TYPE_UAV;
    r.NumDescriptors = UINT(rp.entries.size());
    r.BaseShaderRegister = rp.baseRegister;
    r.RegisterSpace = rp.space;
    r.Flags = rp.kind == RootParameterKind::SrvTable
                  ? D3D12_DESCRIPTOR_RANGE_FLAG_DATA_STATIC_WHILE_SET_AT_EXECUTE
                  : D3D12_DESCRIPTOR_RANGE_FLAG_DATA_VOLATILE;
    r.OffsetInDescriptorsFromTableStart = 0;
    out.ParameterType = D3D12_ROOT_PARAMETER_TYPE_DESCRIPTOR_TABLE;
    out.DescriptorTable = {1, &r};
  }
  // Trilinear, clamped (as the Vulkan sampler): the shader keeps coordinates inside a brick.
  std::vector<D3D12_STATIC_SAMPLER_DESC> samplers;
  for (uint32_t reg : layout.staticSamplers) {
    D3D12_STATIC_SAMPLER_DESC s{};
    s.Filter = D3D12_FILTER_MIN_MAG_LINEAR_MIP_POINT;
    s.AddressU = s.AddressV = s.AddressW = D3D12_TEXTURE_ADDRESS_MODE_CLAMP;
    s.MaxLOD = 0.0f;
    s.MaxAnisotropy = 1;
    s.ComparisonFunc = D3D12_COMPARISON_FUNC_NEVER;
    s.ShaderRegister = reg;
    s.RegisterSpace = 0;
    s.ShaderVisibility = D3D12_SHADER_VISIBILITY_ALL;
    samplers.push_back(s);
  }
  D3D12_ROOT_SIGNATURE_DESC1 rs{};
  rs.NumParameters = UINT(params.size());
  rs.pParameters = params.data();
  rs.NumStaticSamplers = UINT(samplers.size());
  rs.pStaticSamplers = samplers.empty() ? nullptr : samplers.data();
  rs.Flags = D3D12_ROOT_SIGNATURE_FLAG_NONE;
  return createRootSignature(device, name, rs);
}

Result<ComPtr<ID3D12PipelineState>> createComputePipeline(const Device& device,
                                                          const std::string& name,
                                                          ID3D12RootSignature* root,
                                                          const std::vector<uint8_t>& dxil) {
  D3D12_COMPUTE_PIPELINE_STATE_DESC pd{};
  pd.pRootSignature = root;
  pd.CS = {dxil.data(), dxil.size()};
  ComPtr<ID3D12PipelineState> pso;
  HRESULT hr = device.handle()->CreateComputePipelineState(&pd, IID_PPV_ARGS(&pso));
  if (FAILED(hr))
    return Error{"D3D12: CreateComputePipelineState(" + name + ") failed: " + hresultText(hr)};
  setName(pso.Get(), name);
  return pso;
}

Result<std::unique_ptr<PassPipelines>> PassPipelines::create(const Device& device, const Dxc& dxc) {
  std::unique_ptr<PassPipelines> p(new PassPipelines());
  p->m_layout = constructionRootLayout();
  const RootLayout& layout = p->m_layout;

  auto root = createRootSignature(device, "pass root signature", layout);
  if (!root) return root.failure();
  p->m_root = *root;

  for (uint32_t i = 0; i < passes::kShaderCount; ++i) {
    const char* name = passes::shaderVariantName(passes::ShaderId(i));
    const passes::HlslSource* src = passes::findHlsl(name);
    if (!src) return Error{std::string("internal: no embedded HLSL for shader ") + name};
    auto dxil = dxc.compile(name, src->text, L"cs_6_5");
    if (!dxil) return dxil.failure();
    auto pso = createComputePipeline(device, name, p->m_root.Get(), *dxil);
    if (!pso) return pso.failure();
    p->m_pipelines[i] = *pso;
  }

  const CommandSignatureLayout cs = dispatchCommandSignature();
  static_assert(sizeof(D3D12_DISPATCH_ARGUMENTS) == 12, "DispatchArgs.groups.xyz");
  BL_CHECK(cs.dispatchArgumentsOffset == 0 &&
           cs.dispatchArgumentsBytes == sizeof(D3D12_DISPATCH_ARGUMENTS));
  D3D12_INDIRECT_ARGUMENT_DESC arg{};
  arg.Type = D3D12_INDIRECT_ARGUMENT_TYPE_DISPATCH;
  D3D12_COMMAND_SIGNATURE_DESC sd{};
  sd.ByteStride = cs.byteStride;
  sd.NumArgumentDescs = 1;
  sd.pArgumentDescs = &arg;
  BL_D3D_TRY(device.handle()->CreateCommandSignature(
      &sd, cs.needsRootSignature ? p->m_root.Get() : nullptr, IID_PPV_ARGS(&p->m_dispatch)));
  setName(p->m_dispatch.Get(), "dispatch command signature");
  return p;
}

}  // namespace bl::d3d12
