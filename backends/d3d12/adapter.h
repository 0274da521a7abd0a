// adapter.h — DXGI adapters: the list (`bricklayer devices --backend d3d12` would print it;
// `--device N` indexes it) and the choice: the hardware adapter with the most dedicated video
// memory by default (layout.h: chooseAdapter), adapter N, or WARP (`--device warp`).
#pragma once
#include <vector>

#include "d3d_common.h"
#include "layout.h"

namespace bl::d3d12 {

struct AdapterChoice {
  int index = -1;     // -1: best hardware adapter
  bool warp = false;  // the WARP software adapter (IDXGIFactory4::EnumWarpAdapter)
};

struct Adapter {
  ComPtr<IDXGIAdapter1> adapter;
  AdapterCandidate info;
  int index = -1;  // in enumeration order; -1 for WARP
};

// Every adapter DXGI enumerates, with whether it can create a D3D12 device.
Result<std::vector<AdapterCandidate>> listAdapters(IDXGIFactory4* factory);
// The same with a factory of its own (`bricklayer devices`).
Result<std::vector<AdapterCandidate>> listAdapters();
Result<Adapter> pickAdapter(IDXGIFactory4* factory, const AdapterChoice& choice);

}  // namespace bl::d3d12
