// cmd_compare.cpp — `bricklayer compare SCENE --backends a,b[,c]`: builds the scene on every
// listed backend with the same options and diffs every pair of atlases bit for bit with the
// diff tool's code (core/atlas_diff.h). Exit 0 all identical, 1 some pair differs (or the
// validation layer reported errors), 2 usage error, unknown backend, or a backend not in this
// build (e.g. d3d12 on Linux), or a failed build.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/backend_choice.h"
#include "app/commands.h"
#include "app/cpu_memory.h"
#include "app/scene_input.h"
#include "core/atlas_diff.h"
#include "core/atlas_file.h"
#include "core/gpu/gpu_backend.h"
#include "core/plural.h"
#include "core/scene_json.h"

namespace bl::app {

namespace {

struct Built {
  std::string backend;
  std::string device;
  BrickAtlas atlas;
  double wallMs = 0;
  uint32_t validationErrors = 0;  // the API's validation layer errors after its build
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  if (!s.empty() && s.back() == ',') out.push_back("");
  return out;
}

}  // namespace

int cmdCompare(const Args& args) {
  CommandLine cl(
      "compare", "SCENE.json --backends A,B[,C] [options]",
      "Builds the scene on every listed backend (cpu, vulkan, d3d12) with the same options and\n"
      "compares every pair of atlases bit for bit, as 'bricklayer diff' does: bricks by\n"
      "coordinate, brick order, every sample. A backend this build does not have (d3d12 on\n"
      "Linux, vulkan in the Windows build) is an error, not a skip.");
  const auto& list = cl.text("--backends", "LIST",
                             "two or more of cpu, vulkan, d3d12, comma-separated (required)");
  BackendChoice common;
  backendOptions(cl, common, /*allowD3d12=*/true, /*withBackend=*/false);
  const auto& voxel = voxelSizeOption(cl, "override the scene's voxel_size");
  const bool& noCull = cl.flag("--no-cull", "build without edit culling");
  const bool& noColor = cl.flag("--no-color", "build distances only");
  const auto& bits = cl.count("--bits", "8|16", "quantization of stored samples (default 8)");
  const auto& outDir = cl.text("--out-dir", "DIR", "also write DIR/<backend>.brk");
  const auto& maxListed = cl.count(
      "--max-listed", "N", "list at most N differing bricks / samples per pair (default 10)");
  const JsonFlags json = jsonOptions(cl);
  const auto& pos = cl.positionals("SCENE", "the scene (JSON), or - for stdin");
  cl.footer(
      "exit status: 0 every pair identical, 1 some pair differs (or the validation layer\n"
      "reported errors), 2 error\n");
  if (auto exit = cl.parse(args)) return *exit;
  BuildOptions options;
  options.cull = !noCull;
  options.color = !noColor;
  if (pos.size() != 1) cl.setError("expects exactly one SCENE.json (see --help)");
  if (!cl.failed() && !list)
    cl.setError("--backends LIST is required (e.g. --backends vulkan,cpu)");
  if (!cl.failed() && bits && *bits != 8 && *bits != 16) cl.setError("--bits must be 8 or 16");
  std::vector<std::string> names;
  if (!cl.failed()) {
    names = splitList(*list);
    for (size_t i = 0; i < names.size() && !cl.failed(); ++i) {
      const std::string& n = names[i];
      if (n != "cpu" && n != "vulkan" && n != "d3d12")
        cl.setError("--backends: '" + n + "' is not a backend (cpu, vulkan, d3d12)");
      for (size_t j = 0; j < i; ++j)
        if (names[j] == n) cl.setError("--backends: '" + n + "' is listed twice");
    }
    if (!cl.failed() && names.size() < 2)
      cl.setError("--backends needs at least two backends to compare");
    if (!cl.failed() && common.warp &&
        std::find(names.begin(), names.end(), "d3d12") == names.end())
      cl.setError("--device warp is D3D12's software adapter, and d3d12 is not in --backends");
  }
  if (cl.failed()) return cl.fail();
  for (const std::string& n : names)
    if (!backendCompiledIn(n)) return failInput("compare", notCompiledInError(n));
  if (voxel) options.voxelSize = *voxel;
  if (bits) options.quantBits = uint32_t(*bits);

  const std::string& path = pos[0];
  auto scene = loadSceneInput(path);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 2;
  }

