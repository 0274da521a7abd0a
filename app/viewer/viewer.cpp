// viewer.cpp — the window loop of `bricklayer view` (see viewer.h). Per frame: acquire a
// swapchain image (host waits on a fence), rebuild the SDF if the scene changed (animation, a
// panel edit, a reload, a dropped file), run the render step (ray queries, or the ray-tracing
// pipeline where the device has no ray queries) whose command buffer also blits the colour
// image into the swapchain image's viewport (the window less the side panel), draws the ImGui
// panel beside it (ui_pass.h) and copies it to a host buffer when a screenshot is due; present.
// Panel edits go through edit_list.h and edit_history.h (undo / redo), as --script's actions.
#include "viewer.h"

#include <unistd.h>  // isatty (app/msvc_compat for MSVC)

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <utility>

#include "core/gpu/window_presenter.h"
#include "core/image_png.h"
#include "core/render/brick_index.h"
#include "core/render/camera.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/backend_choice.h"
#include "app/commands.h"
#include "app/orbit_camera.h"
#include "edit_history.h"
#include "edit_list.h"
#include "file_watch.h"
#include "panel.h"
#include "viewer_script.h"

namespace bl::app::viewer {

namespace {

const char* kKeys =
    "bricklayer view: left-drag orbit, right/middle-drag pan, wheel zoom, F frame the bricks, "
    "R reset the camera, P screenshot (PNG), V vsync, H panel and help, Ctrl+Z undo, Ctrl+Y or "
    "Ctrl+Shift+Z redo, Ctrl+S save, Esc/Q quit; drop a .json file on the window to open it; the "
    "scene reloads when its file changes\n";

int fail(const std::string& message) {
  return failInput("view", message);
}
// A backend's error keeps its kind: a GPU that stopped is exit 3 (core/gpu_fault.h).
int fail(const Error& e) {
  return failCommand("view", e);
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
  bool vsyncToggled = false;
  bool undoRequested = false, redoRequested = false, saveRequested = false;  // Ctrl+Z/Y/S
  bool dirty = true;    // the image must be traced again
  bool ui = true;       // the panel is shown (H toggles)
  int uiFrames = 0;     // > 0: draw this many more frames for the panel (hover, typing)
  std::string dropped;  // a .json file dropped on the window, to open
};

Input& input(GLFWwindow* w) {
  return *static_cast<Input*>(glfwGetWindowUserPointer(w));
}

// The panel has the mouse or the keyboard: camera keys and drags are its own.
bool uiWantsMouse(const Input& in) {
  return in.ui && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
}
bool uiWantsKeyboard(const Input& in) {
  return in.ui && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard;
}
// ImGui needs a frame or two after each input event to show hover, clicks and typing.
void uiEvent(Input& in) {
  if (in.ui) in.uiFrames = 3;
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  Input& in = input(w);
  uiEvent(in);
  // Ctrl+Z (undo), Ctrl+Shift+Z or Ctrl+Y (redo), Ctrl+S (save); repeats too (a held Ctrl+Z
  // walks back). A text field being typed in keeps them (its own undo).
  if ((action == GLFW_PRESS || action == GLFW_REPEAT) && (mods & GLFW_MOD_CONTROL) &&
      !uiWantsKeyboard(in)) {
    if (key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT))
      in.redoRequested = true;
    else if (key == GLFW_KEY_Z)
      in.undoRequested = true;
    else if (key == GLFW_KEY_Y)
      in.redoRequested = true;
    else if (key == GLFW_KEY_S && action == GLFW_PRESS)
      in.saveRequested = true;
    in.dirty = true;
    return;
  }
  if (action != GLFW_PRESS || uiWantsKeyboard(in)) return;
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
    case GLFW_KEY_V:
      in.vsyncToggled = true;
      in.dirty = true;
      break;
    case GLFW_KEY_H:
      in.ui = !in.ui;
      in.dirty = true;
      if (in.ui) {
        std::fputs(kKeys, stdout);
        std::fflush(stdout);
      }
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
  uiEvent(in);
  const bool down = action == GLFW_PRESS && !uiWantsMouse(in);
  if (button == GLFW_MOUSE_BUTTON_LEFT) in.left = down;
  if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) in.pan = down;
  glfwGetCursorPos(w, &in.lastX, &in.lastY);
}

