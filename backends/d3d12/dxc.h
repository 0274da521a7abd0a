// dxc.h — HLSL -> DXIL at run time through dxcompiler.dll (the DirectX Shader Compiler).
//
// Why at run time: the HLSL is generated on the build machine from the same SPIR-V as the
// Vulkan passes (spirv-cross, shaders/CMakeLists.txt) and embedded (bl_hlsl); the Linux build
// machine has no dxc, and the MinGW cross build should not need one. So bricklayer.exe loads
// dxcompiler.dll (LoadLibrary; dxil.dll beside it signs the DXIL) and calls DxcCreateInstance.
// Where it comes from: the Windows SDK (bin\<version>\x64), the Vulkan SDK (Bin), or a
// DirectXShaderCompiler release; put both DLLs beside bricklayer.exe or on PATH
// (docs/WINDOWS.md). Without it, `--backend d3d12` fails with one line saying so.
//
// Where the build found DXC (an MSVC build with the Vulkan SDK: shaders/CMakeLists.txt), every
// embedded HLSL was also compiled to DXIL at build time (passes::HlslSource::dxil); compile()
// returns that DXIL, and load() succeeds without the DLL. Untested: no build of this project
// has had DXC so far.
//
// No dxcapi.h is in Debian's directx-headers-dev, so the few interfaces used here
// (IDxcCompiler3::Compile, IDxcOperationResult, IDxcBlob, IDxcBlobEncoding) are declared in
// dxc.cpp with the IIDs and vtable order of the Windows SDK's dxcapi.h.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace bl::d3d12 {

class Dxc {
 public:
  // Loads dxcompiler.dll (not needed when the build embedded DXIL for every shader); the error
  // names the DLL and where to get it.
  static Result<std::unique_ptr<Dxc>> load();
  ~Dxc();
  Dxc(const Dxc&) = delete;
  Dxc& operator=(const Dxc&) = delete;

  // Compiles `hlsl` (entry `main`) for `target` ("cs_6_5") with the flags every bricklayer
  // shader needs (see dxc.cpp: IEEE-strict float math, denormals preserved, HLSL 2018, -O3),
  // or returns the build's DXIL of the embedded shader `name` when `hlsl` is its text and the
  // target cs_6_5. `name` labels errors.
  Result<std::vector<uint8_t>> compile(const std::string& name, std::string_view hlsl,
                                       const wchar_t* target) const;

 private:
  Dxc() = default;
  struct Impl;
  Impl* m_impl = nullptr;
};

}  // namespace bl::d3d12
