// viewer_script.cpp — see viewer_script.h.
#include "viewer_script.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

namespace bl::app::viewer {

Result<std::vector<ScriptStep>> parseViewerScript(const std::string& text,
                                                  const std::string& name) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string frameText, action, argument, extra;
    if (!(words >> frameText)) continue;  // blank or a comment
    words >> action >> argument >> extra;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    ScriptStep s;
    char* end = nullptr;
    const long frame = std::strtol(frameText.c_str(), &end, 10);
    if (*end || frame < 1 || frame > 1000000)
      return Error{where + "expected a frame number 1..1000000, got '" + frameText + "'"};
    s.frame = int(frame);
    if (!steps.empty() && s.frame < steps.back().frame)
      return Error{where + "frame " + frameText + " comes after frame " +
                   std::to_string(steps.back().frame)};
    if (!extra.empty()) return Error{where + "unexpected '" + extra + "'"};
    auto index = [&]() -> std::optional<int> {
      char* e = nullptr;
      const long i = std::strtol(argument.c_str(), &e, 10);
      if (argument.empty() || *e || i < 0 || i > 1000000) return std::nullopt;
      return int(i);
    };
    auto noArgument = [&]() -> Status {
      if (!argument.empty()) return Error{where + action + " takes no argument"};
      return Ok{};
    };
    if (action == "add") {
      auto shape = shapeFromName(argument);
      if (!shape) return Error{where + "add needs a shape name, got '" + argument + "'"};
      s.kind = ScriptStep::Kind::Edit;
      s.action = EditAction::Add;
      s.shape = *shape;
    } else if (auto a = editActionFromName(action); a || action == "select") {
      auto i = index();
      if (!i) return Error{where + action + " needs an edit index, got '" + argument + "'"};
      s.kind = a ? ScriptStep::Kind::Edit : ScriptStep::Kind::Select;
      if (a) s.action = *a;
      s.index = *i;
    } else if (action == "view") {
      auto v = render::viewFromName(argument);
      if (!v) return Error{where + "view needs one of " + render::viewNames()};
      s.kind = ScriptStep::Kind::View;
      s.view = *v;
    } else {
      const std::pair<const char*, ScriptStep::Kind> plain[] = {
          {"undo", ScriptStep::Kind::Undo},
          {"redo", ScriptStep::Kind::Redo},
          {"save", ScriptStep::Kind::Save},
          {"collapse", ScriptStep::Kind::Collapse},
          {"expand", ScriptStep::Kind::Expand}};
      bool found = false;
      for (const auto& [word, kind] : plain)
        if (action == word) {
          if (Status ok = noArgument(); !ok) return ok.failure();
          s.kind = kind;
          found = true;
        }
      if (!found)
        return Error{where + "unknown action '" + action +
                     "' (add, remove, duplicate, up, down, select, undo, redo, save, view, "
                     "collapse, expand)"};
    }
    steps.push_back(s);
  }
  return steps;
}

Result<std::vector<ScriptStep>> loadViewerScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot read"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parseViewerScript(ss.str(), path);
}

}  // namespace bl::app::viewer