void onCursor(GLFWwindow* w, double x, double y) {
  Input& in = input(w);
  uiEvent(in);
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
  Input& in = input(w);
  uiEvent(in);
  if (uiWantsMouse(in)) return;
  in.orbit->zoom(dy);
  in.dirty = true;
}

void onDrop(GLFWwindow* w, int count, const char** paths) {
  Input& in = input(w);
  for (int i = 0; i < count; ++i) {
    const std::string p = paths[i];
    if (p.size() > 5 && p.compare(p.size() - 5, 5, ".json") == 0) {
      in.dropped = p;  // the last .json wins
      in.dirty = true;
    }
  }
  if (in.dropped.empty())
    std::fputs("bricklayer view: drop a scene .json file to open it\n", stderr);
}

void onFramebufferSize(GLFWwindow* w, int, int) {
  input(w).dirty = true;
}

void onGlfwError(int code, const char* message) {
  std::fprintf(stderr, "bricklayer view: GLFW error %d: %s\n", code, message);
}

struct GlfwSession {
  bool ok = false;
  GLFWwindow* window = nullptr;
  ~GlfwSession() {
    if (window) glfwDestroyWindow(window);
    if (ok) glfwTerminate();
  }
};

// The scene being shown and what was built from it.
struct Shown {
  std::string path;
  Scene scene;
  Aabb bounds;
  BrickAtlas atlas;  // origin, voxel size, band, leaf coordinates (no samples: on the GPU)
  BuildReport report;
  double buildWallMs = 0;
};

}  // namespace

