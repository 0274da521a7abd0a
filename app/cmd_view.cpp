// cmd_view.cpp — `bricklayer view SCENE.json`: an interactive window (app/viewer/) showing the
// scene built and ray-traced on the Vulkan device. Argument parsing only.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "app/backend_choice.h"
#include "app/cli.h"
#include "commands.h"
#include "core/gpu/trace_path.h"
#include "viewer/viewer.h"

namespace bl::app {

int cmdView(const Args& args) {
  CommandLine cl(
      "view", "SCENE.json [options]",
      "Opens a window that shows the scene built and traced on the Vulkan device (ray queries,\n"
      "the ray-tracing pipeline, or compute only: --trace), copied to the window's\n"
      "swapchain on the GPU, with a panel (Dear ImGui): bricks per level, GPU times per pass,\n"
      "memory, the view, trace path, culling, voxel size, animation and the edit list (add,\n"
      "duplicate, remove, reorder; select an edit and change it: the field is rebuilt on the next\n"
      "frame; undo / redo; save). The panel sits along the right edge (drag its left edge to\n"
      "resize it, collapse it from its title bar); the model is traced into the rest of the\n"
      "window. The scene is reloaded when its file changes (checked once a second; a bad file\n"
      "keeps the old scene and shows the error); drop a .json file on the window to open it.\n"
      "\n"
      "mouse and keys: left-drag orbit, right/middle-drag pan, wheel zoom, F frame the bricks,\n"
      "R reset the camera, P screenshot (bricklayer-view-N.png, what the window shows, panel\n"
      "included), H show/hide the panel, Ctrl+Z undo, Ctrl+Shift+Z or Ctrl+Y redo, Ctrl+S save,\n"
      "Esc/Q quit");
  const auto& width = cl.count("--width", "W", "initial window width (default 960)");
  const auto& height = cl.count("--height", "H", "initial window height (default 540)");
  const auto& vsync = cl.onOff("--vsync",
                               "present with vsync (FIFO, default) or without\n"
                               "(mailbox/immediate)");
  const auto& frames = cl.count("--frames", "N",
                                "run N frames, then exit (with --screenshot: for\n"
                                "tests)");
  const auto& screenshot =
      cl.text("--screenshot", "F.png", "with --frames: write the last frame's window image");
  const auto& shotFrame = cl.count("--screenshot-frame", "K",
                                   "also write frame K (1-based) to\n"
                                   "--screenshot-at F.png");
  const auto& shotAt = cl.text("--screenshot-at", "F.png", "where --screenshot-frame writes");
  const auto& resizeAt =
      cl.text("--resize-at", "K:WxH", "after frame K resize the window to W x H (tests)");
  const bool& animate = cl.flag("--animate",
                                "edits move every frame; the SDF is rebuilt on the GPU\n"
                                "each frame");
  const auto& eye = cl.vec3("--eye", "initial camera position (default: the scene's)");
  const auto& target = cl.vec3("--target", "initial point looked at (default: the scene's)");
  const auto& fov =
      cl.number("--fov", "deg", "initial vertical field of view (default: the scene's)");
  const auto& voxelSize = voxelSizeOption(cl, "build at this voxel size");
  const auto& lod = cl.onOff("--lod",
                             "start with LOD on: coarse bricks where a pixel is at least a\n"
                             "coarse voxel wide (the compute trace path; default off)");
  const auto& trace = cl.text("--trace", "P",
                              "auto | rayquery | pipeline | compute: the trace path (auto: ray\n"
                              "queries if the device has them, else the pipeline, else\n"
                              "compute; compute on lavapipe)");
  const bool& noUi = cl.flag("--no-ui",
                             "start with the panel hidden (screenshots then show only\n"
                             "the render)");
  const bool& printStats =
      cl.flag("--print-stats", "print one line per frame (bricks, trace time) to stdout");
  const auto& saveTo = cl.text("--save-to", "F.json",
                               "where Save / Ctrl+S writes the scene (default: the\n"
                               "opened file)");
  const auto& script = cl.text("--script", "F.txt",
                               "panel actions at given frames, one a line: FRAME ACTION\n"
                               "[ARG]; add SHAPE, remove|duplicate|up|down|select I, undo,\n"
                               "redo, save, view NAME, collapse, expand (tests;\n"
                               "docs/VIEWER.md)");
  BackendChoice choice;
  backendOptions(cl, choice);
  const auto& inputs = cl.positionals("SCENE", "the scene (JSON)");
  cl.footer("exit status: 0 success, 1 validation errors (with --validation), 2 error\n");
  if (auto exit = cl.parse(args)) return *exit;
  if (inputs.size() != 1)
    cl.setError("expected one SCENE.json, got " + std::to_string(inputs.size()) +
                " (see bricklayer view --help)");
  if (width && (*width < 1 || *width > 16384)) cl.setError("--width must be 1..16384");
  if (height && (*height < 1 || *height > 16384)) cl.setError("--height must be 1..16384");
  if (screenshot && !frames) cl.setError("--screenshot needs --frames N (press P in the window)");
  if (shotFrame.has_value() != shotAt.has_value())
    cl.setError("--screenshot-frame K and --screenshot-at F.png go together");
  if (shotFrame && (*shotFrame < 1 || (frames && *shotFrame > *frames)))
    cl.setError("--screenshot-frame must be 1..--frames");
  if (frames && (*frames < 1 || *frames > 1000000)) cl.setError("--frames must be 1..1000000");
  int resizeFrame = 0, resizeW = 0, resizeH = 0;
  if (resizeAt &&
      (std::sscanf(resizeAt->c_str(), "%d:%dx%d", &resizeFrame, &resizeW, &resizeH) != 3 ||
       resizeFrame < 1 || resizeW < 1 || resizeH < 1 || resizeW > 16384 || resizeH > 16384))
    cl.setError("--resize-at must be K:WxH (frame K >= 1, size in pixels)");
  if (fov && !(*fov > 0 && *fov < 180)) cl.setError("--fov must be between 0 and 180 degrees");
  if (trace && *trace != "auto" && *trace != "rayquery" && *trace != "pipeline" &&
      *trace != "compute")
    cl.setError("--trace must be auto, rayquery, pipeline or compute");
  if (lod.value_or(false) && !cl.failed())
    if (auto path = lodTracePath(*parseTracePath(trace.value_or("auto"))); !path)
      cl.setError(path.error());
  if (choice.name == "cpu") cl.setError("--backend cpu: the viewer runs on a GPU backend only");
  if (cl.failed()) return cl.fail();
  if (!backendCompiledIn(choice.name) && choice.name != "auto")
    return failInput("view", notCompiledInError(choice.name));

#ifndef _WIN32  // X11 / Wayland: without a display GLFW cannot open a window
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::fputs(
        "bricklayer view: no display (DISPLAY is not set); use 'bricklayer render' for images\n",
        stderr);
    return 2;
  }
#endif
  viewer::ViewerOptions o;
  o.scenePath = inputs[0];
  if (width) o.width = int(*width);
  if (height) o.height = int(*height);
  o.vsync = vsync.value_or(true);
  if (frames) o.frames = int(*frames);
  if (screenshot) o.screenshot = *screenshot;
  if (shotFrame) o.screenshotFrame = int(*shotFrame);
  if (shotAt) o.screenshotAt = *shotAt;
  o.animate = animate;
  o.resizeFrame = resizeFrame;
  o.resizeWidth = resizeW;
  o.resizeHeight = resizeH;
  if (voxelSize) o.voxelSize = *voxelSize;
  if (eye || target || fov) {
    Camera c;  // unspecified parts: the defaults of bl::Camera
    if (eye) c.eye = *eye;
    if (target) c.target = *target;
    if (fov) c.fovDegrees = *fov;
    o.camera = c;
  }
  o.backend = choice;
  if (trace) o.trace = *trace;
  o.lod = lod.value_or(false);
  if (o.lod) o.trace = "compute";
  o.noUi = noUi;
  o.printStats = printStats;
  if (saveTo) o.saveTo = *saveTo;
  if (script) o.script = *script;
  return viewer::run(o);  // app/without/viewer_none.cpp in a build without the viewer
}

}  // namespace bl::app
