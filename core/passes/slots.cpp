// slots.cpp — the slot table (see slots.h).
#include "slots.h"

#include <iterator>

namespace bl::passes {

namespace {
constexpr uint8_t kBothTraces = kTraceRaySlots | kTraceComputeSlots;

constexpr SlotInfo kSlots[] = {
    {BL_SLOT_EDITS, "edits", SlotType::StorageBuffer},
    {BL_SLOT_SRC_LISTS, "src_lists", SlotType::StorageBuffer},
    {BL_SLOT_SAMPLES, "samples", SlotType::StorageBuffer},
    {BL_SLOT_TLAS, "tlas", SlotType::AccelerationStructure, kTraceRaySlots},
    {BL_SLOT_ATLAS_TEXTURE, "atlas_texture", SlotType::SampledImage3D, kBothTraces},
    {BL_SLOT_SRC_BRICKS, "src_bricks", SlotType::StorageBuffer,
     kConstructionSlots | kBothTraces | kTraceCellSlots},
    {BL_SLOT_SRC_COLORS, "src_colors", SlotType::StorageBuffer, kBothTraces},
    {BL_SLOT_SRC_CELLS, "src_cells", SlotType::StorageBuffer, kTraceComputeSlots},
    {BL_SLOT_COARSE_BRICKS, "coarse_bricks", SlotType::StorageBuffer, kTraceComputeSlots},
    {BL_SLOT_COUNTERS, "counters", SlotType::StorageBuffer},
    {BL_SLOT_BRICKS, "bricks", SlotType::StorageBuffer},
    {BL_SLOT_LISTS, "lists", SlotType::StorageBuffer},
    {BL_SLOT_SCAN, "scan", SlotType::StorageBuffer},
    {BL_SLOT_SCAN_SUMS, "scan_sums", SlotType::StorageBuffer},
    {BL_SLOT_DISPATCH, "dispatch", SlotType::StorageBuffer},
    {BL_SLOT_ATLAS, "atlas", SlotType::StorageImage3D},
    {BL_SLOT_AABBS, "aabbs", SlotType::StorageBuffer},
    {BL_SLOT_COLORS, "colors", SlotType::StorageBuffer},
    {BL_SLOT_MESH_VERTEX_OFFSETS, "mesh_vertex_offsets", SlotType::StorageBuffer},
    {BL_SLOT_MESH_TRIANGLE_OFFSETS, "mesh_triangle_offsets", SlotType::StorageBuffer},
    {BL_SLOT_MESH_VERTICES, "mesh_vertices", SlotType::StorageBuffer},
    {BL_SLOT_MESH_TRIANGLES, "mesh_triangles", SlotType::StorageBuffer},
    {BL_SLOT_PICTURE, "picture", SlotType::StorageImage2D, kBothTraces},
    {BL_SLOT_PIXELS, "pixels", SlotType::StorageBuffer, kBothTraces},
    {BL_SLOT_CELLS, "cells", SlotType::StorageBuffer, kTraceCellSlots},
};

constexpr bool inBindingOrder() {
  for (size_t i = 1; i < std::size(kSlots); ++i)
    if (kSlots[i - 1].binding >= kSlots[i].binding) return false;
  return kSlots[std::size(kSlots) - 1].binding < BL_BINDING_LIMIT;
}
static_assert(inBindingOrder(), "slots in strictly increasing binding order, below the limit");

constexpr bool classesMatchTypes() {
  for (const SlotInfo& s : kSlots)
    if (!s.classMatchesType()) return false;
  return true;
}
static_assert(classesMatchTypes(), "storage images are UAVs, the sampled atlas and TLAS SRVs");
}  // namespace

std::span<const SlotInfo> bindingSlots() {
  return kSlots;
}

const SlotInfo* findSlot(uint32_t binding) {
  for (const SlotInfo& s : kSlots)
    if (s.binding == binding) return &s;
  return nullptr;
}

std::vector<SlotInfo> familySlots(SlotFamily family) {
  std::vector<SlotInfo> out;
  for (const SlotInfo& s : kSlots)
    if (s.families & family) out.push_back(s);
  return out;
}

}  // namespace bl::passes
