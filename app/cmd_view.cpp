// cmd_view.cpp — `bricklayer view SCENE.json`: an interactive window (app/viewer/) showing the
// scene built and ray-traced on the Vulkan device. Argument parsing only.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "app/backend_choice.h"
#include "cli_args.h"
#include "commands.h"

#include "viewer/viewer.h"

namespace bl::app {
namespace {
const char* kHelp =
    "usage: bricklayer view SCENE.json [options]\n"
    "\n"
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
    "Esc/Q quit\n"
    "\n"
    "options:\n"
    "  --width W, --height H   initial window size (default 960 x 540)\n"
    "  --vsync on|off          present with vsync (FIFO, default) or without (mailbox/immediate)\n"
    "  --frames N              run N frames, then exit (with --screenshot: for tests)\n"
    "  --screenshot F.png      with --frames: write the last frame's window image\n"
    "  --screenshot-frame K    also write frame K (1-based) to --screenshot-at F.png\n"
    "  --screenshot-at F.png\n"
    "  --animate               edits move every frame; the SDF is rebuilt on the GPU each frame\n"
    "  --resize-at K:WxH       after frame K resize the window to W x H (tests)\n"
    "  --eye x,y,z --target x,y,z --fov deg   initial camera (default: the scene's)\n"
    "  --voxel-size V          build at this voxel size\n"
    "  --trace auto|rayquery|pipeline|compute   trace path (auto: ray queries if the device has\n"
    "                          them, else the pipeline, else compute; compute on lavapipe)\n"
    "  --no-ui                 start with the panel hidden (screenshots then show only the "
    "render)\n"
    "  --print-stats           print one line per frame (bricks, trace time) to stdout\n"
    "  --save-to F.json        where Save / Ctrl+S writes the scene (default: the opened file)\n"
    "  --script F.txt          panel actions at given frames, one a line: FRAME ACTION [ARG];\n"
    "                          add SHAPE, remove|duplicate|up|down|select I, undo, redo, save,\n"
    "                          view NAME, collapse, expand (tests; docs/VIEWER.md)\n"
    "  --backend vulkan|d3d12|auto   the GPU API (default auto: Vulkan where a device exists;\n"
    "                          d3d12 in Windows builds: inline ray queries only)\n"
    "  --device N|warp         device index (see bricklayer devices); warp: D3D12's software\n"
    "                          adapter\n"
    "  --validation            enable the validation (D3D12: debug) layer; any error -> exit 1\n"
    "  --gpu-memory N          the most device memory (bytes) a build may take\n"
    "\n"
    "exit status: 0 success, 1 validation errors (with --validation), 2 error\n";

}  // namespace

int cmdView(const Args& args) {
  ArgReader r("view", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto width = r.count("--width");
  const auto height = r.count("--height");
  const auto vsync = r.value("--vsync");
  const auto frames = r.count("--frames");
  const auto screenshot = r.value("--screenshot");
  const auto shotFrame = r.count("--screenshot-frame");
  const auto shotAt = r.value("--screenshot-at");
  const auto resizeAt = r.value("--resize-at");
  const bool animate = r.flag("--animate");
  const auto eye = r.vec3("--eye");
  const auto target = r.vec3("--target");
  const auto fov = r.number("--fov");
  const auto voxelSize = readVoxelSize(r);
  const auto trace = r.value("--trace");
  const bool noUi = r.flag("--no-ui");
  const bool printStats = r.flag("--print-stats");
  const auto saveTo = r.value("--save-to");
  const auto script = r.value("--script");
  const BackendChoice choice = readBackendChoice(r, /*allowD3d12=*/true);
  const auto inputs = r.positionals();
  if (r.failed()) return r.fail();
  if (inputs.size() != 1)
    r.setError("expected one SCENE.json, got " + std::to_string(inputs.size()) +
               " (see bricklayer view --help)");
  if (width && (*width < 1 || *width > 16384)) r.setError("--width must be 1..16384");
  if (height && (*height < 1 || *height > 16384)) r.setError("--height must be 1..16384");
  if (vsync && *vsync != "on" && *vsync != "off") r.setError("--vsync must be on or off");
  if (screenshot && !frames) r.setError("--screenshot needs --frames N (press P in the window)");
  if (shotFrame.has_value() != shotAt.has_value())
    r.setError("--screenshot-frame K and --screenshot-at F.png go together");
  if (shotFrame && (*shotFrame < 1 || (frames && *shotFrame > *frames)))
    r.setError("--screenshot-frame must be 1..--frames");
  if (frames && (*frames < 1 || *frames > 1000000)) r.setError("--frames must be 1..1000000");
  int resizeFrame = 0, resizeW = 0, resizeH = 0;
  if (resizeAt &&
      (std::sscanf(resizeAt->c_str(), "%d:%dx%d", &resizeFrame, &resizeW, &resizeH) != 3 ||
       resizeFrame < 1 || resizeW < 1 || resizeH < 1 || resizeW > 16384 || resizeH > 16384))
    r.setError("--resize-at must be K:WxH (frame K >= 1, size in pixels)");
  if (fov && !(*fov > 0 && *fov < 180)) r.setError("--fov must be between 0 and 180 degrees");
  if (trace && *trace != "auto" && *trace != "rayquery" && *trace != "pipeline" &&
      *trace != "compute")
    r.setError("--trace must be auto, rayquery, pipeline or compute");
  if (choice.name == "cpu") r.setError("--backend cpu: the viewer runs on a GPU backend only");
  if (r.failed()) return r.fail();
  if (!backendCompiledIn(choice.name) && choice.name != "auto") {
    std::fprintf(stderr, "bricklayer view: %s\n", notCompiledInError(choice.name).c_str());
    return 2;
  }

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
  o.vsync = !vsync || *vsync == "on";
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
  o.noUi = noUi;
  o.printStats = printStats;
  if (saveTo) o.saveTo = *saveTo;
  if (script) o.script = *script;
  return viewer::run(o);  // app/without/viewer_none.cpp in a build without the viewer
}

}  // namespace bl::app
