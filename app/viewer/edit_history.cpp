// edit_history.cpp — see edit_history.h.
#include "edit_history.h"

#include <utility>

namespace bl::app::viewer {

namespace {

// Value equality (-0 == 0) of every field the scene file holds; here rather than as
// operator== in core/scene.h, which nearly every file includes.
bool sameEdit(const Edit& a, const Edit& b) {
  return a.shape == b.shape && a.op == b.op && a.params == b.params && a.position == b.position &&
         a.rotation == b.rotation && a.scale == b.scale && a.blend == b.blend && a.color == b.color;
}

}  // namespace

bool sameScene(const Scene& a, const Scene& b) {
  if (a.name != b.name || a.description != b.description || a.voxelSize != b.voxelSize ||
      a.edits.size() != b.edits.size() ||
      a.camera.has_value() != b.camera.has_value())
    return false;
  if (a.camera && (a.camera->eye != b.camera->eye || a.camera->target != b.camera->target ||
                   a.camera->fovDegrees != b.camera->fovDegrees))
    return false;
  for (size_t i = 0; i < a.edits.size(); ++i)
    if (!sameEdit(a.edits[i], b.edits[i])) return false;
  return true;
}

EditHistory::EditHistory(const Scene& scene, size_t limit)
    : m_current(scene), m_limit(limit < 1 ? 1 : limit) {}

void EditHistory::reset(const Scene& scene) {
  m_current = scene;
  m_undo.clear();
  m_redo.clear();
}

bool EditHistory::commit(const Scene& scene) {
  if (sameScene(scene, m_current)) return false;
  m_undo.push_back(std::exchange(m_current, scene));
  if (m_undo.size() > m_limit) m_undo.pop_front();
  m_redo.clear();
  return true;
}

std::optional<Scene> EditHistory::undo() {
  if (m_undo.empty()) return std::nullopt;
  m_redo.push_back(std::exchange(m_current, std::move(m_undo.back())));
  m_undo.pop_back();
  return m_current;
}

std::optional<Scene> EditHistory::redo() {
  if (m_redo.empty()) return std::nullopt;
  m_undo.push_back(std::exchange(m_current, std::move(m_redo.back())));
  m_redo.pop_back();
  return m_current;
}

}  // namespace bl::app::viewer
