// edit_list.cpp — see edit_list.h.
#include "edit_list.h"

#include <algorithm>
#include <utility>

namespace bl::app::viewer {

Edit defaultEdit(Shape shape) {
  Edit e;
  e.shape = shape;
  switch (shape) {
    case Shape::Sphere:
    case Shape::Octahedron:
      e.params = {0.25, 0, 0, 0};
      break;
    case Shape::Box:
      e.params = {0.2, 0.2, 0.2, 0};
      break;
    case Shape::BoxFrame:
      e.params = {0.2, 0.2, 0.2, 0.03};
      break;
    case Shape::Torus:
      e.params = {0.2, 0.07, 0, 0};
      break;
    case Shape::Capsule:
    case Shape::Cylinder:
      e.params = {0.15, 0.1, 0, 0};
      break;
    case Shape::Cone:
      e.params = {0.2, 0.15, 0, 0};
      break;
  }
  return e;
}

std::optional<int> applyEditAction(Scene& scene, EditAction action, int index, Shape shape) {
  auto& edits = scene.edits;
  const int n = int(edits.size());
  const bool inRange = index >= 0 && index < n;
  switch (action) {
    case EditAction::Add: {
      const int at = inRange ? index + 1 : n;
      edits.insert(edits.begin() + at, defaultEdit(shape));
      return at;
    }
    case EditAction::Remove:
      if (!inRange) return std::nullopt;
      edits.erase(edits.begin() + index);
      return n - 1 == 0 ? -1 : std::min(index, n - 2);
    case EditAction::Duplicate:
      if (!inRange) return std::nullopt;
      edits.insert(edits.begin() + index + 1, edits[size_t(index)]);
      return index + 1;
    case EditAction::MoveUp:
      if (!inRange || index == 0) return std::nullopt;
      std::swap(edits[size_t(index)], edits[size_t(index - 1)]);
      return index - 1;
    case EditAction::MoveDown:
      if (!inRange || index == n - 1) return std::nullopt;
      std::swap(edits[size_t(index)], edits[size_t(index + 1)]);
      return index + 1;
  }
  return std::nullopt;
}

std::optional<EditAction> editActionFromName(const std::string& name) {
  if (name == "add") return EditAction::Add;
  if (name == "remove") return EditAction::Remove;
  if (name == "duplicate") return EditAction::Duplicate;
  if (name == "up") return EditAction::MoveUp;
  if (name == "down") return EditAction::MoveDown;
  return std::nullopt;
}

}  // namespace bl::app::viewer
