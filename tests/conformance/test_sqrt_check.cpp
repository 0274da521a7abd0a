// test_sqrt_check.cpp — the GLSL blSqrt (the build's BL_SQRT_MODE correction) on the Vulkan
// device with the device sqrt's guess perturbed by -2..+2 ulps (shaders/sqrt_check.comp.glsl),
// against std::sqrt, bit for bit. lavapipe's sqrt is correctly rounded, so this is the test in
// CI that runs the correction's steps as compiled by glslang and a driver (NVIDIA's sqrt is
// 1 ulp off on 14% of inputs). Inputs: every float in [1, 4) (the fast path is the same up to
// powers of 4), both ends of its range, subnormals, binade edges, random floats.
#include <bit>
#include <cmath>
#include <cstring>
#include <random>

#include "backends/vulkan/buffer.h"
#include "backends/vulkan/commands.h"
#include "backends/vulkan/device.h"
#include "backends/vulkan/pipeline.h"
#include "conformance.h"

namespace bl::conformance {
namespace {

std::vector<uint32_t> inputs() {
  std::vector<uint32_t> v;
  for (uint32_t b = std::bit_cast<uint32_t>(1.0f); b < std::bit_cast<uint32_t>(4.0f); ++b)
    v.push_back(b);
  for (uint32_t b = 0; b < 1u << 16; ++b) v.push_back(b);  // 0 and the smallest subnormals
  for (int e = -149; e <= 127; ++e) {  // around every power of two, and of 2^-79 and 2^127
    uint32_t p = std::bit_cast<uint32_t>(std::ldexp(1.0f, e));
    for (int d = -64; d <= 64; ++d) v.push_back(uint32_t(int64_t(p) + d));
  }
  std::mt19937 rng(7);
  for (int i = 0; i < 1 << 20; ++i) v.push_back(rng() & 0x7fffffffu);  // positive, any exponent
  for (uint32_t b : {0x7f7fffffu, 0x7f800000u, 0x7fc00000u, 0x80000000u, 0xbf800000u})
    v.push_back(b);
  return v;
}

TEST(SqrtCheck, DeviceSqrtWithPerturbedGuessesIsCorrectlyRounded) {
  ValidationScope validation;
  GpuBackend* b = backend();
  ASSERT_NE(b, nullptr);
  const vk::Device& device = vulkan().device();
  auto pipelines = vk::PassPipelines::create(device);
  ASSERT_TRUE(pipelines.ok()) << pipelines.error();
  auto pipeline = vk::createComputePipeline(device, "sqrt_check", (*pipelines)->layout());
  ASSERT_TRUE(pipeline.ok()) << pipeline.error();

  const std::vector<uint32_t> in = inputs();
  const uint64_t bytes = in.size() * sizeof(uint32_t);
  auto src = vk::Buffer::create(device, "sqrt_check in", bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryKind::Upload);
  auto dst = vk::Buffer::create(device, "sqrt_check out", bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                vk::MemoryKind::Readback);
  ASSERT_TRUE(src.ok() && dst.ok());
  std::memcpy(src->mapped(), in.data(), bytes);

  VkDevice dev = device.handle();
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
  VkDescriptorPoolCreateInfo poolInfo{
      VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO, nullptr, 0, 1, 1, &size};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool), VK_SUCCESS);
  VkDescriptorSetLayout setLayout = (*pipelines)->setLayout();
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO, nullptr, pool,
                                    1, &setLayout};
  VkDescriptorSet set = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateDescriptorSets(dev, &alloc, &set), VK_SUCCESS);
  VkDescriptorBufferInfo infos[2] = {{src->handle(), 0, VK_WHOLE_SIZE},
                                     {dst->handle(), 0, VK_WHOLE_SIZE}};
  VkWriteDescriptorSet writes[2] = {};
  const uint32_t bindings[2] = {BL_SLOT_SRC_LISTS, BL_SLOT_LISTS};
  for (int i = 0; i < 2; ++i)
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, set,       bindings[i], 0, 1,
                 VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,      nullptr, &infos[i], nullptr};
  vkUpdateDescriptorSets(dev, 2, writes, 0, nullptr);

  auto commands = vk::CommandContext::create(device);
  ASSERT_TRUE(commands.ok()) << commands.error();
  auto cmd = (*commands)->begin();
  ASSERT_TRUE(cmd.ok()) << cmd.error();
  const uint32_t groups = 1024;
  glsl::SqrtCheckConstants constants{};
  constants.count = uint32_t(in.size());
  constants.stride = groups * BL_WG_LINEAR;
  glsl::PassConstants pc{};  // the block the pipeline layout declares, zero-padded
  std::memcpy(&pc, &constants, sizeof constants);
  vkCmdBindPipeline(*cmd, VK_PIPELINE_BIND_POINT_COMPUTE, *pipeline);
  vkCmdBindDescriptorSets(*cmd, VK_PIPELINE_BIND_POINT_COMPUTE, (*pipelines)->layout(), 0, 1, &set,
                          0, nullptr);
  vkCmdPushConstants(*cmd, (*pipelines)->layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof pc, &pc);
  vkCmdDispatch(*cmd, groups, 1, 1);  // the shader strides over every value
  vk::memoryBarrier(*cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                    VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
  Status done = (*commands)->submitAndWait();
  ASSERT_TRUE(done.ok()) << done.error();

  const auto* out = static_cast<const uint32_t*>(dst->mapped());
  uint64_t wrong = 0;
  std::string first;
  for (size_t i = 0; i < in.size(); ++i) {
    float x = std::bit_cast<float>(in[i]);
    float want = std::sqrt(x), got = std::bit_cast<float>(out[i]);
    bool same = std::isnan(want) ? std::isnan(got) : std::bit_cast<uint32_t>(want) == out[i];
    if (!same && wrong++ == 0)
      first = "sqrt of bits " + std::to_string(in[i]) + ": got bits " + std::to_string(out[i]) +
              ", want " + std::to_string(std::bit_cast<uint32_t>(want));
  }
#if BL_TEST_SQRT_MODE == 0
  // The driver's sqrt, uncorrected: the perturbation must show (or this check proves nothing).
  EXPECT_GT(wrong, in.size() / 2) << "BL_SQRT_MODE=0 build: the perturbed guesses should be wrong";
#else
  EXPECT_EQ(wrong, 0u) << "of " << in.size() << " values; first: " << first;
#endif
  vkDestroyDescriptorPool(dev, pool, nullptr);
  vkDestroyPipeline(dev, *pipeline, nullptr);
}

}  // namespace
}  // namespace bl::conformance
