// spirv_blobs.h — the SPIR-V of every pass variant, compiled at build time from
// shaders/*.comp.glsl and embedded by shaders/embed_spirv.cmake (library bl_shaders; core
// itself does not link it — backends and tests do).
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace bl::passes {

struct SpirvBlob {
  const char* name;  // the variant name: "count_children", "evaluate_bricks_8", ...
  const uint32_t* words;
  size_t wordCount;
};

std::span<const SpirvBlob> embeddedSpirv();

inline const SpirvBlob* findSpirv(std::string_view name) {
  for (const SpirvBlob& b : embeddedSpirv())
    if (name == b.name) return &b;
  return nullptr;
}

}  // namespace bl::passes
