// The render step's frame as a job list (core/render/frame_jobs.h), the data both backends
// replay: each trace path's jobs in order and phase, the resources each frame makes, every pass
// binding exactly its slot family to the resource core names (the build's by id, the frame's own
// by kind), the constants and groups the step planned, the cell table's head planned before the
// compute path may trace, and a build without LOD binding its leaves where the coarse bricks
// would be.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/render/frame_jobs.h"

using namespace bl;
using namespace bl::render;

namespace {

// A construction plan's ids of the resources the render step reads (no resources behind them:
// planning a frame reads the ids alone).
passes::ConstructionPlan buildPlan(bool lod) {
  passes::ConstructionPlan plan;
  plan.atlasSlots = {2, 2, 2};
  plan.leafBricks = {3};
  plan.atlas = {4};
  plan.aabbs = {5};
  plan.colors = {6};
  if (lod) plan.coarseBricks = {7};
  return plan;
}

RenderStep twoLeafStep(TracePath path) {
  static const std::vector<std::array<uint32_t, 3>> coords{{0, 0, 0}, {5, 1, 2}};
  RenderStepInput in;
  in.width = 24;
  in.height = 16;
  in.camera.eye = {2, 1, 3};
  in.camera.target = {0, 0, 0};
  in.voxelSize = 0.05;
  in.band = 0.1f;
  in.atlasSlots = {2, 2, 2};
  in.atlasExtent = {16, 16, 16};
  in.leafBricks = 2;
  in.leafCoords = coords;
  in.cellTable = path == TracePath::Compute;
  auto step = planRenderStep(in);
  EXPECT_TRUE(step.ok()) << (step.ok() ? "" : step.error());
  return step.ok() ? *step : RenderStep{};
}

std::vector<FrameJobKind> kinds(const RenderFrame& f) {
  std::vector<FrameJobKind> k;
  for (const FrameJob& j : f.jobs) k.push_back(j.kind);
  return k;
}

std::vector<FramePhase> phases(const RenderFrame& f) {
  std::vector<FramePhase> p;
  for (const FrameJob& j : f.jobs) p.push_back(j.phase);
  return p;
}

// Every slot of the job's family bound once, in the family's order, nothing else.
void expectFamilyBound(const FrameJob& job) {
  const std::vector<passes::SlotInfo> family = passes::familySlots(job.shader.family);
  ASSERT_EQ(job.bindings.size(), family.size()) << job.label;
  for (size_t i = 0; i < family.size(); ++i) EXPECT_EQ(job.bindings[i].slot, family[i].binding);
}

FrameResource resourceOf(const FrameJob& job, uint32_t slot) {
  const FrameBinding* b = job.binding(slot);
  EXPECT_NE(b, nullptr) << job.label << " slot " << slot;
  return b ? b->resource : FrameResource::Build;
}

}  // namespace

TEST(FrameJobs, EachPathRunsItsJobsInPhaseOrder) {
  using K = FrameJobKind;
  using P = FramePhase;
  const passes::ConstructionPlan plan = buildPlan(false);
  auto rq = planFrame(twoLeafStep(TracePath::RayQuery), TracePath::RayQuery, plan);
  auto rt = planFrame(twoLeafStep(TracePath::Pipeline), TracePath::Pipeline, plan);
  auto cs = planFrame(twoLeafStep(TracePath::Compute), TracePath::Compute, plan);
  ASSERT_TRUE(rq.ok() && rt.ok() && cs.ok());
  EXPECT_EQ(kinds(*rq), (std::vector<K>{K::BuildAccel, K::Dispatch, K::ReadImage}));
  EXPECT_EQ(kinds(*rt), (std::vector<K>{K::BuildAccel, K::TraceRays, K::ReadImage}));
  EXPECT_EQ(kinds(*cs),
            (std::vector<K>{K::UploadCellHead, K::Dispatch, K::Dispatch, K::ReadImage}));
  EXPECT_EQ(phases(*rq), (std::vector<P>{P::Structure, P::Trace, P::Read}));
  EXPECT_EQ(phases(*rt), (std::vector<P>{P::Structure, P::Trace, P::Read}));
  EXPECT_EQ(phases(*cs), (std::vector<P>{P::Structure, P::Structure, P::Trace, P::Read}));
  EXPECT_EQ(std::string(rq->jobs[1].shader.shader), "trace_rayquery");
  EXPECT_EQ(std::string(rt->jobs[1].shader.shader), "trace_pipeline");
  EXPECT_EQ(std::string(cs->jobs[1].shader.shader), "trace_cells");
  EXPECT_EQ(std::string(cs->jobs[2].shader.shader), "trace_compute");
  for (const RenderFrame* f : {&*rq, &*rt, &*cs}) {
    EXPECT_EQ(f->width, 24u);
    EXPECT_EQ(f->height, 16u);
  }
  EXPECT_EQ(rq->accel.aabbs, plan.aabbs) << "the BLAS is built over the build's AABBs";
  // What each frame makes of its own.
  EXPECT_TRUE(rq->uses(FrameResource::Tlas));
  EXPECT_FALSE(rq->uses(FrameResource::CellTable));
  EXPECT_TRUE(rt->uses(FrameResource::Tlas));
  EXPECT_TRUE(cs->uses(FrameResource::CellTable));
  EXPECT_FALSE(cs->uses(FrameResource::Tlas));
  for (const RenderFrame* f : {&*rq, &*rt, &*cs})
    EXPECT_TRUE(f->uses(FrameResource::Picture) && f->uses(FrameResource::Pixels));
  EXPECT_FALSE(planFrame(twoLeafStep(TracePath::RayQuery), TracePath::Auto, plan).ok());
}

