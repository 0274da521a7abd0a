// The CPU reference's pass table (core/reference/pass_table.cpp): every shader variant has a
// reference function, named after its pass (shaders/<name>.comp.glsl -> <name> in camelCase).
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "core/passes/pass_list.h"
#include "core/reference/replay.h"

namespace bl {
namespace {

using passes::ShaderId;

std::string camelCase(const std::string& snake) {
  std::string out;
  bool upper = false;
  for (char ch : snake) {
    if (ch == '_') {
      upper = true;
      continue;
    }
    out += upper ? char(std::toupper(static_cast<unsigned char>(ch))) : ch;
    upper = false;
  }
  return out;
}

// The pass a variant belongs to, by its shader file (passName groups scan_blocks and scan_add
// as "scan"; the variant name starts with the file's name).
std::string shaderFile(ShaderId id) {
  const std::string variant = passes::shaderVariantName(id);
  for (const char* file : {"count_children", "scan_blocks", "scan_add", "check_budget",
                           "write_args", "build_children", "cull_edits_count", "cull_edits_write",
                           "evaluate_bricks", "write_aabbs", "mesh_count", "mesh_emit",
                           "load_atlas"})
    if (variant.rfind(file, 0) == 0) return file;
  return variant;
}

TEST(PassTable, EveryShaderHasItsReferenceFunction) {
  for (uint32_t i = 0; i < passes::kShaderCount; ++i) {
    const ShaderId id = ShaderId(i);
    const reference::PassEntry& e = reference::passEntry(id);
    EXPECT_NE(e.run, nullptr) << passes::shaderVariantName(id);
    ASSERT_NE(e.function, nullptr) << passes::shaderVariantName(id);
    EXPECT_EQ(std::string(e.function), camelCase(shaderFile(id))) << passes::shaderVariantName(id);
  }
}

}  // namespace
}  // namespace bl
