// layout.h — how the D3D12 backend maps core's descriptions onto D3D12 objects, with no D3D12
// header, one topic a file: root_layout.h (the root signatures of the passes and of the render
// step's trace passes, the command signature of ExecuteIndirect), state_plan.h (the resource state
// transitions derived from a pass list), readback_layout.h (the atlas readback buffer),
// adapter_choice.h (which DXGI adapter a run takes) and trace_choice.h (which trace path).
// Compiled into bl_d3d12_layout, which builds on Linux too, so that
// tests/test_d3d12_translation.cpp checks it with the unit tests; backends/d3d12/*.cpp turn these
// descriptions into D3D12 structs one to one.
#pragma once
#include "adapter_choice.h"
#include "readback_layout.h"
#include "root_layout.h"
#include "state_plan.h"
#include "trace_choice.h"
