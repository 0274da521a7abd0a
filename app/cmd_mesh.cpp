// cmd_mesh.cpp — `bricklayer mesh SCENE.json|F.brk --out F.ply|F.obj`: the zero level set as a
// triangle mesh (core/mesh/), from an atlas file or from a scene built on a backend.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/atlas_input.h"
#include "app/commands.h"
#include "core/mesh/mesh_file.h"
#include "core/ms_since.h"
#include "core/plural.h"

namespace bl::app {
int cmdMesh(const Args& args) {
  CommandLine cl(
      "mesh", "SCENE.json|F.brk --out F.ply|F.obj [options]",
      "Writes the zero level set of the field as a triangle mesh: marching tetrahedra over the\n"
      "leaf bricks' samples, welded across brick faces (crack-free), per-vertex normals from the\n"
      "field's gradient, triangles wound counter-clockwise seen from outside. PLY is binary\n"
      "little-endian (Blender, MeshLab: File > Import), OBJ is text. A scene is built first\n"
      "(as 'bricklayer build' does) and meshed by the same backend (on a GPU by compute passes,\n"
      "the same vertices and triangles as the CPU's); a .brk file is read and meshed on the CPU.\n"
      "Prints the vertex and triangle counts, the edges used by only one triangle\n"
      "(0: watertight), area and enclosed volume.");
  ExportArgs a;
  exportOptions(cl, a, "F.ply or F.obj",
                ".ply or .obj (required; the format follows the extension)");
  cl.footer(
      "exit status: 0 success, 2 error (bad arguments, unreadable input, unwritable output),\n"
      "3 the machine cannot (its memory, a GPU that stopped)\n");
  if (auto exit = cl.parse(args)) return *exit;
  const bool json = a.json, quiet = a.quiet;
  const auto out = &a.out;
  const auto threads = a.threads;
  if (auto format = mesh::meshFormatOf(*out); !format) return failInput("mesh", format.error());
  const std::string& input = a.input;
  const bool progress = !quiet && !json && isatty(2);
  auto say = [&](const char* what) {
    if (progress) std::fprintf(stderr, "\r%-40s", what), std::fflush(stderr);
  };
  if (!isAtlasPath(input)) say("mesh: building the atlas");
  auto loaded = loadAtlasInput(input, a.choice, a.voxelSize, threads, a.maxMemory, /*mesh=*/true);
  if (!loaded) {
    if (progress) std::fprintf(stderr, "\r%40s\r", "");
    return failCommand("mesh", loaded.failure());
  }
  const BrickAtlas& atlas = loaded->atlas;
  const double loadMs = loaded->loadMs;
  auto t1 = std::chrono::steady_clock::now();
  say("mesh: extracting the level set");
  // From a scene the backend that built it ran the mesh passes; here only the weld is left.
  mesh::Mesh m;
  if (loaded->hasMesh) {
    auto welded = mesh::weldMesh(loaded->mesh, atlas);
    if (!welded) return failInput("mesh", input + ": " + welded.error());
    m = std::move(*welded);
  } else {
    m = mesh::extractMesh(atlas, threads ? unsigned(*threads) : 0);
  }
  const double meshMs = msSince(t1);
  mesh::EdgeCounts edges = mesh::countEdges(m);
  auto t2 = std::chrono::steady_clock::now();
  say("mesh: writing");
  Status w = mesh::writeMesh(*out, m);
  if (progress) std::fprintf(stderr, "\r%40s\r", "");
  if (!w) return failInput("mesh", w.error());
  const double writeMs = msSince(t2);
  const double area = mesh::surfaceArea(m), volume = mesh::enclosedVolume(m);
  if (json) {
    nlohmann::json j = {{"input", input},
                        {"out", *out},
                        {"backend", loaded->backend},
                        {"bricks", atlas.brickCount()},
                        {"vertices", m.positions.size()},
                        {"triangles", m.triangles.size()},
                        {"edges", edges.edges},
                        {"boundary_edges", edges.boundary},
                        {"non_manifold_edges", edges.nonManifold},
                        {"area", area},
                        {"volume", volume},
                        {"load_ms", loadMs},
                        {"mesh_ms", meshMs},
                        {"write_ms", writeMs}};
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [pass, ms] : loaded->timingsMs) passes[pass] = ms;
    j["build_timings_ms"] = passes;
    std::printf("%s\n", (a.pretty ? j.dump(2) : j.dump()).c_str());
  } else {
    std::printf("%s: %s -> %s: %s, %s\n", input.c_str(),
                plural(atlas.brickCount(), "brick").c_str(), out->c_str(),
                plural(m.positions.size(), "vertex", "vertices").c_str(),
                plural(m.triangles.size(), "triangle").c_str());
    std::printf("edges used by one triangle: %llu%s; area %.6g, volume %.6g\n",
                (unsigned long long)edges.boundary,
                edges.boundary ? " (open: the surface reaches the grid's border)" : " (watertight)",
                area, volume);
    std::printf("times: %s %.1f ms, mesh %.1f ms, write %.1f ms\n",
                isAtlasPath(input) ? "read" : "build", loadMs, meshMs, writeMs);
  }
  return 0;
}

}  // namespace bl::app
