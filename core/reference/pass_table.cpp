// pass_table — the reference function of every shader variant, in ShaderId order: the pass id
// (shaders/<name>.comp.glsl) names the function (<name> in camelCase). Variants of one pass
// share its function, which reads what differs from the pass's shader id.
#include "replay.h"

namespace bl::reference {

using passes::ShaderId;

namespace {
struct Row {
  ShaderId id;
  PassEntry entry;
};
constexpr Row kTable[] = {
    {ShaderId::CountChildren, {"countChildren", countChildren}},
    {ShaderId::ScanBlocks, {"scanBlocks", scanBlocks}},
    {ShaderId::ScanAdd, {"scanAdd", scanAdd}},
    {ShaderId::CheckBudget, {"checkBudget", checkBudget}},
    {ShaderId::WriteArgs, {"writeArgs", writeArgs}},
    {ShaderId::BuildChildren, {"buildChildren", buildChildren}},
    {ShaderId::BuildChildrenNoCull, {"buildChildren", buildChildren}},
    {ShaderId::CullEditsCount, {"cullEditsCount", cullEditsCount}},
    {ShaderId::CullEditsWrite, {"cullEditsWrite", cullEditsWrite}},
    {ShaderId::EvaluateBricks8, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks16, {"evaluateBricks", evaluateBricks}},
    {ShaderId::WriteAabbs, {"writeAabbs", writeAabbs}},
    {ShaderId::CullEditsCountLeaf, {"cullEditsCount", cullEditsCount}},
    {ShaderId::CullEditsWriteLeaf, {"cullEditsWrite", cullEditsWrite}},
    {ShaderId::EvaluateBricks8ColumnShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks16ColumnShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks8HalfShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks16HalfShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks8SampleShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::EvaluateBricks16SampleShared, {"evaluateBricks", evaluateBricks}},
    {ShaderId::CullEditsCountWide, {"cullEditsCount", cullEditsCount}},
    {ShaderId::CullEditsWriteWide, {"cullEditsWrite", cullEditsWrite}},
    {ShaderId::MeshCount8, {"meshCount", meshCount}},
    {ShaderId::MeshCount16, {"meshCount", meshCount}},
    {ShaderId::MeshEmit8, {"meshEmit", meshEmit}},
    {ShaderId::MeshEmit16, {"meshEmit", meshEmit}},
    {ShaderId::LoadAtlas8, {"loadAtlas", loadAtlas}},
    {ShaderId::LoadAtlas16, {"loadAtlas", loadAtlas}},
};
static_assert(std::size(kTable) == passes::kShaderCount, "one row per shader variant");

constexpr bool inShaderOrder() {
  for (uint32_t i = 0; i < passes::kShaderCount; ++i)
    if (uint32_t(kTable[i].id) != i) return false;
  return true;
}
static_assert(inShaderOrder(), "rows in ShaderId order, so that passEntry can index the table");
}  // namespace

const PassEntry& passEntry(ShaderId id) {
  return kTable[uint32_t(id)].entry;
}

}  // namespace bl::reference
