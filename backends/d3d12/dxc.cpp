// dxc.cpp — the build's DXIL, else dxcompiler.dll at run time (see dxc.h).
#include "dxc.h"

#include <string_view>

#include "core/passes/hlsl_sources.h"
#include "d3d_common.h"

namespace bl::d3d12 {

namespace {

// ---- The part of dxcapi.h that is used (same IIDs and vtable order as the Windows SDK) ----
constexpr GUID kClsidDxcCompiler = {
    0x73e22d93, 0xe6ce, 0x47f3, {0xb5, 0xbf, 0xf0, 0x66, 0x4f, 0x39, 0xc1, 0xb0}};
constexpr GUID kIidDxcCompiler3 = {
    0x228b4687, 0x5a6a, 0x4730, {0x90, 0x0c, 0x97, 0x02, 0xb2, 0x20, 0x3f, 0x54}};
constexpr GUID kIidDxcOperationResult = {
    0xcedb484a, 0xd4e9, 0x445a, {0xb9, 0x91, 0xca, 0x21, 0xca, 0x15, 0x7d, 0xc2}};
constexpr UINT kDxcCpUtf8 = 65001;

struct DxcBuffer {
  LPCVOID Ptr;
  SIZE_T Size;
  UINT Encoding;
};

struct IDxcBlob : public IUnknown {
  virtual LPVOID STDMETHODCALLTYPE GetBufferPointer() = 0;
  virtual SIZE_T STDMETHODCALLTYPE GetBufferSize() = 0;
};
struct IDxcBlobEncoding : public IDxcBlob {
  virtual HRESULT STDMETHODCALLTYPE GetEncoding(BOOL* known, UINT32* codePage) = 0;
};
struct IDxcOperationResult : public IUnknown {
  virtual HRESULT STDMETHODCALLTYPE GetStatus(HRESULT* status) = 0;
  virtual HRESULT STDMETHODCALLTYPE GetResult(IDxcBlob** result) = 0;
  virtual HRESULT STDMETHODCALLTYPE GetErrorBuffer(IDxcBlobEncoding** errors) = 0;
};
struct IDxcIncludeHandler;  // never used: the generated HLSL has no #include
struct IDxcCompiler3 : public IUnknown {
  virtual HRESULT STDMETHODCALLTYPE Compile(const DxcBuffer* source, LPCWSTR* arguments,
                                            UINT32 argCount, IDxcIncludeHandler* includeHandler,
                                            REFIID riid, LPVOID* result) = 0;
  virtual HRESULT STDMETHODCALLTYPE Disassemble(const DxcBuffer* object, REFIID riid,
                                                LPVOID* result) = 0;
};
using DxcCreateInstanceProc = HRESULT(WINAPI*)(REFCLSID clsid, REFIID iid, LPVOID* out);

std::string firstLine(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s.size() > 600 ? s.substr(0, 600) + "..." : s;
}

const char* const kNoDll =
    "cannot load dxcompiler.dll (the DirectX Shader Compiler: from the Windows SDK, the "
    "Vulkan SDK or a DirectXShaderCompiler release; put dxcompiler.dll and dxil.dll "
    "beside bricklayer.exe or on PATH)";

// Whether the build embedded DXIL for every shader (shaders/CMakeLists.txt, where it found DXC).
bool allEmbedded() {
  for (const passes::HlslSource& s : passes::embeddedHlsl())
    if (s.dxil.empty()) return false;
  return !passes::embeddedHlsl().empty();
}

}  // namespace

struct Dxc::Impl {
  HMODULE module = nullptr;
  ComPtr<IDxcCompiler3> compiler;
};

Dxc::~Dxc() {
  if (!m_impl) return;
  m_impl->compiler.Reset();
  if (m_impl->module) FreeLibrary(m_impl->module);
  delete m_impl;
}

Result<std::unique_ptr<Dxc>> Dxc::load() {
  std::unique_ptr<Dxc> dxc(new Dxc());
  dxc->m_impl = new Impl();
  dxc->m_impl->module = LoadLibraryW(L"dxcompiler.dll");
  if (!dxc->m_impl->module) {
    // A build that compiled every shader at build time needs no DLL.
    if (allEmbedded()) return dxc;
    return Error{kNoDll};
  }
  auto create = reinterpret_cast<DxcCreateInstanceProc>(
      reinterpret_cast<void*>(GetProcAddress(dxc->m_impl->module, "DxcCreateInstance")));
  if (!create) return Error{"dxcompiler.dll has no DxcCreateInstance export"};
  BL_D3D_TRY(create(kClsidDxcCompiler, kIidDxcCompiler3,
                    reinterpret_cast<void**>(dxc->m_impl->compiler.GetAddressOf())));
  return dxc;
}

Result<std::vector<uint8_t>> Dxc::compile(const std::string& name, std::string_view hlsl,
                                          const wchar_t* target) const {
  // The build's DXIL of this very text, where it has one (compiled for cs_6_5 with the flags
  // below: shaders/CMakeLists.txt).
  if (const passes::HlslSource* src = passes::findHlsl(name);
      src && !src->dxil.empty() && src->text == hlsl && std::wstring_view(target) == L"cs_6_5")
    return std::vector<uint8_t>(src->dxil.begin(), src->dxil.end());
  if (!m_impl->compiler) return Error{"dxc: " + name + ": " + kNoDll};
  // -Gis: IEEE strictness — no reassociation or a*b+c contraction, which would break the
  //       bit-for-bit match with the CPU reference (spirv-cross keeps GLSL's `precise` too).
  // -denorm preserve: float denormals are kept (IEEE, as on the CPU), not flushed to zero.
  // -HV 2018: the language version spirv-cross writes for.
  // -O3: DXC's default optimisation level, spelled out.
  LPCWSTR args[] = {L"-E",   L"main", L"-T",      target,      L"-HV",
                    L"2018", L"-Gis", L"-denorm", L"preserve", L"-O3"};
  DxcBuffer source{hlsl.data(), hlsl.size(), kDxcCpUtf8};
  ComPtr<IDxcOperationResult> result;
  HRESULT hr = m_impl->compiler->Compile(&source, args, UINT32(std::size(args)), nullptr,
                                         kIidDxcOperationResult,
                                         reinterpret_cast<void**>(result.GetAddressOf()));
  if (FAILED(hr)) return Error{"dxc: " + name + ": Compile failed: " + hresultText(hr)};
  HRESULT status = S_OK;
  BL_D3D_TRY(result->GetStatus(&status));
  if (FAILED(status)) {
    std::string message = hresultText(status);
    ComPtr<IDxcBlobEncoding> errors;
    if (SUCCEEDED(result->GetErrorBuffer(errors.GetAddressOf())) && errors &&
        errors->GetBufferSize())
      message = std::string(static_cast<const char*>(errors->GetBufferPointer()),
                            errors->GetBufferSize());
    return Error{"dxc: " + name + ".hlsl: " + firstLine(message)};
  }
  ComPtr<IDxcBlob> object;
  BL_D3D_TRY(result->GetResult(object.GetAddressOf()));
  if (!object || object->GetBufferSize() == 0) return Error{"dxc: " + name + ": no DXIL produced"};
  const auto* bytes = static_cast<const uint8_t*>(object->GetBufferPointer());
  return std::vector<uint8_t>(bytes, bytes + object->GetBufferSize());
}

}  // namespace bl::d3d12
