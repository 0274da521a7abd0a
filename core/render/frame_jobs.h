// frame_jobs.h — one frame of the render step as an ordered job list, for any backend: the
// render step's twin of the construction's pass list (core/passes/pass_list.h). Core decides
// which jobs a trace path runs, in which order, what every slot of every pass is bound to and
// where the frame's timestamps fall; a backend replays the list (backends/vulkan/render.cpp,
// backends/d3d12/render.cpp) and decides only how its API records each job and synchronises
// one job's writes with the next job's reads.
//
//   path      jobs (phase: Structure | Trace | Read)
//   rayquery  BuildAccel | Dispatch trace_rayquery | ReadImage
//   pipeline  BuildAccel | TraceRays trace_pipeline | ReadImage
//   compute   UploadCellHead, Dispatch trace_cells | Dispatch trace_compute | ReadImage
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "../gpu/trace_path.h"
#include "../passes/pass_list.h"
#include "../result.h"
#include "render_step.h"

namespace bl::render {

// What a slot of a render pass is bound to: a resource of the kept build (its construction
// plan's, by id) or one the replayer makes for the frame.
enum class FrameResource : uint8_t {
  Build,      // FrameBinding::build: a buffer of the build, or its atlas image (sampled)
  Tlas,       // the frame's acceleration structure (BuildAccel's TLAS)
  CellTable,  // the frame's cell table, RenderFrame::cells.bytes
  Picture,    // the frame's RGBA8 image, width x height
  Pixels,     // the frame's per-pixel records, glsl::TracePixel[width * height]
};

struct FrameBinding {
  uint32_t slot = 0;  // BL_SLOT_* (core/passes/slots.h)
  FrameResource resource = FrameResource::Build;
  passes::ResourceId build;  // resource == Build
};

enum class FrameJobKind : uint8_t {
  UploadCellHead,  // RenderFrame::cells.head into the cell table's first words, zeros after
  BuildAccel,      // the brick BLAS over the build's AABBs and its TLAS (RenderFrame::accel)
  Dispatch,        // a compute pass: shader, bindings, constants, groups
  TraceRays,       // the ray-tracing pipeline of `shader` over width x height rays
  ReadImage,       // the picture and the pixels to the host, or into the target (the viewer)
};

// The frame's GPU timestamps fall where the phase changes: GpuRenderResult::asBuildMs is the
// Structure phase, traceMs the Trace phase.
enum class FramePhase : uint8_t { Structure, Trace, Read };

struct FrameJob {
  FrameJobKind kind = FrameJobKind::Dispatch;
  FramePhase phase = FramePhase::Trace;
  std::string label;  // debug label (the pass's shader name, or what the job does)
  TraceShader shader{};                // Dispatch, TraceRays: pass, slot family, constants size
  std::vector<FrameBinding> bindings;  // Dispatch, TraceRays: one per slot of shader.family
  // The push constants as uploaded: shader.constantBytes bytes of the pass's bl_render.h struct
  // (TraceConstants, TraceCellGrid), written and read through the struct.
  std::array<uint32_t, 32> constants{};
  std::array<uint32_t, 3> groups{1, 1, 1};  // Dispatch

  template <class C>
  void setConstants(const C& c) {
    static_assert(std::is_trivially_copyable_v<C> && sizeof(C) <= sizeof(constants));
    constants = {};
    std::memcpy(constants.data(), &c, sizeof c);
  }
  template <class C>
  C constantsAs() const {
    static_assert(std::is_trivially_copyable_v<C> && sizeof(C) <= sizeof(constants));
    C c;
    std::memcpy(&c, constants.data(), sizeof c);
    return c;
  }
  // The binding of `slot`, or null; whether any slot is bound to `r`.
  const FrameBinding* binding(uint32_t slot) const;
  bool binds(FrameResource r) const;
};

struct RenderFrame {
  TracePath path = TracePath::RayQuery;  // never Auto
  uint32_t width = 0, height = 0;
  std::vector<FrameJob> jobs;  // in order, one submission
  AccelBuildDesc accel;        // BuildAccel's (its aabbs: the build's)
  CellBuildDesc cells;         // UploadCellHead's and the cell table's size (compute)
  bool hasJob(FrameJobKind k) const;
  // Whether the frame needs its own `r` made: a job binds it, or BuildAccel makes the TLAS, or
  // UploadCellHead writes the cell table (the picture and the pixels: every frame).
  bool uses(FrameResource r) const;
};

// The frame of `step` on `path` (a chosen path, not Auto) over the build whose construction plan
// is `plan`. Errors: Auto, the compute path's refusal (computeTraceFits).
Result<RenderFrame> planFrame(const RenderStep& step, TracePath path,
                              const passes::ConstructionPlan& plan);

}  // namespace bl::render
