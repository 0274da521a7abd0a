// mesh_count + mesh_emit — CPU reference (GPU: shaders/mesh_count.comp.glsl,
// mesh_emit.comp.glsl): core/mesh/extract_mesh.cpp's meshCount and meshEmit, one leaf brick at a
// time, on the atlas image and buffers the passes bind.
#include "../mesh/mesh.h"

#include "../passes/atlas_readback.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;

namespace {
// The first n leaf bricks as a BrickAtlas (what meshCount / meshEmit read): samples in brick
// order from the atlas image, coordinates from `bricks` (mesh_emit), colours from `colors`.
BrickAtlas leafAtlas(const PassRun& r, const MeshConstants& c, uint32_t n, const Brick* bricks,
                     const uint32_t* colors) {
  const AtlasTexels t = atlasTexels(r);
  BrickAtlas a;
  a.quantBits = t.texelBytes * 8;
  a.origin = {double(c.originX), double(c.originY), double(c.originZ)};
  a.voxelSize = double(c.voxelSize);
  a.coords.resize(n);
  if (bricks)
    for (uint32_t b = 0; b < n; ++b)
      a.coords[b] = {bricks[b].coord.x, bricks[b].coord.y, bricks[b].coord.z};
  a.samples.resize(size_t(n) * BL_BRICK_SAMPLE_COUNT * t.texelBytes);
  const uint64_t row = uint64_t(t.extent[0]) * t.texelBytes;
  passes::unpackAtlasSlots({.texels = t.texels,
                            .rowPitch = row,
                            .slicePitch = row * t.extent[1],
                            .texelBytes = t.texelBytes},
                           n, t.slots, a.samples.data(), r.threads);
  if (colors) a.colors.assign(colors, colors + size_t(n) * BL_BRICK_SAMPLE_COUNT);
  return a;
}
}  // namespace

void meshCount(const PassRun& r) {
  const auto c = r.constants<MeshConstants>();
  const uint32_t n = r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + c.level.index];
  uint32_t* vertexCounts = r.at<uint32_t>(BL_SLOT_MESH_VERTEX_OFFSETS);
  uint32_t* triangleCounts = r.at<uint32_t>(BL_SLOT_MESH_TRIANGLE_OFFSETS);
  const BrickAtlas atlas = leafAtlas(r, c, std::min(n, r.groups), nullptr, nullptr);
  r.forItems(0, 1, n, [&](uint32_t b) {
    const mesh::MeshCounts counts = mesh::meshCount(atlas, b);
    vertexCounts[b] = counts.vertices;
    triangleCounts[b] = counts.triangles;
  });
}

void meshEmit(const PassRun& r) {
  const auto c = r.constants<MeshConstants>();
  const uint32_t n = r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + c.level.index];
  const uint32_t* firstVertex = r.at<uint32_t>(BL_SLOT_MESH_VERTEX_OFFSETS);
  const uint32_t* firstTriangle = r.at<uint32_t>(BL_SLOT_MESH_TRIANGLE_OFFSETS);
  MeshVertex* vertices = r.at<MeshVertex>(BL_SLOT_MESH_VERTICES);
  uint32_t* triangles = r.at<uint32_t>(BL_SLOT_MESH_TRIANGLES);
  const BrickAtlas atlas = leafAtlas(r, c, std::min(n, r.groups), r.at<Brick>(BL_SLOT_SRC_BRICKS),
                                     c.color ? r.at<uint32_t>(BL_SLOT_COLORS) : nullptr);
  r.forItems(0, 1, n, [&](uint32_t b) {
    mesh::meshEmit(atlas, b, firstVertex[b], vertices + firstVertex[b],
                   triangles + 3 * size_t(firstTriangle[b]));
  });
}

}  // namespace bl::reference
