// The viewer's edit list outside ImGui (app/viewer/edit_list.h, edit_history.h): add, remove,
// duplicate and reorder on a Scene, undo / redo of whole steps, and what the viewer saves (a
// scene changed by every action) reads back equal.
#include <gtest/gtest.h>

#include "app/viewer/edit_history.h"
#include "app/viewer/edit_list.h"
#include "app/viewer/viewer_script.h"
#include "core/scene_json.h"

using namespace bl;
using namespace bl::app::viewer;

namespace {

Scene threeEdits() {
  Scene s;
  for (int i = 0; i < 3; ++i) {
    Edit e = defaultEdit(Shape::Sphere);
    e.position = {double(i), 0, 0};
    s.edits.push_back(e);
  }
  return s;
}

double x(const Scene& s, size_t i) {
  return s.edits[i].position[0];
}

}  // namespace

TEST(EditList, DefaultEditsOfEveryShapeAreValid) {
  for (uint32_t i = 0; i < kShapeCount; ++i) {
    Scene s;
    s.edits.push_back(defaultEdit(Shape(i)));
    EXPECT_TRUE(validateScene(s, "t.json").ok()) << shapeName(Shape(i));
    EXPECT_EQ(s.edits[0].op, Op::Union);
  }
}

TEST(EditList, AddInsertsAfterTheSelectionOrAtTheEnd) {
  Scene s = threeEdits();
  EXPECT_EQ(applyEditAction(s, EditAction::Add, 0, Shape::Box), 1);
  ASSERT_EQ(s.edits.size(), 4u);
  EXPECT_EQ(s.edits[1].shape, Shape::Box);
  EXPECT_EQ(applyEditAction(s, EditAction::Add, -1, Shape::Torus), 4);
  EXPECT_EQ(s.edits[4].shape, Shape::Torus);
  Scene empty;
  EXPECT_EQ(applyEditAction(empty, EditAction::Add, -1, Shape::Cone), 0);
  EXPECT_EQ(empty.edits.size(), 1u);
}

TEST(EditList, RemoveDuplicateAndMove) {
  Scene s = threeEdits();
  EXPECT_EQ(applyEditAction(s, EditAction::Remove, 1), 1);
  ASSERT_EQ(s.edits.size(), 2u);
  EXPECT_EQ(x(s, 0), 0);
  EXPECT_EQ(x(s, 1), 2);
  EXPECT_EQ(applyEditAction(s, EditAction::Remove, 1), 0);   // the last: the one before it
  EXPECT_EQ(applyEditAction(s, EditAction::Remove, 0), -1);  // none left
  EXPECT_TRUE(s.edits.empty());
  EXPECT_EQ(applyEditAction(s, EditAction::Remove, 0), std::nullopt);

  s = threeEdits();
  EXPECT_EQ(applyEditAction(s, EditAction::Duplicate, 2), 3);
  ASSERT_EQ(s.edits.size(), 4u);
  EXPECT_EQ(x(s, 3), 2);
  EXPECT_EQ(applyEditAction(s, EditAction::Duplicate, 4), std::nullopt);

  s = threeEdits();
  EXPECT_EQ(applyEditAction(s, EditAction::MoveUp, 0), std::nullopt);
  EXPECT_EQ(applyEditAction(s, EditAction::MoveDown, 2), std::nullopt);
  EXPECT_TRUE(sameScene(s, threeEdits()));
  EXPECT_EQ(applyEditAction(s, EditAction::MoveUp, 2), 1);
  EXPECT_EQ(x(s, 1), 2);
  EXPECT_EQ(x(s, 2), 1);
  EXPECT_EQ(applyEditAction(s, EditAction::MoveDown, 0), 1);
  EXPECT_EQ(x(s, 0), 2);
  EXPECT_EQ(x(s, 1), 0);
}

TEST(EditList, ActionNames) {
  EXPECT_EQ(editActionFromName("add"), EditAction::Add);
  EXPECT_EQ(editActionFromName("remove"), EditAction::Remove);
  EXPECT_EQ(editActionFromName("duplicate"), EditAction::Duplicate);
  EXPECT_EQ(editActionFromName("up"), EditAction::MoveUp);
  EXPECT_EQ(editActionFromName("down"), EditAction::MoveDown);
  EXPECT_EQ(editActionFromName("delete"), std::nullopt);
}

TEST(EditHistory, UndoAndRedoWalkTheCommittedStates) {
  Scene s = threeEdits();
  EditHistory h(s);
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.commit(s)) << "an unchanged scene is no step";
  applyEditAction(s, EditAction::Remove, 0);
  EXPECT_TRUE(h.commit(s));
  s.edits[0].blend = 0.1;  // a widget gesture
  EXPECT_TRUE(h.commit(s));
  EXPECT_EQ(h.undoCount(), 2u);

  auto a = h.undo();
  ASSERT_TRUE(a);
  EXPECT_EQ(a->edits.size(), 2u);
  EXPECT_EQ(a->edits[0].blend, 0);
  auto b = h.undo();
  ASSERT_TRUE(b);
  EXPECT_TRUE(sameScene(*b, threeEdits()));
  EXPECT_FALSE(h.undo());
  EXPECT_EQ(h.redoCount(), 2u);

  auto c = h.redo();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->edits.size(), 2u);
  EXPECT_EQ(c->edits[0].blend, 0);
  // A new change after an undo drops the redo steps.
  Scene d = *c;
  d.edits[1].scale = 2;
  EXPECT_TRUE(h.commit(d));
  EXPECT_FALSE(h.canRedo());
  EXPECT_TRUE(sameScene(h.current(), d));
}

