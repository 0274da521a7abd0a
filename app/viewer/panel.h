// panel.h — the viewer's Dear ImGui panel, a side panel along the window's right edge (the
// render viewport is the window less it; collapsible, its width dragged at its left edge): what
// was built (bricks, bricks per level, memory), GPU times per pass with a history plot, the
// render controls (culling, debug view with the heatmaps' legend, trace path, voxel size,
// animation), undo / redo / save, and the edit list (add, duplicate, remove, reorder) with the
// selected edit's parameters. Widgets only: the viewer applies the edit-list actions
// (edit_list.h), the history (edit_history.h) and the save, and decides what a change costs (a
// rebuild or just a new trace).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <optional>

#include "core/render/shading.h"
#include "core/scene.h"
#include "edit_list.h"

namespace bl::app::viewer {

// The last N values of a per-frame figure, oldest first once full (ImGui::PlotLines' offset).
class History {
 public:
  static constexpr int kSize = 120;  // frames shown in the plot
  void push(float v);
  const float* data() const { return m_values.data(); }
  int count() const { return m_count; }
  int offset() const { return m_count < kSize ? 0 : m_next; }
  float max() const;

 private:
  std::array<float, kSize> m_values{};
  int m_next = 0, m_count = 0;
};

struct PanelStats {
  std::string scenePath, device, error;  // error: the last failed reload ("" if none)
  uint64_t bricks = 0;
  std::vector<uint64_t> bricksPerLevel;
  std::vector<std::pair<std::string, double>> passMs;  // construction, per pass (GPU, ms)
  std::vector<std::pair<std::string, uint64_t>> memoryBytes;
  double buildMs = 0;                       // sum of passMs, last build
  double asBuildMs = 0, traceMs = 0;        // render step, last frame (GPU)
  double frameMs = 0;                       // wall time of the last frame
  uint64_t accelBytes = 0;                  // acceleration structures (or cells) of the last frame
  const History* buildHistory = nullptr;    // buildMs per build
  const History* traceHistory = nullptr;    // traceMs per frame
  bool rayQuery = false, pipeline = false;  // which trace paths the device has
  const char* presentMode = "";             // the swapchain's present mode
  bool canUndo = false, canRedo = false;
  std::string savePath;  // where Save writes (--save-to, else the opened file)
};

// PanelControls::tracePath: the trace path shown (the panel's radio buttons).
constexpr int kPanelRayQuery = 0, kPanelPipeline = 1, kPanelCompute = 2;

struct PanelControls {
  bool cull = true;
  bool lod = false;  // build coarse bricks; the compute path samples them far away (--lod)
  render::View view = render::View::Shaded;
  int tracePath = 0;          // kPanelRayQuery, kPanelPipeline or kPanelCompute
  double voxelSize = 0.02;    // world units
  bool animate = false;
  bool vsync = true;  // present with vsync (V toggles)
  int selectedEdit = -1;
  int addShape = 0;  // the shape Add makes (a Shape)
  // The panel's width in window coordinates (kept by the panel as the user drags its left
  // edge) and whether it is collapsed to its title bar (the viewport then is the whole window).
  float panelWidth = kPanelDefaultWidth;
  bool panelCollapsed = false;
  std::optional<bool> setCollapsed;  // collapse (true) or expand at the next frame (--script)
  static constexpr float kPanelDefaultWidth = 340, kPanelMinWidth = 220;
};

// The panel's width limits for a window `displayWidth` wide (window coordinates): at most 60%
// of the window, so that a viewport stays; at least kPanelMinWidth where that fits.
float panelMaxWidth(float displayWidth);
float panelMinWidth(float displayWidth);
float clampPanelWidth(float width, float displayWidth);

struct PanelChange {
  bool rebuild = false;  // the scene or the build options changed: build again
  bool retrace = false;  // only the render changed (view, trace path): trace again
  std::optional<EditAction> action;  // an edit-list button: on controls.selectedEdit
  Shape addShape = Shape::Sphere;     // with EditAction::Add
  bool undo = false, redo = false, save = false;
};

// Draws the panel window; edits `controls` and `scene` in place (the parameters of the selected
// edit); the edit-list actions, undo, redo and save are returned for the viewer to apply.
PanelChange drawPanel(const PanelStats& stats, PanelControls& controls, Scene& scene);

}  // namespace bl::app::viewer