int run(const ViewerOptions& o) {
  Shown shown;
  shown.path = o.scenePath;
  {
    auto scene = loadScene(o.scenePath);
    if (!scene) return fail(scene.failure());
    shown.scene = std::move(*scene);
  }
  std::vector<ScriptStep> script;
  if (!o.script.empty()) {
    auto loaded = loadViewerScript(o.script);
    if (!loaded) return fail(loaded.error());
    script = std::move(*loaded);
  }
  size_t nextStep = 0;  // the first script step not yet run

  glfwSetErrorCallback(onGlfwError);
  GlfwSession glfw;
  if (!glfwInit()) return fail("GLFW could not open the display (is DISPLAY an X server?)");
  glfw.ok = true;
  auto requested = parseTracePath(o.trace);
  if (!requested) return fail(requested.failure());

  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfw.window = glfwCreateWindow(o.width, o.height, "bricklayer view", nullptr, nullptr);
  if (!glfw.window) return fail("GLFW could not create a window");
  GLFWwindow* window = glfw.window;

  OrbitCamera orbit;
  Input in;
  in.orbit = &orbit;
  in.ui = !o.noUi;
  glfwSetWindowUserPointer(window, &in);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwSetFramebufferSizeCallback(window, onFramebufferSize);
  glfwSetDropCallback(window, onDrop);
  // After ours: ImGui chains its callbacks to these. The presenter is the only part of the
  // viewer that knows the graphics API (app/backend_choice.cpp picks it).
  auto made = makeWindowPresenter(o.backend, window, o.vsync);
  if (!made) return fail(made.failure());
  WindowPresenter& presenter = **made;
  GpuBackend& backend = presenter.backend();
  auto path = backend.chooseTracePath(*requested);
  if (!path) return fail(path.failure());
  if (o.frames == 0) std::fputs(kKeys, stdout);

  PanelControls controls;
  controls.voxelSize = o.voxelSize > 0 ? o.voxelSize : shown.scene.voxelSize;
  controls.animate = o.animate;
  controls.tracePath = *path == TracePath::Pipeline  ? kPanelPipeline
                       : *path == TracePath::Compute ? kPanelCompute
                                                     : kPanelRayQuery;
  controls.vsync = o.vsync;
  controls.lod = o.lod;
  PanelStats stats;
  stats.device = presenter.deviceName();
  stats.rayQuery = presenter.hasRayQuery();
  stats.pipeline = presenter.hasPipeline();
  History buildHistory, traceHistory;
  stats.buildHistory = &buildHistory;
  stats.traceHistory = &traceHistory;
  std::string lastPrintedError;
  // An error the user should see (bad JSON on reload, a failed rebuild): in the panel and the
  // title, printed to stderr once per distinct message; the shown scene stays.
  auto reportError = [&](const std::string& message) {
    stats.error = message;
    if (message != lastPrintedError) std::fprintf(stderr, "bricklayer view: %s\n", message.c_str());
    lastPrintedError = message;
  };

  // Builds `shown.scene` (animated at `frame`); the previous build stays on failure.
  std::string sceneInvalid;  // why a panel edit made the scene invalid ("" when it is valid)
  auto build = [&](int frame) -> Status {
    if (!sceneInvalid.empty()) return Error{sceneInvalid};
    BuildOptions options;
    options.voxelSize = controls.voxelSize;
    options.cull = controls.cull;
    options.lod = controls.lod;
    applyBudgets(options, backend, std::nullopt, std::nullopt);
    const auto t = std::chrono::steady_clock::now();
    // The samples stay on the GPU (the trace reads them there): per frame with --animate, only
    // the leaf bricks come back.
    auto b =
        backend.buildWithReadback(controls.animate ? animated(shown.scene, frame) : shown.scene,
                                  options, {}, AtlasReadback::Bricks);
    if (!b) return b.failure(shown.path + ": ");
    shown.bounds = render::atlasBounds(b->atlas);
    shown.atlas = std::move(b->atlas);
    shown.report = std::move(b->report);
    shown.buildWallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
    double gpuMs = 0;
    for (const auto& [name, ms] : shown.report.timingsMs) gpuMs += ms;
    buildHistory.push(float(gpuMs));
    stats.buildMs = gpuMs;
    stats.bricks = shown.atlas.brickCount();
    stats.bricksPerLevel = shown.report.bricksPerLevel;
    stats.passMs = shown.report.timingsMs;
    stats.memoryBytes = shown.report.memoryBytes;
    return Ok{};
  };
  // The first build: its atlas bounds frame the default camera.
  if (Status s = build(0); !s) return fail(s.failure());

  // The render viewport: the window less the side panel (when shown and not collapsed), in
  // framebuffer pixels; the camera's aspect follows it. Before the first panel frame: its
  // default width.
  auto viewportWidth = [&]() -> uint32_t {
    const uint32_t w = presenter.width();
    if (!in.ui || controls.panelCollapsed) return w;
    // Window coordinates -> framebuffer pixels (1 but on high-DPI displays).
    int windowW = 0, windowH = 0;
    glfwGetWindowSize(window, &windowW, &windowH);
    const float scale = windowW > 0 ? float(w) / float(windowW) : 1.0f;
    const float panelW = clampPanelWidth(controls.panelWidth, float(windowW > 0 ? windowW : w));
    const auto panel = uint32_t(std::lround(panelW * scale));
    return panel + 1 < w ? w - panel : 1;
  };
  auto viewportAspect = [&] { return double(viewportWidth()) / std::max(1u, presenter.height()); };
  auto initialCamera = [&] {
    if (o.camera) return *o.camera;
    if (shown.scene.camera) return *shown.scene.camera;
    return render::frameBox(shown.bounds, viewportAspect());
  };
  orbit.set(initialCamera());
  FileWatch watch(shown.path);
  bool needBuild = false;

  // Panel edits, --script actions, undo / redo: the scene changed in memory. It must pass the
  // scene file's checks (no silent clamp): until it does, the last good build stays and the
  // panel shows why.
  EditHistory history(shown.scene);
  auto sceneEdited = [&] {
    needBuild = in.dirty = true;
    if (Status valid = validateScene(shown.scene, shown.path); !valid) {
      sceneInvalid = valid.error();
      reportError(sceneInvalid);
    } else if (!sceneInvalid.empty()) {  // valid again: its message goes
      sceneInvalid.clear();
      stats.error.clear();
      lastPrintedError.clear();
    }
  };
  auto editAction = [&](EditAction action, int index, Shape shape) {
    if (auto selected = applyEditAction(shown.scene, action, index, shape)) {
      controls.selectedEdit = *selected;
      history.commit(shown.scene);
      sceneEdited();
    }
  };
  auto showState = [&](const std::optional<Scene>& state) {
    if (!state) return;
    shown.scene = *state;
    controls.selectedEdit = std::min(controls.selectedEdit, int(shown.scene.edits.size()) - 1);
    sceneEdited();
  };
  // Save: the scene as shown (at the panel's voxel size) to --save-to or the opened file, in
  // the format parseScene reads (sceneToJson). Our own write to the watched file is no reload.
  const auto savePath = [&] { return o.saveTo.empty() ? shown.path : o.saveTo; };
  auto save = [&] {
    Scene out = shown.scene;
    out.voxelSize = controls.voxelSize;
    const std::string path = savePath();
    {
      std::ofstream f(path, std::ios::binary | std::ios::trunc);
      f << sceneToJson(out);
      f.close();
      if (!f) {
        reportError(path + ": cannot write the scene: " + std::strerror(errno));
        return;
      }
    }
    if (path == watch.path()) watch = FileWatch(path);
    std::printf("bricklayer view: saved %s (%zu edits)\n", path.c_str(), out.edits.size());
    std::fflush(stdout);
  };
  // --frames N: a progress line on stderr about once a second (rewritten in place on a
  // terminal), so that a long run on a software device is not silent.
  const bool progressTty = isatty(2);
  const auto runStart = std::chrono::steady_clock::now();
  auto nextProgress = runStart + std::chrono::seconds(1);

  int shots = 0;
  int frame = 0;
  double frameMs = 0;
  for (; !glfwWindowShouldClose(window);) {
    const auto frameStart = std::chrono::steady_clock::now();
    if (o.frames > 0 && frame >= o.frames) break;
    if (in.dirty || controls.animate || o.frames > 0 || in.uiFrames > 0)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.25);
    // A dropped scene file or a change on disk: load it; a bad file keeps the shown scene.
    bool opened = false;
    if (!in.dropped.empty()) {
      const std::string p = std::exchange(in.dropped, {});
      auto scene = loadScene(p);
      if (!scene) {
        reportError(scene.error());
      } else {
        shown.path = p;
        shown.scene = std::move(*scene);
        watch = FileWatch(p);
        opened = true;
      }
    } else if (watch.changed()) {
      auto scene = loadScene(shown.path);
      if (!scene) {
        reportError("reload failed: " + scene.error());
      } else {
        shown.scene = std::move(*scene);
        opened = true;
      }
    }
    if (opened) {
      sceneInvalid.clear();
      stats.error.clear();
      lastPrintedError.clear();
      if (o.voxelSize <= 0) controls.voxelSize = shown.scene.voxelSize;
      controls.selectedEdit = -1;
      history.reset(shown.scene);
      needBuild = in.dirty = true;
    }
    // --script: this frame's actions, through the functions the panel's buttons call.
    for (; nextStep < script.size() && script[nextStep].frame <= frame + 1; ++nextStep) {
      const ScriptStep& step = script[nextStep];
      using Kind = ScriptStep::Kind;
      switch (step.kind) {
        case Kind::Edit:
          editAction(step.action,
                     step.action == EditAction::Add ? controls.selectedEdit : step.index,
                     step.shape);
          break;
        case Kind::Select:
          controls.selectedEdit = step.index < int(shown.scene.edits.size()) ? step.index : -1;
          break;
        case Kind::Undo:
          showState(history.undo());
          break;
        case Kind::Redo:
          showState(history.redo());
          break;
        case Kind::Save:
          save();
          break;
        case Kind::View:
          controls.view = step.view;
          break;
        case Kind::Collapse:
        case Kind::Expand:
          controls.setCollapsed = step.kind == Kind::Collapse;
          break;
      }
      in.dirty = true;
    }
    if (std::exchange(in.undoRequested, false)) showState(history.undo());
    if (std::exchange(in.redoRequested, false)) showState(history.redo());
    if (std::exchange(in.saveRequested, false)) save();
    if (in.vsyncToggled) {
      controls.vsync = !controls.vsync;
      in.vsyncToggled = false;
    }
    presenter.setVsync(controls.vsync);  // takes effect at the next acquire
    if (in.resetRequested) {
      orbit.set(initialCamera());
      in.resetRequested = false;
      in.dirty = true;
    }
    if (in.frameRequested) {
      const Camera c = orbit.camera();
      orbit.set(render::frameBox(shown.bounds, viewportAspect(), c.fovDegrees));
      in.frameRequested = false;
      in.dirty = true;
    }
    // Idle (nothing moved, no animation, the panel quiet): the last image stays on screen.
    if (!in.dirty && !controls.animate && o.frames == 0 && !in.screenshotRequested &&
        in.uiFrames == 0 && !needBuild)
      continue;
    auto acquired = presenter.acquire();
    if (!acquired) return fail(acquired.failure());
    if (!*acquired) {  // minimized: no swapchain until the window has an area again
      glfwWaitEventsTimeout(0.1);
      continue;
    }
    if (in.uiFrames > 0) --in.uiFrames;

    // The panel: drawn now, its changes take effect in this frame's build and trace.
    const bool showUi = in.ui;
    if (showUi) {
      if (auto s = presenter.newUiFrame(); !s) return fail(s.failure());
      stats.scenePath = shown.path;
      stats.presentMode = presenter.presentModeName();
      stats.canUndo = history.canUndo();
      stats.canRedo = history.canRedo();
      stats.savePath = savePath();
      const bool wasAnimating = controls.animate;
      const uint32_t viewportBefore = viewportWidth();
      const PanelChange change = drawPanel(stats, controls, shown.scene);
      ImGui::Render();
      needBuild |= wasAnimating != controls.animate;
      if (change.rebuild) sceneEdited();
      // One undo step per gesture (a drag, a typed value, a combo): committed once no widget is
      // active (commit ignores a scene that did not change).
      if (!ImGui::IsAnyItemActive()) history.commit(shown.scene);
      if (change.action) editAction(*change.action, controls.selectedEdit, change.addShape);
      if (change.undo) showState(history.undo());
      if (change.redo) showState(history.redo());
      if (change.save) save();
      if (viewportWidth() != viewportBefore) in.dirty = true;  // the panel was resized
    }

    if (needBuild || (controls.animate && frame > 0)) {
      if (Status s = build(frame); !s) {
        if (!showUi && o.frames > 0) return fail(s.failure());  // tests: no one would see it
        reportError(s.error());
      }
      needBuild = false;
    }
    render::RenderOptions ro;
    ro.width = int(viewportWidth());  // the side panel takes the rest of the window
    ro.height = int(presenter.height());
    ro.camera = orbit.camera();
    ro.view = controls.view;
    // LOD where the shown build has coarse bricks (a failed rebuild keeps the one before).
    ro.lod = controls.lod && controls.tracePath == kPanelCompute && !shown.atlas.coarser.empty();

    const int number = frame + 1;  // 1-based frame number
    std::string shotPath;
    if (in.screenshotRequested) shotPath = "bricklayer-view-" + std::to_string(++shots) + ".png";
    if (o.screenshotFrame > 0 && number == o.screenshotFrame) shotPath = o.screenshotAt;
    if (o.frames > 0 && number == o.frames && !o.screenshot.empty()) shotPath = o.screenshot;
    in.screenshotRequested = false;
    const TracePath tracePath = controls.tracePath == kPanelCompute ? TracePath::Compute
                                : controls.tracePath == kPanelPipeline && stats.pipeline
                                    ? TracePath::Pipeline
                                    : TracePath::RayQuery;
    auto planned = backend.planFrame(shown.atlas, ro, tracePath);
    if (!planned) return fail(planned.failure());
    auto presented = presenter.present(*planned, showUi, !shotPath.empty());
    if (!presented) return fail(presented.failure());
    const GpuRenderResult* rendered = &presented->render;
    in.dirty = false;
    stats.traceMs = rendered->traceMs;
    stats.asBuildMs = rendered->asBuildMs;
    stats.accelBytes = rendered->accelSizes.blasBytes + rendered->accelSizes.tlasBytes +
                       rendered->accelSizes.scratchBytes + rendered->accelSizes.inputBytes +
                       rendered->cellBytes;
    traceHistory.push(float(rendered->traceMs));

    if (!shotPath.empty()) {
      if (Status s =
              writePng(shotPath, int(presented->width), int(presented->height), presented->rgba);
          !s)
        return fail(s.failure());
      std::printf("bricklayer view: wrote %s (frame %d)\n", shotPath.c_str(), number);
    }
    if (o.resizeFrame > 0 && number == o.resizeFrame) {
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
    stats.frameMs = frameMs;
    if (o.printStats) {
      std::printf(
          "bricklayer view: frame %d: %zu bricks, trace %.2f ms (%s), frame %.1f ms, present %s, "
          "viewport %dx%d\n",
          number, shown.atlas.brickCount(), rendered->traceMs,
          controls.tracePath == kPanelCompute                      ? "compute"
          : controls.tracePath == kPanelPipeline && stats.pipeline ? "pipeline"
                                                                   : "rayquery",
          frameMs, presenter.presentModeName(), ro.width, ro.height);
      std::fflush(stdout);
    }
    if (o.frames > 0) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= nextProgress || number == o.frames) {  // and always the last frame
        const double s = std::chrono::duration<double>(now - runStart).count();
        std::fprintf(stderr,
                     progressTty ? "\rbricklayer view: frame %d/%d (%.1f s)%s"
                                 : "bricklayer view: frame %d/%d (%.1f s)%s",
                     number, o.frames, s, progressTty && number < o.frames ? "" : "\n");
        std::fflush(stderr);
        nextProgress = now + std::chrono::seconds(1);
      }
    }
    char title[512];
    std::snprintf(title, sizeof title,
                  "bricklayer view — %s — %zu bricks — %.1f ms/frame (trace %.1f ms%s) — %s",
                  shown.path.c_str(), shown.atlas.brickCount(), frameMs, rendered->traceMs,
                  controls.animate
                      ? (", build " + std::to_string(int(shown.buildWallMs + 0.5)) + " ms").c_str()
                      : "",
                  stats.error.empty() ? "H: panel" : stats.error.c_str());
    glfwSetWindowTitle(window, title);
  }
  // Every GPU object goes before counting: destruction is validated too.
  const uint32_t validationErrors = presenter.shutdown();
  if (o.backend.validation && validationErrors > 0) {
    std::fprintf(stderr, "bricklayer view: %u validation errors\n", validationErrors);
    return 1;
  }
  if (o.frames > 0)
    std::printf("bricklayer view: %d frames, %zu bricks, last frame %.1f ms\n", frame,
                shown.atlas.brickCount(), frameMs);
  return 0;
}

}  // namespace bl::app::viewer
