// edit_list.h — the viewer's edit-list operations (add, remove, duplicate, move up/down), on a
// Scene, outside ImGui: the panel's buttons and the viewer's --script call the same functions,
// and the unit tests call them directly (tests/test_edit_history.cpp).
#pragma once
#include <optional>
#include <string>

#include "core/scene.h"

namespace bl::app::viewer {

// A new edit of `shape` at the origin, union, with parameters that make a shape about 0.5 world
// units across (sphere radius 0.25, box half extents 0.2, ...: docs/VIEWER.md), valid for
// validateScene.
Edit defaultEdit(Shape shape);

enum class EditAction { Add, Remove, Duplicate, MoveUp, MoveDown };

// Applies `action` to `scene` at edit `index` (Add: inserts defaultEdit(shape) after `index`,
// or at the end when index is out of range; the others need 0 <= index < edits.size()).
// Returns the index of the edit to select afterwards (-1: none), or nullopt when the action
// does not apply (index out of range, moving the first edit up or the last down, removing from
// an empty list): the scene is then unchanged.
std::optional<int> applyEditAction(Scene& scene, EditAction action, int index,
                                   Shape shape = Shape::Sphere);

// "add", "remove", "duplicate", "up", "down" (the --script words).
std::optional<EditAction> editActionFromName(const std::string& name);

}  // namespace bl::app::viewer
