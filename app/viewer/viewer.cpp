// viewer.cpp — the window loop of `bricklayer view` (see viewer.h). Per frame: acquire a
// swapchain image (host waits on a fence), rebuild the SDF if animating, run the ray-query
// render step whose command buffer also blits the colour image into the swapchain image (and
// copies it to a host buffer when a screenshot is due), present.
#include "viewer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "backends/vulkan/render.h"
#include "backends/vulkan/swapchain.h"
#include "backends/vulkan/vulkan_backend.h"
#include "core/image_png.h"
#include "core/render/brick_index.h"
#include "core/render/camera.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "orbit_camera.h"

namespace bl::app::viewer {

namespace {

const char* kKeys =
    "bricklayer view: left-drag orbit, right/middle-drag pan, wheel zoom, F frame the bricks, "
    "R reset the camera, P screenshot (PNG), H this help, Esc/Q quit\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "bricklayer view: %s\n", message.c_str());
  return 2;
}

// --animate: each edit bobs along Y and X with its own phase; 0.05 world units, 0.5 Hz, at a
// fixed 60 frames per second of animation time (frames, not wall time: reproducible).
Scene animated(const Scene& base, int frame) {
  constexpr double kAmplitude = 0.05, kHz = 0.5, kFps = 60, kTwoPi = 6.283185307179586;
  Scene s = base;
  const double t = double(frame) / kFps;
  for (size_t i = 0; i < s.edits.size(); ++i) {
    const double phase = kTwoPi * kHz * t + double(i) * 0.9;
    s.edits[i].position[1] += kAmplitude * std::sin(phase);
    s.edits[i].position[0] += 0.5 * kAmplitude * std::cos(phase * 0.7);
  }
  return s;
}

// Input state shared with the GLFW callbacks (through the window user pointer).
struct Input {
  OrbitCamera* orbit = nullptr;
  double lastX = 0, lastY = 0;
  bool left = false, pan = false;
  bool frameRequested = false, resetRequested = false, screenshotRequested = false;
  bool dirty = true;  // the image must be traced again
};

Input& input(GLFWwindow* w) {
  return *static_cast<Input*>(glfwGetWindowUserPointer(w));
}

void onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  Input& in = input(w);
  switch (key) {
    case GLFW_KEY_F:
      in.frameRequested = true;
      break;
    case GLFW_KEY_R:
      in.resetRequested = true;
      break;
    case GLFW_KEY_P:
      in.screenshotRequested = true;
      break;
    case GLFW_KEY_H:
      std::fputs(kKeys, stdout);
      std::fflush(stdout);
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(w, GLFW_TRUE);
      break;
    default:
      break;
  }
}

void onButton(GLFWwindow* w, int button, int action, int) {
  Input& in = input(w);
  const bool down = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_LEFT) in.left = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in.pan = down;
  glfwGetCursorPos(w, &in.lastX, &in.lastY);
}

void onCursor(GLFWwindow* w, double x, double y) {
  Input& in = input(w);
  const double dx = x - in.lastX, dy = y - in.lastY;
  in.lastX = x;
  in.lastY = y;
  if (in.left) {
    in.orbit->orbit(dx, dy);
    in.dirty = true;
  } else if (in.pan) {
    int fw = 0, fh = 0;
    glfwGetWindowSize(w, &fw, &fh);
    in.orbit->pan(dx, dy, fh);
    in.dirty = true;
  }
}

void onScroll(GLFWwindow* w, double, double dy) {
  input(w).orbit->zoom(dy);
  input(w).dirty = true;
}

void onFramebufferSize(GLFWwindow* w, int, int) {
  input(w).dirty = true;
}

void onGlfwError(int code, const char* message) {
  std::fprintf(stderr, "bricklayer view: GLFW error %d: %s\n", code, message);
}

