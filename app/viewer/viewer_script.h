// viewer_script.h — `view --script FILE`: panel actions at given frames, for tests and demos
// (the viewer applies each through the same functions as the panel's buttons: edit_list.h,
// edit_history.h, the save). One action a line, `FRAME ACTION [ARGUMENT]`, FRAME 1-based (the
// action runs before that frame is built and drawn); '#' starts a comment:
//   3 add torus       add an edit of that shape (after the selected one, or at the end)
//   3 remove 0        remove / duplicate / move edit 0 up / down (also: select 2)
//   4 undo            undo / redo one step
//   5 save            save the scene (as Ctrl+S: to --save-to, else the opened file)
//   5 view steps      show a debug view (render --view's names)
//   6 collapse        collapse / expand the panel (the viewport takes the whole window)
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/render/shading.h"
#include "core/result.h"
#include "core/scene.h"
#include "edit_list.h"

namespace bl::app::viewer {

struct ScriptStep {
  enum class Kind { Edit, Select, Undo, Redo, Save, View, Collapse, Expand } kind = Kind::Undo;
  int frame = 1;
  EditAction action = EditAction::Add;  // Kind::Edit
  int index = -1;                       // Edit (not Add), Select: the edit
  Shape shape = Shape::Sphere;          // Edit with Add
  render::View view = render::View::Shaded;
};

// Parses a script's text; errors are "<name>:<line>: <reason>". Steps come out in file order
// (frames must not decrease).
Result<std::vector<ScriptStep>> parseViewerScript(const std::string& text, const std::string& name);
Result<std::vector<ScriptStep>> loadViewerScript(const std::string& path);

}  // namespace bl::app::viewer
