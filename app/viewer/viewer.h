// viewer.h — `bricklayer view`: a GLFW window showing the scene built and ray-traced on the
// GPU (Vulkan, or D3D12 in Windows builds: core/gpu/window_presenter.h) every frame it changes (camera moves, --animate, panel edits, the file changing
// on disk, a dropped file), blitted to the swapchain beside a Dear ImGui side panel (panel.h:
// the render viewport is the window less the panel).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "app/backend_choice.h"
#include "core/scene.h"

namespace bl::app::viewer {

struct ViewerOptions {
  std::string scenePath;
  int width = 960, height = 540;  // initial window size (pixels)
  bool vsync = true;
  int frames = 0;                         // > 0: run this many frames, then exit (tests)
  std::string screenshot;                 // written after the last frame (with frames > 0) or on P
  int screenshotFrame = 0;                // > 0: also write `screenshot` at this frame (1-based)
  std::string screenshotAt;               // ... to this path
  int resizeFrame = 0;                    // > 0: after this frame, resize the window (tests the
  int resizeWidth = 0, resizeHeight = 0;  // swapchain recreation) to resizeWidth x resizeHeight
  bool animate = false;                   // edits move every frame; the SDF is rebuilt every frame
  double voxelSize = 0;                   // 0: the scene's
  std::optional<Camera> camera;           // overrides the scene's camera
  // --backend (auto | vulkan | d3d12), --device, --validation, --gpu-memory.
  BackendChoice backend;
  std::string trace = "auto";  // auto | rayquery | pipeline | compute (parseTracePath)
  bool lod = false;            // start with LOD on (the compute path; auto then picks it)
  bool noUi = false;           // start with the panel hidden (H shows it)
  bool printStats = false;     // one stdout line per frame: bricks, trace time (tests)
  std::string saveTo;          // where Save (Ctrl+S) writes; "" -> the opened scene file
  std::string script;          // --script FILE: panel actions at given frames (viewer_script.h)
};

// Runs the window loop; returns the process exit code (0 ok, 1 validation errors, 2 errors).
int run(const ViewerOptions& options);

}  // namespace bl::app::viewer