  std::vector<Built> built;
  for (const std::string& n : names) {
    BackendChoice choice = common;
    choice.name = n;
    // --device warp is D3D12's adapter; the other GPU backend then takes its default device.
    if (common.warp && n != "d3d12") choice.warp = false;
    auto backend = makeBackend(choice);
    if (!backend) return failInput("compare", n + ": " + backend.error());
    if (n == "cpu")
      if (int refused = refuseOverMemory(path, *scene, options, outDir.has_value(), std::nullopt))
        return refused;
    const auto t0 = std::chrono::steady_clock::now();
    auto out = (*backend)->build(*scene, options, {});
    if (!out) return failCommand("compare", out.failure(n + ": " + path + ": "));
    Built b;
    b.backend = n;
    b.device = out->report.device;
    b.wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // The API's validation (debug) layer errors so far: each backend is built once here.
    if (const GpuBackend* gpu = GpuBackend::of(**backend); gpu && common.validation)
      b.validationErrors = gpu->replayer().validationErrors();
    b.atlas = std::move(out->atlas);
    if (outDir) {
      const std::string file = *outDir + "/" + n + ".brk";
      if (Status s = writeAtlas(file, b.atlas); !s) return failInput("compare", s.error());
    }
    built.push_back(std::move(b));
  }

  bool allIdentical = true;
  std::vector<uint32_t> errors;
  for (const Built& b : built) {
    errors.push_back(b.validationErrors);
    if (errors.back()) allIdentical = false;
  }
  nlohmann::json jpairs = nlohmann::json::array();
  std::string text;
  for (size_t i = 0; i < built.size(); ++i)
    for (size_t j = i + 1; j < built.size(); ++j) {
      const AtlasDiff d =
          diffAtlases(built[i].atlas, built[j].atlas, maxListed ? size_t(*maxListed) : 10);
      const bool same = d.identical();
      allIdentical = allIdentical && same;
      const std::string pair = built[i].backend + " vs " + built[j].backend;
      if (json) {
        jpairs.push_back({{"a", built[i].backend},
                          {"b", built[j].backend},
                          {"identical", same},
                          {"diff", nlohmann::json::parse(diffToJson(d))}});
      } else if (same) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: identical (%s, %s)\n", pair.c_str(),
                      plural(d.common, "brick").c_str(),
                      plural(d.common * BL_BRICK_SAMPLE_COUNT, "sample").c_str());
        text += buf;
      } else {
        text += pair + ": different\n";
        std::stringstream report(diffToText(d));
        for (std::string line; std::getline(report, line);) text += "  " + line + "\n";
      }
    }

  if (json) {
    nlohmann::json j;
    j["scene"] = path;
    j["backends"] = nlohmann::json::array();
    for (size_t i = 0; i < built.size(); ++i)
      j["backends"].push_back({{"name", built[i].backend},
                               {"device", built[i].device},
                               {"bricks", built[i].atlas.brickCount()},
                               {"build_ms", built[i].wallMs},
                               {"validation_errors", errors[i]}});
    j["pairs"] = std::move(jpairs);
    j["identical"] = allIdentical;
    std::printf("%s\n", json.dump(j).c_str());
    return allIdentical ? 0 : 1;
  }
  std::printf("compare %s (%s)\n", path.c_str(), plural(built.size(), "backend").c_str());
  for (size_t i = 0; i < built.size(); ++i)
    std::printf("  %s: %s, %.0f ms, %s%s\n", built[i].backend.c_str(),
                plural(built[i].atlas.brickCount(), "brick").c_str(), built[i].wallMs,
                built[i].device.c_str(),
                errors[i] ? (", " + plural(errors[i], "validation error")).c_str() : "");
  std::fputs(text.c_str(), stdout);
  std::printf("result: %s\n", allIdentical ? "identical" : "different");
  return allIdentical ? 0 : 1;
}

}  // namespace bl::app