// Records: swapchain image UNDEFINED -> TRANSFER_DST, blit (or copy) colour -> swapchain,
// optionally -> TRANSFER_SRC and a copy into `shot`, -> PRESENT_SRC.
void recordPresentCopy(VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h, VkImage dst,
                       VkBuffer shot) {
  auto barrier = [&](VkImageLayout from, VkImageLayout to, VkAccessFlags src, VkAccessFlags dstA,
                     VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage) {
    auto ib = vk::vkStruct<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
    ib.srcAccessMask = src;
    ib.dstAccessMask = dstA;
    ib.oldLayout = from;
    ib.newLayout = to;
    ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    ib.image = dst;
    ib.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &ib);
  };
  barrier(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
          VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
          VK_PIPELINE_STAGE_TRANSFER_BIT);
  // Same size: a 1:1 blit, which also swizzles RGBA -> BGRA.
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(w), int32_t(h), 1};
  blit.dstOffsets[1] = {int32_t(w), int32_t(h), 1};
  vkCmdBlitImage(cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  VkAccessFlags access = VK_ACCESS_TRANSFER_WRITE_BIT;
  if (shot) {
    barrier(layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, access, VK_ACCESS_TRANSFER_READ_BIT,
            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy ic{};
    ic.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    ic.imageExtent = {w, h, 1};
    vkCmdCopyImageToBuffer(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shot, 1, &ic);
    vk::memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    access = VK_ACCESS_TRANSFER_READ_BIT;
  }
  barrier(layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, access, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

struct GlfwSession {
  bool ok = false;
  GLFWwindow* window = nullptr;
  ~GlfwSession() {
    if (window) glfwDestroyWindow(window);
    if (ok) glfwTerminate();
  }
};

}  // namespace

int run(const ViewerOptions& o) {
  auto scene = loadScene(o.scenePath);
  if (!scene) return fail(scene.error());
  BuildOptions buildOptions;
  if (o.voxelSize > 0) buildOptions.voxelSize = o.voxelSize;

  glfwSetErrorCallback(onGlfwError);
  GlfwSession glfw;
  if (!glfwInit()) return fail("GLFW could not open the display (is DISPLAY an X server?)");
  glfw.ok = true;
  auto extensions = vk::surfaceInstanceExtensions();
  if (!extensions) return fail(extensions.error());
  auto made = vk::makeVulkanBackend({.deviceIndex = o.device,
                                     .validation = o.validation,
                                     .surfaceInstanceExtensions = *extensions,
                                     .swapchain = true});
  if (!made) return fail(made.error());
  auto& backend = static_cast<vk::VulkanBackend&>(**made);
  const vk::Device& device = backend.device();
  if (!device.rayQueryMissing().empty())
    return fail("the Vulkan device " + device.info().name + " lacks " + device.rayQueryMissing() +
                ", needed for ray queries (the viewer traces with VK_KHR_ray_query)");
  auto renderer = vk::RayQueryRenderer::create(device);
  if (!renderer) return fail(renderer.error());

  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfw.window = glfwCreateWindow(o.width, o.height, "bricklayer view", nullptr, nullptr);
  if (!glfw.window) return fail("GLFW could not create a window");
  GLFWwindow* window = glfw.window;
  auto swapchain = vk::Swapchain::create(device, window, o.vsync);
  if (!swapchain) return fail(swapchain.error());
  vk::Swapchain& sc = **swapchain;

  OrbitCamera orbit;
  Input in;
  in.orbit = &orbit;
  glfwSetWindowUserPointer(window, &in);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwSetFramebufferSizeCallback(window, onFramebufferSize);
  if (o.frames == 0) std::fputs(kKeys, stdout);

  // The first build: its atlas bounds frame the default camera.
  auto t0 = std::chrono::steady_clock::now();
  auto built = backend.build(o.animate ? animated(*scene, 0) : *scene, buildOptions, {});
  if (!built) return fail(o.scenePath + ": " + built.error());
  Aabb bounds = render::atlasBounds(built->atlas);
  BrickAtlas atlasInfo = std::move(built->atlas);  // origin, voxel size, band, brick count
  double buildMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  auto initialCamera = [&] {
    if (o.camera) return *o.camera;
    if (scene->camera) return *scene->camera;
    return render::frameBox(bounds, double(sc.width()) / std::max(1u, sc.height()));
  };
  orbit.set(initialCamera());

  int shots = 0;
  int frame = 0;
  double frameMs = 0;
  for (; !glfwWindowShouldClose(window);) {
    const auto frameStart = std::chrono::steady_clock::now();
    if (o.frames > 0 && frame >= o.frames) break;
    if (in.dirty || o.animate || o.frames > 0)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.25);
    if (in.resetRequested) {
      orbit.set(initialCamera());
      in.resetRequested = false;
      in.dirty = true;
    }
    if (in.frameRequested) {
      const Camera c = orbit.camera();
      orbit.set(
          render::frameBox(bounds, double(sc.width()) / std::max(1u, sc.height()), c.fovDegrees));
      in.frameRequested = false;
      in.dirty = true;
    }
    // Idle (nothing moved, no animation): the last presented image stays on screen.
    if (!in.dirty && !o.animate && o.frames == 0 && !in.screenshotRequested) continue;
    auto acquired = sc.acquire();
    if (!acquired) return fail(acquired.error());
    if (*acquired < 0) {  // minimized: no swapchain until the window has an area again
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    const int image = *acquired;

    if (o.animate && frame > 0) {
      auto t = std::chrono::steady_clock::now();
      auto b = backend.build(animated(*scene, frame), buildOptions, {});
      if (!b) return fail(o.scenePath + ": " + b.error());
      bounds = render::atlasBounds(b->atlas);
      atlasInfo = std::move(b->atlas);
      buildMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    }
    const vk::GpuBuild* build = backend.lastBuild();
    if (!build) return fail("internal: the Vulkan backend kept no build");

    render::RenderStepInput rin;
    rin.width = int(sc.width());
    rin.height = int(sc.height());
    rin.camera = orbit.camera();
    rin.view = render::View::Shaded;
    rin.shadows = true;
    rin.origin = atlasInfo.origin;
    rin.voxelSize = atlasInfo.voxelSize;
    rin.band = atlasInfo.band;
    rin.atlasSlots = build->plan.atlasSlots;
    rin.atlasExtent = build->atlas.extent();
    rin.leafBricks = build->leafBrickCount;
    rin.bounds = bounds;
    auto step = render::planRenderStep(rin);
    if (!step) return fail(step.error());

    const int shown = frame + 1;  // 1-based frame number
    std::string shotPath;
    if (in.screenshotRequested) shotPath = "bricklayer-view-" + std::to_string(++shots) + ".png";
    if (o.screenshotFrame > 0 && shown == o.screenshotFrame) shotPath = o.screenshotAt;
    if (o.frames > 0 && shown == o.frames && !o.screenshot.empty()) shotPath = o.screenshot;
    in.screenshotRequested = false;
    const uint64_t shotBytes = uint64_t(sc.width()) * sc.height() * 4;
    std::optional<vk::Buffer> shot;
    if (!shotPath.empty()) {
      auto b = vk::Buffer::create(device, "screenshot", shotBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  vk::MemoryKind::Readback);
      if (!b) return fail(b.error());
      shot = std::move(*b);
    }
    vk::RenderTarget target;
    target.readback = false;
    const VkImage dst = sc.image(image);
    const VkBuffer shotBuffer = shot ? shot->handle() : VK_NULL_HANDLE;
    target.recordCopy = [&](VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h) {
      recordPresentCopy(cmd, color, w, h, dst, shotBuffer);
    };
    auto rendered = (*renderer)->render(*build, *step, target);
    if (!rendered) return fail(rendered.error());
    if (auto s = sc.present(image); !s) return fail(s.error());
    in.dirty = false;

    if (shot) {
      std::vector<uint8_t> rgba(shotBytes);
      std::memcpy(rgba.data(), shot->mapped(), shotBytes);
      if (sc.bgra())
        for (size_t i = 0; i < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
      if (Status s = writePng(shotPath, int(sc.width()), int(sc.height()), rgba); !s)
        return fail(s.error());
      std::printf("bricklayer view: wrote %s (frame %d)\n", shotPath.c_str(), shown);
    }
    if (o.resizeFrame > 0 && shown == o.resizeFrame) {
      glfwSetWindowSize(window, o.resizeWidth, o.resizeHeight);
      // The X server answers asynchronously: wait (at most 2 s) for the new framebuffer size.
      for (int i = 0; i < 200; ++i) {
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window, &fw, &fh);
        if (fw == o.resizeWidth && fh == o.resizeHeight) break;
        glfwWaitEventsTimeout(0.01);
      }
    }
    ++frame;
    frameMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart)
            .count();
    char title[256];
    std::snprintf(
        title, sizeof title,
        "bricklayer view — %s — %zu bricks — %.1f ms/frame (trace %.1f ms%s) — H: help",
        o.scenePath.c_str(), atlasInfo.brickCount(), frameMs, rendered->traceMs,
        o.animate ? (", build " + std::to_string(int(buildMs + 0.5)) + " ms").c_str() : "");
    glfwSetWindowTitle(window, title);
  }
  // Destroy every Vulkan object before counting: destruction is validated too.
  swapchain->reset();
  renderer->reset();
  made->reset();
  if (o.validation && vk::validationErrorCount() > 0) {
    std::fprintf(stderr, "bricklayer view: %u Vulkan validation errors\n",
                 vk::validationErrorCount());
    return 1;
  }
  if (o.frames > 0)
    std::printf("bricklayer view: %d frames, %zu bricks, last frame %.1f ms\n", frame,
                atlasInfo.brickCount(), frameMs);
  return 0;
}

}  // namespace bl::app::viewer