TEST(FrameJobs, PassesBindTheirWholeFamilyToWhatCoreNames) {
  const passes::ConstructionPlan plan = buildPlan(false);
  auto rq = planFrame(twoLeafStep(TracePath::RayQuery), TracePath::RayQuery, plan);
  auto cs = planFrame(twoLeafStep(TracePath::Compute), TracePath::Compute, plan);
  ASSERT_TRUE(rq.ok() && cs.ok());
  const FrameJob& rayTrace = rq->jobs[1];
  const FrameJob& cells = cs->jobs[1];
  const FrameJob& computeTrace = cs->jobs[2];
  for (const FrameJob* j : {&rayTrace, &cells, &computeTrace}) expectFamilyBound(*j);

  EXPECT_EQ(resourceOf(rayTrace, BL_SLOT_TLAS), FrameResource::Tlas);
  EXPECT_EQ(resourceOf(rayTrace, BL_SLOT_PICTURE), FrameResource::Picture);
  EXPECT_EQ(resourceOf(rayTrace, BL_SLOT_PIXELS), FrameResource::Pixels);
  EXPECT_EQ(rayTrace.binding(BL_SLOT_ATLAS_TEXTURE)->build, plan.atlas);
  EXPECT_EQ(rayTrace.binding(BL_SLOT_SRC_BRICKS)->build, plan.leafBricks);
  EXPECT_EQ(rayTrace.binding(BL_SLOT_SRC_COLORS)->build, plan.colors);
  // trace_cells writes the table the compute trace reads.
  EXPECT_EQ(resourceOf(cells, BL_SLOT_CELLS), FrameResource::CellTable);
  EXPECT_EQ(cells.binding(BL_SLOT_SRC_BRICKS)->build, plan.leafBricks);
  EXPECT_EQ(resourceOf(computeTrace, BL_SLOT_SRC_CELLS), FrameResource::CellTable);
  EXPECT_EQ(computeTrace.binding(BL_SLOT_TLAS), nullptr) << "compute traces without a TLAS";
  // Without LOD the coarse slot holds the leaves (never read); with LOD the coarse bricks.
  EXPECT_EQ(computeTrace.binding(BL_SLOT_COARSE_BRICKS)->build, plan.leafBricks);
  const passes::ConstructionPlan lodPlan = buildPlan(true);
  auto lod = planFrame(twoLeafStep(TracePath::Compute), TracePath::Compute, lodPlan);
  ASSERT_TRUE(lod.ok());
  EXPECT_EQ(lod->jobs[2].binding(BL_SLOT_COARSE_BRICKS)->build, lodPlan.coarseBricks);
}

TEST(FrameJobs, PassesCarryTheStepsConstantsAndGroups) {
  const passes::ConstructionPlan plan = buildPlan(false);
  const RenderStep step = twoLeafStep(TracePath::Compute);
  auto cs = planFrame(step, TracePath::Compute, plan);
  ASSERT_TRUE(cs.ok());
  const FrameJob& cells = cs->jobs[1];
  const FrameJob& trace = cs->jobs[2];
  EXPECT_EQ(cells.shader.constantBytes, sizeof(glsl::TraceCellGrid));
  EXPECT_EQ(trace.shader.constantBytes, sizeof(glsl::TraceConstants));
  const glsl::TraceCellGrid grid = cells.constantsAs<glsl::TraceCellGrid>();
  EXPECT_EQ(grid.leafBricks, 2u);
  EXPECT_EQ(grid.blockPages, step.cells.grid.blockPages);
  EXPECT_EQ(grid.dims, step.cells.grid.dims);
  EXPECT_EQ(cells.groups, step.cells.groups);
  const glsl::TraceConstants tc = trace.constantsAs<glsl::TraceConstants>();
  EXPECT_EQ(tc.width, 24u);
  EXPECT_EQ(tc.height, 16u);
  EXPECT_EQ(tc.voxelSize, step.trace.constants.voxelSize);
  EXPECT_EQ(trace.groups, step.trace.groups);
  EXPECT_EQ(cs->cells.bytes, step.cells.bytes);
  ASSERT_NE(cs->cells.head, nullptr);
}

TEST(FrameJobs, ComputeRefusesAStepWithoutItsCellTable) {
  // A step planned for ray tracing has no head: the compute frame is an internal error, never a
  // trace over an empty table; the ray-tracing frames do not need it.
  const passes::ConstructionPlan plan = buildPlan(false);
  const RenderStep rays = twoLeafStep(TracePath::RayQuery);
  EXPECT_EQ(rays.cells.head, nullptr);
  auto cs = planFrame(rays, TracePath::Compute, plan);
  ASSERT_FALSE(cs.ok());
  EXPECT_NE(cs.error().find("cell table"), std::string::npos) << cs.error();
  EXPECT_TRUE(planFrame(rays, TracePath::Pipeline, plan).ok());
  // A build without AABBs cannot be ray traced.
  passes::ConstructionPlan noAabbs = plan;
  noAabbs.aabbs = {};
  EXPECT_FALSE(planFrame(rays, TracePath::RayQuery, noAabbs).ok());
}
