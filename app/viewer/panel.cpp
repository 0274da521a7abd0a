// panel.cpp — see panel.h.
#include "panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "core/render/legend.h"

namespace bl::app::viewer {

void History::push(float v) {
  m_values[size_t(m_next)] = v;
  m_next = (m_next + 1) % kSize;
  m_count = std::min(m_count + 1, kSize);
}

float History::max() const {
  float m = 0;
  for (int i = 0; i < m_count; ++i) m = std::max(m, m_values[size_t(i)]);
  return m;
}

float panelMaxWidth(float displayWidth) { return std::max(1.0f, displayWidth * 0.6f); }
float panelMinWidth(float displayWidth) {
  return std::min(PanelControls::kPanelMinWidth, panelMaxWidth(displayWidth));
}
float clampPanelWidth(float width, float displayWidth) {
  return std::clamp(width, panelMinWidth(displayWidth), panelMaxWidth(displayWidth));
}

namespace {

// Mouse and keys, as in common DCC viewers (also in the README).
constexpr const char* kHelpLines[] = {
    "left-drag: orbit around the target",
    "right- or middle-drag: pan",
    "wheel: zoom (dolly towards the target)",
    "F: frame the bricks   R: reset the camera",
    "P: screenshot (bricklayer-view-N.png, panel included)",
    "V: vsync on / off   H: hide / show this panel",
    "Ctrl+Z: undo   Ctrl+Shift+Z or Ctrl+Y: redo   Ctrl+S: save",
    "drag the panel's left edge to resize it; its title bar collapses it",
    "Esc or Q: quit",
    "drop a scene .json on the window to open it;",
    "the scene reloads when its file changes on disk",
};

constexpr render::View kViews[] = {render::View::Shaded, render::View::Normals,
                                   render::View::Depth,  render::View::Steps,
                                   render::View::Bricks, render::View::Edits,
                                   render::View::Albedo, render::View::Level};

std::string bytesText(uint64_t b) {
  char s[32];
  if (b >= (1ull << 20))
    std::snprintf(s, sizeof s, "%.1f MiB", double(b) / double(1ull << 20));
  else
    std::snprintf(s, sizeof s, "%.1f KiB", double(b) / 1024.0);
  return s;
}

void plot(const char* label, const History* h) {
  if (!h || h->count() == 0) return;
  char overlay[32];
  std::snprintf(overlay, sizeof overlay, "max %.2f ms", h->max());
  ImGui::PlotLines(label, h->data(), h->count(), h->offset(), overlay, 0.0f,
                   std::max(0.01f, h->max() * 1.1f), ImVec2(0, 40));
}

// Double-valued drag widgets (the scene stores doubles).
bool dragDoubles(const char* label, double* v, int n, float speed, double lo = 0, double hi = 0) {
  return ImGui::DragScalarN(label, ImGuiDataType_Double, v, n, speed, lo < hi ? &lo : nullptr,
                            lo < hi ? &hi : nullptr, "%.3f");
}

// The parameter names of each shape, as in the scene file (core/scene.h).
int shapeParams(Shape s, const char* names[4]) {
  switch (s) {
    case Shape::Sphere:
    case Shape::Octahedron:
      names[0] = "radius";
      return 1;
    case Shape::Box:
      names[0] = "hx", names[1] = "hy", names[2] = "hz", names[3] = "rounding";
      return 4;
    case Shape::BoxFrame:
      names[0] = "hx", names[1] = "hy", names[2] = "hz", names[3] = "thickness";
      return 4;
    case Shape::Torus:
      names[0] = "major radius", names[1] = "minor radius";
      return 2;
    case Shape::Capsule:
    case Shape::Cylinder:
      names[0] = "half height", names[1] = "radius";
      return 2;
    case Shape::Cone:
      names[0] = "half height", names[1] = "radius", names[2] = "top radius";
      return 3;
  }
  return 0;
}

// The heat ramp of a heatmap view with its range (core/render/legend.h: the colours and labels
// `render --legend` draws into its image).
void heatmapLegendWidget(const render::HeatmapLegend& legend) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = std::max(32.0f, ImGui::GetContentRegionAvail().x), h = 12;
  constexpr int kColumns = 64;  // quads along the bar, each a linear mix (the ramp is piecewise)
  auto color = [](float x) {
    const render::Rgb8 c = render::heatmapLegendColor(x);
    return IM_COL32(c.r, c.g, c.b, 255);
  };
  for (int i = 0; i < kColumns; ++i) {
    const float x0 = float(i) / kColumns, x1 = float(i + 1) / kColumns;
    draw->AddRectFilledMultiColor(ImVec2(p.x + w * x0, p.y), ImVec2(p.x + w * x1, p.y + h),
                                  color(x0), color(x1), color(x1), color(x0));
  }
  ImGui::Dummy(ImVec2(w, h));
  const std::string lo = render::legendMinLabel(legend), hi = render::legendMaxLabel(legend);
  ImGui::TextUnformatted(lo.c_str());
  ImGui::SameLine(std::max(0.0f, ImGui::GetWindowContentRegionMax().x -
                                     ImGui::CalcTextSize(hi.c_str()).x));
  ImGui::TextUnformatted(hi.c_str());
  ImGui::TextDisabled("%s", legend.unit);
}

bool editWidgets(Edit& e) {
  bool changed = false;
  int shape = int(e.shape);
  const char* shapes[kShapeCount];
  for (uint32_t i = 0; i < kShapeCount; ++i) shapes[i] = shapeName(Shape(i));
  if (ImGui::Combo("shape", &shape, shapes, int(kShapeCount))) {
    e.shape = Shape(shape);
    changed = true;
  }
  const char* names[4] = {};
  const int n = shapeParams(e.shape, names);
  for (int i = 0; i < n; ++i)
    changed |= dragDoubles(names[i], &e.params[size_t(i)], 1, 0.005f, 0.0, 100.0);
  changed |= dragDoubles("position", e.position.data(), 3, 0.01f);
  changed |= dragDoubles("scale", &e.scale, 1, 0.01f, 0.001, 100.0);
  int op = int(e.op);
  const char* ops[] = {opName(Op::Union), opName(Op::Subtract), opName(Op::Intersect)};
  if (ImGui::Combo("op", &op, ops, 3)) {
    e.op = Op(op);
    changed = true;
  }
  changed |= dragDoubles("blend", &e.blend, 1, 0.002f, 0.0, 10.0);
  changed |= ImGui::ColorEdit3("colour", e.color.data());
  return changed;
}

}  // namespace

