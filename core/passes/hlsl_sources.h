// hlsl_sources.h — the HLSL of every construction pass variant and of the render step's
// trace_rayquery (compute, inline ray queries), generated at build time from
// the SPIR-V by spirv-cross (shaders/CMakeLists.txt: SM 6.5, fix_hlsl.cmake, register check) and
// embedded by shaders/embed_hlsl.cmake (library bl_hlsl). The D3D12 backend compiles it to
// DXIL at run time with dxcompiler.dll (backends/d3d12/dxc.h), unless the build embedded the
// DXIL too; core itself does not link it.
#pragma once
#include <span>
#include <string_view>

namespace bl::passes {

struct HlslSource {
  const char* name;       // the variant name, as shaderVariantName(): "count_children", ...,
                          // or "trace_rayquery" (render::traceShader)
  std::string_view text;  // entry point `main`, cs_6_5
  // `text` compiled to DXIL at build time (cs_6_5, the flags of backends/d3d12/dxc.cpp) where
  // the D3D12 build found DXC (shaders/CMakeLists.txt); else empty, and the backend compiles
  // `text` at run time.
  std::span<const unsigned char> dxil;
};

std::span<const HlslSource> embeddedHlsl();

inline const HlslSource* findHlsl(std::string_view name) {
  for (const HlslSource& s : embeddedHlsl())
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace bl::passes
