// edit_history.h — undo and redo of the viewer's panel edits: whole-scene snapshots (a scene is
// at most kMaxEdits small structs), outside ImGui so that it is unit tested
// (tests/test_edit_history.cpp). The panel changes the scene live while a widget is dragged and
// commits once the gesture ends (or at once for a button): one undo step per gesture.
#pragma once
#include <cstddef>
#include <deque>
#include <optional>

#include "core/scene.h"

namespace bl::app::viewer {

// Every field of the scene file equal (doubles by value: -0 == 0).
bool sameScene(const Scene& a, const Scene& b);

class EditHistory {
 public:
  static constexpr size_t kDefaultLimit = 200;  // undo steps kept; the oldest go first
  explicit EditHistory(const Scene& scene = {}, size_t limit = kDefaultLimit);

  // A new document (a file opened or reloaded): no undo, no redo.
  void reset(const Scene& scene);
  // `scene` is the new state: the previous one becomes an undo step and redo is cleared.
  // False (nothing recorded) when `scene` equals the committed state.
  bool commit(const Scene& scene);
  // The state to show after undoing / redoing one step; nullopt when there is none.
  std::optional<Scene> undo();
  std::optional<Scene> redo();

  bool canUndo() const { return !m_undo.empty(); }
  bool canRedo() const { return !m_redo.empty(); }
  size_t undoCount() const { return m_undo.size(); }
  size_t redoCount() const { return m_redo.size(); }
  const Scene& current() const { return m_current; }

 private:
  Scene m_current;
  std::deque<Scene> m_undo, m_redo;  // back: the most recent
  size_t m_limit;
};

}  // namespace bl::app::viewer