TEST(EditHistory, ResetForgetsAndTheLimitDropsTheOldest) {
  Scene s = threeEdits();
  EditHistory h(s, 3);
  for (int i = 0; i < 5; ++i) {
    s.edits[0].scale = 1.0 + i;
    h.commit(s);
  }
  EXPECT_EQ(h.undoCount(), 3u);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.current().edits[0].scale, 2.0);  // the states before it are gone
  h.reset(threeEdits());
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
}

TEST(EditHistory, SameSceneComparesEveryField) {
  const Scene a = threeEdits();
  auto differs = [&](auto change) {
    Scene b = a;
    change(b);
    return !sameScene(a, b);
  };
  EXPECT_TRUE(differs([](Scene& s) { s.voxelSize = 0.03; }));
  EXPECT_TRUE(differs([](Scene& s) { s.camera = Camera{}; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].shape = Shape::Box; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].op = Op::Subtract; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].params[3] = 0.01; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].position[2] = 0.5; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].rotation = quatFromEulerDegrees(0, 90, 0); }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].scale = 0.5; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].blend = 0.05; }));
  EXPECT_TRUE(differs([](Scene& s) { s.edits[1].color[1] = 0.5f; }));
  EXPECT_FALSE(differs([](Scene&) {}));
}

// What the viewer's save writes (sceneToJson of the edited scene) parses back to the same
// scene, every field: shapes added by the panel, ops, smooth radii, colours, rotation, camera.
TEST(EditHistory, AnEditedSceneSavesAndReadsBack) {
  Scene s = threeEdits();
  s.voxelSize = 0.015;
  s.camera = Camera{.eye = {1, 2, 3}, .target = {0, 0.1, 0}, .fovDegrees = 50};
  for (uint32_t i = 0; i < kShapeCount; ++i) applyEditAction(s, EditAction::Add, -1, Shape(i));
  applyEditAction(s, EditAction::Duplicate, 4);
  applyEditAction(s, EditAction::MoveUp, 4);
  applyEditAction(s, EditAction::Remove, 0);
  s.edits[2].op = Op::Subtract;
  s.edits[2].blend = 0.07;
  s.edits[3].op = Op::Intersect;
  s.edits[3].color = {0.25f, 0.5f, 1.0f};
  s.edits[5].rotation = quatFromEulerDegrees(10, 20, 30);
  s.edits[6].scale = 1.5;
  ASSERT_TRUE(validateScene(s, "t.json").ok());
  const std::string text = sceneToJson(s);
  auto back = parseScene(text, "t.json");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_TRUE(sameScene(s, *back));
  EXPECT_EQ(sceneToJson(*back), text);
}

TEST(ViewerScript, ParsesEveryAction) {
  auto s = parseViewerScript(
      "# a comment\n"
      "1 add torus\n"
      "\n"
      "1 remove 0   # trailing comment\n"
      "2 duplicate 1\n2 up 1\n2 down 0\n3 select 2\n4 undo\n4 redo\n5 save\n6 view edits\n"
      "7 collapse\n8 expand\n",
      "s.txt");
  ASSERT_TRUE(s.ok()) << s.error();
  ASSERT_EQ(s->size(), 12u);
  using K = ScriptStep::Kind;
  EXPECT_EQ((*s)[0].kind, K::Edit);
  EXPECT_EQ((*s)[0].action, EditAction::Add);
  EXPECT_EQ((*s)[0].shape, Shape::Torus);
  EXPECT_EQ((*s)[1].action, EditAction::Remove);
  EXPECT_EQ((*s)[1].index, 0);
  EXPECT_EQ((*s)[1].frame, 1);
  EXPECT_EQ((*s)[2].action, EditAction::Duplicate);
  EXPECT_EQ((*s)[3].action, EditAction::MoveUp);
  EXPECT_EQ((*s)[4].action, EditAction::MoveDown);
  EXPECT_EQ((*s)[5].kind, K::Select);
  EXPECT_EQ((*s)[5].index, 2);
  EXPECT_EQ((*s)[6].kind, K::Undo);
  EXPECT_EQ((*s)[7].kind, K::Redo);
  EXPECT_EQ((*s)[8].kind, K::Save);
  EXPECT_EQ((*s)[9].kind, K::View);
  EXPECT_EQ((*s)[9].view, render::View::Edits);
  EXPECT_EQ((*s)[10].kind, K::Collapse);
  EXPECT_EQ((*s)[11].kind, K::Expand);
  EXPECT_EQ((*s)[11].frame, 8);
}

TEST(ViewerScript, ErrorsNameTheLine) {
  auto expectError = [](const std::string& text, const std::string& message) {
    auto s = parseViewerScript(text, "s.txt");
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.error().find(message), std::string::npos) << s.error();
  };
  expectError("1 add\n", "s.txt:1: add needs a shape name");
  expectError("1 add blob\n", "add needs a shape name, got 'blob'");
  expectError("\n0 undo\n", "s.txt:2: expected a frame number");
  expectError("x undo\n", "expected a frame number");
  expectError("2 undo\n1 undo\n", "s.txt:2: frame 1 comes after frame 2");
  expectError("1 remove\n", "remove needs an edit index");
  expectError("1 remove -1\n", "remove needs an edit index");
  expectError("1 undo 3\n", "undo takes no argument");
  expectError("1 view sideways\n", "view needs one of");
  expectError("1 jump\n", "unknown action 'jump'");
  expectError("1 remove 1 2\n", "unexpected '2'");
}