PanelChange drawPanel(const PanelStats& s, PanelControls& c, Scene& scene) {
  PanelChange change;
  // A side panel on the right edge, the whole window's height: the model is traced into the
  // rest (the viewer sizes the render to the window less c.panelWidth). Its width is the
  // user's (its left edge or lower-left corner is dragged), within limits that keep a viewport.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float maxWidth = panelMaxWidth(display.x);
  ImGui::SetNextWindowPos(ImVec2(display.x, 0), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(clampPanelWidth(c.panelWidth, display.x), display.y),
                           ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(panelMinWidth(display.x), display.y),
                                      ImVec2(maxWidth, display.y));
  if (c.setCollapsed) ImGui::SetNextWindowCollapsed(*c.setCollapsed, ImGuiCond_Always);
  c.setCollapsed.reset();
  const bool open = ImGui::Begin("bricklayer", nullptr,
                                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  c.panelCollapsed = ImGui::IsWindowCollapsed();
  c.panelWidth = ImGui::GetWindowWidth();
  if (!open) {
    ImGui::End();
    return change;
  }
  ImGui::TextWrapped("%s", s.scenePath.c_str());
  ImGui::TextDisabled("%s", s.device.c_str());
  if (!s.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", s.error.c_str());
  ImGui::BeginDisabled(!s.canUndo);
  change.undo = ImGui::Button("undo");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.canRedo);
  change.redo = ImGui::Button("redo");
  ImGui::EndDisabled();
  ImGui::SameLine();
  change.save = ImGui::Button("save");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Ctrl+S: write the scene to %s", s.savePath.c_str());

  if (ImGui::CollapsingHeader("build", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("%llu leaf bricks, build %.2f ms (GPU)", (unsigned long long)s.bricks, s.buildMs);
    plot("build ms", s.buildHistory);
    if (ImGui::TreeNode("bricks per level")) {
      for (size_t l = 0; l < s.bricksPerLevel.size(); ++l)
        ImGui::Text("level %zu: %llu", l, (unsigned long long)s.bricksPerLevel[l]);
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("passes (GPU ms)")) {
      for (const auto& [name, ms] : s.passMs) ImGui::Text("%-20s %8.3f", name.c_str(), ms);
      ImGui::TreePop();
    }
    if (ImGui::TreeNode("memory")) {
      uint64_t total = s.accelBytes;
      for (const auto& [name, b] : s.memoryBytes) {
        ImGui::Text("%-20s %s", name.c_str(), bytesText(b).c_str());
        total += b;
      }
      ImGui::Text("%-20s %s", "accel structures", bytesText(s.accelBytes).c_str());
      ImGui::Text("%-20s %s", "total", bytesText(total).c_str());
      ImGui::TreePop();
    }
  }
  if (ImGui::CollapsingHeader("render", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("trace %.2f ms, accel or cells %.2f ms (GPU); frame %.1f ms", s.traceMs,
                s.asBuildMs, s.frameMs);
    plot("trace ms", s.traceHistory);
    int view = 0;
    for (int i = 0; i < int(std::size(kViews)); ++i)
      if (kViews[i] == c.view) view = i;
    const char* viewNames[std::size(kViews)];
    for (size_t i = 0; i < std::size(kViews); ++i) viewNames[i] = render::viewName(kViews[i]);
    if (ImGui::Combo("view", &view, viewNames, int(std::size(kViews)))) {
      c.view = kViews[view];
      change.retrace = true;
    }
    if (auto legend = render::heatmapLegend(c.view)) heatmapLegendWidget(*legend);
    int path = c.tracePath;
    bool pathChanged = false;
    ImGui::BeginDisabled(!s.rayQuery);
    pathChanged |= ImGui::RadioButton("ray query", &path, kPanelRayQuery);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!s.pipeline);
    pathChanged |= ImGui::RadioButton("pipeline", &path, kPanelPipeline);
    ImGui::EndDisabled();
    ImGui::SameLine();
    pathChanged |= ImGui::RadioButton("compute", &path, kPanelCompute);  // every device
    ImGui::SameLine();
    ImGui::TextUnformatted("trace path");
    if (pathChanged) {
      c.tracePath = path;
      change.retrace = true;
    }
    // LOD: the build's coarse bricks, which only the compute path samples.
    ImGui::BeginDisabled(c.tracePath != kPanelCompute);
    if (ImGui::Checkbox("LOD: coarse bricks far away", &c.lod)) change.rebuild = true;
    ImGui::EndDisabled();
    if (ImGui::Checkbox("cull edits", &c.cull)) change.rebuild = true;
    double voxel = c.voxelSize;
    if (dragDoubles("voxel size", &voxel, 1, 0.0005f, 0.002, 1.0) && voxel > 0) {
      c.voxelSize = voxel;
      change.rebuild = true;
    }
    ImGui::Checkbox("animate", &c.animate);
    ImGui::SameLine();
    ImGui::Checkbox("vsync", &c.vsync);
    ImGui::SameLine();
    ImGui::TextDisabled("(%s)", s.presentMode);
  }
  if (ImGui::CollapsingHeader("edits", ImGuiTreeNodeFlags_DefaultOpen)) {
    const int n = int(scene.edits.size());
    const bool selected = c.selectedEdit >= 0 && c.selectedEdit < n;
    const char* shapes[kShapeCount];
    for (uint32_t i = 0; i < kShapeCount; ++i) shapes[i] = shapeName(Shape(i));
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::Combo("##add shape", &c.addShape, shapes, int(kShapeCount));
    ImGui::SameLine();
    if (ImGui::Button("add")) {
      change.action = EditAction::Add;
      change.addShape = Shape(std::clamp(c.addShape, 0, int(kShapeCount) - 1));
    }
    ImGui::BeginDisabled(!selected);
    ImGui::SameLine();
    if (ImGui::Button("duplicate")) change.action = EditAction::Duplicate;
    ImGui::SameLine();
    if (ImGui::Button("remove")) change.action = EditAction::Remove;
    ImGui::SameLine();
    ImGui::BeginDisabled(c.selectedEdit <= 0);
    if (ImGui::ArrowButton("##up", ImGuiDir_Up)) change.action = EditAction::MoveUp;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(c.selectedEdit >= n - 1);
    if (ImGui::ArrowButton("##down", ImGuiDir_Down)) change.action = EditAction::MoveDown;
    ImGui::EndDisabled();
    ImGui::EndDisabled();
    if (ImGui::BeginListBox("##edits", ImVec2(-1, 6 * ImGui::GetTextLineHeightWithSpacing()))) {
      ImGuiListClipper clipper;
      clipper.Begin(n);
      while (clipper.Step())
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
          const Edit& e = scene.edits[size_t(i)];
          char label[96];
          std::snprintf(label, sizeof label, "%d: %s %s", i, opName(e.op), shapeName(e.shape));
          if (ImGui::Selectable(label, c.selectedEdit == i)) c.selectedEdit = i;
        }
      ImGui::EndListBox();
    }
    if (c.selectedEdit >= 0 && c.selectedEdit < n) {
      ImGui::PushID(c.selectedEdit);
      change.rebuild |= editWidgets(scene.edits[size_t(c.selectedEdit)]);
      ImGui::PopID();
    }
  }
  if (ImGui::CollapsingHeader("help")) {
    for (const char* line : kHelpLines) ImGui::BulletText("%s", line);
  }
  ImGui::Separator();
  ImGui::TextWrapped("H: hide   F: frame   R: reset camera   P: screenshot   V: vsync   "
                     "Ctrl+Z / Ctrl+Y: undo / redo   Ctrl+S: save");
  ImGui::End();
  return change;
}

}  // namespace bl::app::viewer
