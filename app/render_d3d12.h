// render_d3d12.h — `render --backend d3d12`: the render step on the D3D12 backend's last build
// (backends/d3d12/render.h: DXR 1.1 AABB BLAS + TLAS, inline RayQuery trace pass), PNG out,
// the same summary / --json fields as the Vulkan path. Windows builds only (BL_HAVE_D3D12).
#pragma once
#ifdef BL_HAVE_D3D12
#include <string>

#include "backends/d3d12/d3d12_backend.h"
#include "core/atlas.h"
#include "core/render/render_image.h"

namespace bl::app {

// Returns the exit code (0, or 2 with one line on stderr).
int renderOnD3d12(d3d12::D3d12Backend& backend, const BrickAtlas& atlas,
                  const render::RenderOptions& ro, const std::string& input, const std::string& out,
                  bool json, double buildMs);

}  // namespace bl::app
#endif
