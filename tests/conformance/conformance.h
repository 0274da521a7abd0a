// conformance.h — shared helpers of the GPU conformance tests: one Vulkan backend for the whole
// run (validation layer on), and the GPU-vs-CPU comparison of one scene.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/vulkan/vulkan_backend.h"
#include "core/gpu/gpu_backend.h"
#include "core/reference/reference.h"

namespace bl::conformance {

// The backend every test uses (created on first use with validation on). A missing device or
// layer fails the calling test: CI always has lavapipe.
GpuBackend* backend();
// Its Vulkan replayer (device, the last build's Vulkan resources).
vk::VulkanReplayer& vulkan();

// Builds `scene` on the CPU reference and on the GPU and expects byte-identical atlases, the
// same per-level brick and list counts, the same edits-per-brick statistics, and GPU AABBs equal
// to shaders/lib/aabb.h evaluated in C++. Returns the leaf brick count.
size_t expectSameBuild(const Scene& scene, const BuildOptions& options, const std::string& what);

// Every scenes/*.json (the file name and the scene); a file that does not load fails the test.
struct BundledScene {
  std::string name;
  Scene scene;
};
std::vector<BundledScene> bundledSceneFiles();

// Validation errors so far must not grow during a test: call at the start, check at the end.
class ValidationScope {
 public:
  ValidationScope() : m_start(vk::validationErrorCount()) {}
  ~ValidationScope() {
    EXPECT_EQ(vk::validationErrorCount(), m_start) << "the validation layer reported errors";
  }

 private:
  uint32_t m_start;
};

Edit makeEdit(Shape shape, std::array<double, 4> params, dvec3 position, Op op = Op::Union,
              double blend = 0, double scale = 1, dquat rotation = {0, 0, 0, 1});

}  // namespace bl::conformance
