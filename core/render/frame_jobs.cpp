#include "frame_jobs.h"

#include <string>

namespace bl::render {

namespace {
// What `slot` of a render pass reads or writes.
Result<FrameBinding> bindingOf(uint32_t slot, const passes::ConstructionPlan& plan) {
  FrameBinding b;
  b.slot = slot;
  switch (slot) {
    case BL_SLOT_TLAS:
      b.resource = FrameResource::Tlas;
      return b;
    case BL_SLOT_ATLAS_TEXTURE:
      b.build = plan.atlas;
      return b;
    case BL_SLOT_SRC_BRICKS:
      b.build = plan.leafBricks;
      return b;
    case BL_SLOT_SRC_COLORS:
      b.build = plan.colors;
      return b;
    case BL_SLOT_COARSE_BRICKS:
      // A build without LOD binds its leaves here: the trace then never reads the slot (every
      // brick index is a leaf's).
      b.build = plan.coarseBricks.valid() ? plan.coarseBricks : plan.leafBricks;
      return b;
    case BL_SLOT_SRC_CELLS:
    case BL_SLOT_CELLS:
      b.resource = FrameResource::CellTable;
      return b;
    case BL_SLOT_PICTURE:
      b.resource = FrameResource::Picture;
      return b;
    case BL_SLOT_PIXELS:
      b.resource = FrameResource::Pixels;
      return b;
    default:
      break;
  }
  return Error{"internal: render slot " + std::to_string(slot) + " has no resource"};
}

// A pass of `shader` with every slot of its family bound.
Result<FrameJob> passJob(FrameJobKind kind, FramePhase phase, const TraceShader& shader,
                         const passes::ConstructionPlan& plan) {
  FrameJob j;
  j.kind = kind;
  j.phase = phase;
  j.label = shader.shader;
  j.shader = shader;
  for (const passes::SlotInfo& s : passes::familySlots(shader.family)) {
    auto b = bindingOf(s.binding, plan);
    if (!b) return b.failure();
    if (b->resource == FrameResource::Build && !b->build.valid())
      return Error{std::string("internal: the build has no resource for ") + shader.shader +
                   "'s slot " + s.role};
    j.bindings.push_back(*b);
  }
  return j;
}
}  // namespace

const FrameBinding* FrameJob::binding(uint32_t slot) const {
  for (const FrameBinding& b : bindings)
    if (b.slot == slot) return &b;
  return nullptr;
}

bool FrameJob::binds(FrameResource r) const {
  for (const FrameBinding& b : bindings)
    if (b.resource == r) return true;
  return false;
}

bool RenderFrame::hasJob(FrameJobKind k) const {
  for (const FrameJob& j : jobs)
    if (j.kind == k) return true;
  return false;
}

bool RenderFrame::uses(FrameResource r) const {
  if (r == FrameResource::Tlas && hasJob(FrameJobKind::BuildAccel)) return true;
  if (r == FrameResource::CellTable && hasJob(FrameJobKind::UploadCellHead)) return true;
  for (const FrameJob& j : jobs)
    if (j.binds(r)) return true;
  return false;
}

Result<RenderFrame> planFrame(const RenderStep& step, TracePath path,
                              const passes::ConstructionPlan& plan) {
  if (path == TracePath::Auto) return Error{"internal: a frame needs a chosen trace path"};
  RenderFrame f;
  f.path = path;
  f.width = step.trace.constants.width;
  f.height = step.trace.constants.height;
  f.accel = step.accel;
  f.accel.aabbs = plan.aabbs;
  f.cells = step.cells;

  if (path == TracePath::Compute) {
    if (Status fits = computeTraceFits(step.cells); !fits) return fits.failure();
    FrameJob upload;
    upload.kind = FrameJobKind::UploadCellHead;
    upload.phase = FramePhase::Structure;
    upload.label = step.cells.label + " head";
    f.jobs.push_back(std::move(upload));
    auto cells = passJob(FrameJobKind::Dispatch, FramePhase::Structure, cellShader(), plan);
    if (!cells) return cells.failure();
    cells->label = step.cells.label;
    cells->setConstants(step.cells.grid);
    cells->groups = step.cells.groups;
    f.jobs.push_back(std::move(*cells));
  } else {
    if (!plan.aabbs.valid()) return Error{"internal: the build has no AABBs to trace"};
    FrameJob accel;
    accel.kind = FrameJobKind::BuildAccel;
    accel.phase = FramePhase::Structure;
    accel.label = step.accel.label;
    f.jobs.push_back(std::move(accel));
  }

  const FrameJobKind traceKind =
      path == TracePath::Pipeline ? FrameJobKind::TraceRays : FrameJobKind::Dispatch;
  auto trace = passJob(traceKind, FramePhase::Trace, traceShader(path), plan);
  if (!trace) return trace.failure();
  trace->setConstants(step.trace.constants);
  trace->groups = step.trace.groups;
  f.jobs.push_back(std::move(*trace));

  FrameJob read;
  read.kind = FrameJobKind::ReadImage;
  read.phase = FramePhase::Read;
  read.label = "read image";
  f.jobs.push_back(std::move(read));
  return f;
}

}  // namespace bl::render
