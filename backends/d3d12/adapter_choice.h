// adapter_choice.h — which DXGI adapter the D3D12 backend takes (see layout.h); adapter.cpp
// enumerates them.
#pragma once
#include <cstdint>
#include <span>
#include <string>

#include "core/result.h"

namespace bl::d3d12 {

// What adapter.cpp learns of each DXGI adapter, in enumeration order.
struct AdapterCandidate {
  std::string name;
  uint64_t dedicatedVideoMemory = 0;  // bytes
  bool software = false;              // DXGI_ADAPTER_FLAG_SOFTWARE (WARP, Basic Render Driver)
  bool d3d12 = false;                 // D3D12CreateDevice at feature level 12_0 succeeds
};
// `requested` -1: the hardware D3D12 adapter with the most dedicated video memory (the first
// of equals); N: adapter N, which must support D3D12. `--device warp` never comes here (the
// backend asks DXGI for the WARP adapter directly).
Result<uint32_t> chooseAdapter(std::span<const AdapterCandidate> candidates, int requested);

}  // namespace bl::d3d12
