// test_viewer.cpp — `bricklayer view` under Xvfb: 30 frames with validation on, the window's
// screenshot against `bricklayer render --backend vulkan` of the same camera, --animate
// (frames differ, clean exit), the side panel beside the viewport, and the edit list driven by
// --script (add, remove, undo, redo, save) against `render` of the expected scenes. Starts its
// own Xvfb on the first free display from :97.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

namespace {

const std::string kCli = BL_CLI_PATH;
const std::string kScene = std::string(BL_SOURCE_DIR) + "/scenes/default.json";
const std::string kOut = BL_TEST_OUT_DIR;

bool exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

// One Xvfb for the whole test program.
class XvfbEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    for (int n = 97; n < 130; ++n) {
      if (exists("/tmp/.X" + std::to_string(n) + "-lock") ||
          exists("/tmp/.X11-unix/X" + std::to_string(n)))
        continue;
      m_display = std::string(1, ':').append(std::to_string(n));  // (GCC 12 -Wrestrict on ":" + s)
      break;
    }
    ASSERT_FALSE(m_display.empty()) << "no free X display number in :97..:129";
    m_pid = fork();
    ASSERT_GE(m_pid, 0);
    if (m_pid == 0) {
      std::freopen("/dev/null", "w", stderr);
      execlp("Xvfb", "Xvfb", m_display.c_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp",
             static_cast<char*>(nullptr));
      _exit(127);
    }
    const std::string socket = "/tmp/.X11-unix/X" + m_display.substr(1);
    for (int i = 0; i < 100 && !exists(socket); ++i) {
      int status = 0;
      if (waitpid(m_pid, &status, WNOHANG) == m_pid) {
        m_pid = -1;
        FAIL() << "Xvfb " << m_display << " exited at once (is xvfb installed? ci/install.sh)";
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(exists(socket)) << "Xvfb " << m_display << " did not start within 5 s";
  }
  void TearDown() override {
    if (m_pid > 0) {
      kill(m_pid, SIGTERM);
      waitpid(m_pid, nullptr, 0);
    }
  }
  static std::string display() { return m_display; }

 private:
  static inline std::string m_display;
  pid_t m_pid = -1;
};

struct CliRun {
  int exitCode = -1;
  std::string output;  // stdout + stderr
};

CliRun run(const std::string& args, const std::string& env) {
  const std::string log = kOut + "/viewer_test.log";
  const std::string cmd = env + " " + kCli + " " + args + " >" + log + " 2>&1";
  CliRun r;
  const int status = std::system(cmd.c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  return r;
}

CliRun view(const std::string& args) {
  return run("view " + kScene + " " + args, "DISPLAY=" + XvfbEnvironment::display());
}

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> rgba;
};

Png readPng(const std::string& path) {
  Png p;
  int n = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.w, &p.h, &n, 4);
  if (!data) return p;
  p.rgba.assign(data, data + size_t(p.w) * size_t(p.h) * 4);
  stbi_image_free(data);
  return p;
}

// Pixels whose R, G and B all lie within `tolerance` of the other image's.
double fractionClose(const Png& a, const Png& b, int tolerance) {
  size_t close = 0, n = size_t(a.w) * size_t(a.h);
  for (size_t i = 0; i < n; ++i) {
    bool ok = true;
    for (size_t c = 0; c < 3; ++c)
      ok = ok && std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])) <= tolerance;
    close += ok;
  }
  return n ? double(close) / double(n) : 0;
}

TEST(Viewer, NoDisplayIsAClearError) {
  CliRun r = run("view " + kScene, "env -u DISPLAY -u WAYLAND_DISPLAY");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bricklayer view: no display (DISPLAY is not set); use 'bricklayer "
                          "render' for images"),
            std::string::npos)
      << r.output;
}

TEST(Viewer, NoVulkanDriverIsAClearError) {
  CliRun r = run("view " + kScene + " --frames 1", "DISPLAY=" + XvfbEnvironment::display() +
                                                       " VK_DRIVER_FILES=/nonexistent/icd.json");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bricklayer view: no Vulkan driver can present to this display"),
            std::string::npos)
      << r.output;
}

TEST(Viewer, ScreenshotMatchesRender) {
  const std::string shot = kOut + "/viewer_shot.png", ref = kOut + "/viewer_ref.png";
  std::remove(shot.c_str());
  std::remove(ref.c_str());
  CliRun v =
      view("--frames 30 --screenshot " + shot + " --width 320 --height 240 --no-ui --validation");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_EQ(v.output.find("vulkan error"), std::string::npos) << v.output;
  CliRun r =
      run("render " + kScene + " --backend vulkan --width 320 --height 240 --out " + ref, "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Png a = readPng(shot), b = readPng(ref);
  ASSERT_EQ(a.w, 320);
  ASSERT_EQ(a.h, 240);
  ASSERT_EQ(b.w, 320);
  ASSERT_EQ(b.h, 240);
  EXPECT_GE(fractionClose(a, b, 2), 0.99);
}

// Every trace path the device has, in the viewer: the same picture as `render` on that path
// (the default above is compute on lavapipe; these force each one).
TEST(Viewer, EveryTracePathMatchesRender) {
  for (const char* path : {"rayquery", "pipeline", "compute"}) {
    SCOPED_TRACE(path);
    const std::string shot = kOut + "/viewer_" + path + ".png",
                      ref = kOut + "/viewer_" + path + "_ref.png";
    std::remove(shot.c_str());
    std::remove(ref.c_str());
    CliRun v = view("--frames 2 --screenshot " + shot + " --width 160 --height 120 --no-ui " +
                    "--validation --trace " + path);
    ASSERT_EQ(v.exitCode, 0) << v.output;
    EXPECT_EQ(v.output.find("vulkan error"), std::string::npos) << v.output;
    CliRun r = run("render " + kScene + " --backend vulkan --width 160 --height 120 --trace " +
                       path + " --out " + ref,
                   "");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Png a = readPng(shot), b = readPng(ref);
    ASSERT_EQ(a.w, 160);
    ASSERT_EQ(b.w, 160);
    EXPECT_GE(fractionClose(a, b, 2), 0.99);
  }
}

// The swapchain is recreated when the window changes size; the image then matches a render at
// the new size.
TEST(Viewer, ResizeRecreatesTheSwapchain) {
  const std::string shot = kOut + "/viewer_resized.png", ref = kOut + "/viewer_resized_ref.png";
  std::remove(shot.c_str());
  std::remove(ref.c_str());
  CliRun v =
      view("--frames 4 --screenshot " + shot +
           " --width 320 --height 240 --resize-at 2:200x150 --vsync off --no-ui --validation");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_EQ(v.output.find("vulkan error"), std::string::npos) << v.output;
  CliRun r =
      run("render " + kScene + " --backend vulkan --width 200 --height 150 --out " + ref, "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Png a = readPng(shot), b = readPng(ref);
  ASSERT_EQ(a.w, 200);
  ASSERT_EQ(a.h, 150);
  ASSERT_EQ(b.w, 200);
  EXPECT_GE(fractionClose(a, b, 2), 0.99);
}

TEST(Viewer, AnimatedFramesDiffer) {
  const std::string f2 = kOut + "/viewer_anim2.png", f10 = kOut + "/viewer_anim10.png";
  std::remove(f2.c_str());
  std::remove(f10.c_str());
  CliRun v =
      view("--animate --frames 10 --screenshot " + f10 + " --screenshot-frame 2 --screenshot-at " +
           f2 + " --width 160 --height 120 --validation");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_EQ(v.output.find("vulkan error"), std::string::npos) << v.output;
  Png a = readPng(f2), b = readPng(f10);
  ASSERT_EQ(a.w, 160);
  ASSERT_EQ(b.w, 160);
  EXPECT_LT(fractionClose(a, b, 2), 0.99) << "frame 2 and frame 10 of --animate look the same";
}

// Fraction of close pixels inside the rectangle [x0, x1) x [y0, y1).
double fractionCloseIn(const Png& a, const Png& b, int x0, int y0, int x1, int y1, int tolerance) {
  size_t close = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) {
      const size_t i = (size_t(y) * size_t(a.w) + size_t(x)) * 4;
      bool ok = true;
      for (size_t c = 0; c < 3; ++c)
        ok = ok && std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) <= tolerance;
      close += ok;
    }
  return n ? double(close) / double(n) : 0;
}

// --vsync on presents FIFO; off, a mode without vsync (lavapipe's X11 surface offers MAILBOX).
TEST(Viewer, VsyncOffPresentsWithoutVsync) {
  CliRun on =
      view("--frames 2 --width 96 --height 64 --no-ui --print-stats --vsync on --validation");
  ASSERT_EQ(on.exitCode, 0) << on.output;
  EXPECT_NE(on.output.find("frame 2: "), std::string::npos) << on.output;
  EXPECT_NE(on.output.find("present fifo"), std::string::npos) << on.output;
  CliRun off =
      view("--frames 2 --width 96 --height 64 --no-ui --print-stats --vsync off --validation");
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("present fifo"), std::string::npos) << off.output;
  EXPECT_TRUE(off.output.find("present mailbox") != std::string::npos ||
              off.output.find("present immediate") != std::string::npos)
      << off.output;
}

// Fraction of close pixels of `a`'s rectangle [x0, x0 + b.w) x [y0, y1) against `b`'s
// [0, b.w) x [y0, y1): the viewer's viewport (the top-left b.w columns of its screenshot)
// against a render of that size.
double fractionCloseCrop(const Png& a, const Png& b, int y0, int y1, int tolerance) {
  size_t close = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < b.w; ++x, ++n) {
      const size_t i = (size_t(y) * size_t(a.w) + size_t(x)) * 4;
      const size_t j = (size_t(y) * size_t(b.w) + size_t(x)) * 4;
      bool ok = true;
      for (size_t c = 0; c < 3; ++c)
        ok = ok && std::abs(int(a.rgba[i + c]) - int(b.rgba[j + c])) <= tolerance;
      close += ok;
    }
  return n ? double(close) / double(n) : 0;
}

// The viewport of the last "--print-stats" line: "... viewport WxH".
bool lastViewport(const std::string& output, int& w, int& h) {
  const size_t at = output.rfind("viewport ");
  return at != std::string::npos &&
         std::sscanf(output.c_str() + at, "viewport %dx%d", &w, &h) == 2;
}

// The panel is a side panel along the window's right edge that hides none of the model: the
// render viewport is the window less the panel, traced at the viewport's size (the camera's
// aspect follows it) into the window's left columns. So the screenshot (the whole window) is
// cropped to the viewport, printed by --print-stats, and compared with `render` at that size.
TEST(Viewer, PanelSitsBesideTheRender) {
  const std::string withUi = kOut + "/viewer_panel.png", ref = kOut + "/viewer_panel_ref.png";
  std::remove(withUi.c_str());
  std::remove(ref.c_str());
  CliRun a = view("--frames 3 --screenshot " + withUi +
                  " --width 640 --height 360 --print-stats --validation");
  ASSERT_EQ(a.exitCode, 0) << a.output;
  int vw = 0, vh = 0;
  ASSERT_TRUE(lastViewport(a.output, vw, vh)) << a.output;
  EXPECT_EQ(vh, 360);
  EXPECT_LT(vw, 640 - 200) << "no room for the panel";
  EXPECT_GE(vw, 640 * 4 / 10) << "the panel takes more than 60% of the window";
  CliRun r = run("render " + kScene + " --backend vulkan --width " + std::to_string(vw) +
                     " --height 360 --out " + ref,
                 "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Png p = readPng(withUi), q = readPng(ref);
  ASSERT_EQ(p.w, 640);
  ASSERT_EQ(p.h, 360);
  ASSERT_EQ(q.w, vw);
  EXPECT_GE(fractionCloseCrop(p, q, 0, 360, 2), 0.99) << "the viewport is not the render";
  // The panel's columns are the panel: not the render's sky continued.
  Png full = readPng(withUi);
  CliRun b = run("render " + kScene + " --backend vulkan --width 640 --height 360 --out " + ref,
                 "");
  ASSERT_EQ(b.exitCode, 0) << b.output;
  Png whole = readPng(ref);
  EXPECT_LT(fractionCloseIn(full, whole, vw + 20, 40, 630, 350, 2), 0.5) << "no panel at the right";
}

// Collapsed (--script: as its title bar's arrow), the panel is a title bar in the top-right
// corner and the viewport is the whole window: below the title bar the window is the render.
TEST(Viewer, CollapsedPanelLeavesTheWholeWindow) {
  const std::string script = kOut + "/viewer_collapse.txt", shot = kOut + "/viewer_collapsed.png",
                    ref = kOut + "/viewer_collapsed_ref.png";
  std::ofstream(script) << "1 collapse\n";
  std::remove(shot.c_str());
  CliRun a = view("--frames 3 --screenshot " + shot + " --width 320 --height 240 --print-stats " +
                  "--validation --script " + script);
  ASSERT_EQ(a.exitCode, 0) << a.output;
  int vw = 0, vh = 0;
  ASSERT_TRUE(lastViewport(a.output, vw, vh)) << a.output;
  EXPECT_EQ(vw, 320);
  CliRun r =
      run("render " + kScene + " --backend vulkan --width 320 --height 240 --out " + ref, "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Png p = readPng(shot), q = readPng(ref);
  ASSERT_EQ(p.w, 320);
  ASSERT_EQ(q.w, 320);
  // Rows 0..29: the title bar (ImGui's default font: 13 px + padding) at the right.
  EXPECT_GE(fractionCloseCrop(p, q, 30, 240, 2), 0.99);
}

namespace {

// Two edits, a camera: what --script edits in the tests below (the colours tell them apart).
const char* kTwoEdits = R"({ "bricklayer": 1, "voxel_size": 0.02,
  "camera": { "eye": [0, 0.8, 3], "target": [0, 0, 0], "fov": 40 },
  "edits": [
    { "shape": "sphere", "radius": 0.3, "position": [-0.6, 0, 0] },
    { "shape": "box", "half_extents": [0.25, 0.25, 0.25], "position": [0.6, 0, 0],
      "color": [0.2, 0.5, 0.9] } ] }
)";
// kTwoEdits after "remove 0" then "add torus" (app/viewer/edit_list.cpp defaultEdit: major 0.2,
// minor 0.07, at the origin, appended after the selection: the box).
const char* kBoxAndTorus = R"({ "bricklayer": 1, "voxel_size": 0.02,
  "camera": { "eye": [0, 0.8, 3], "target": [0, 0, 0], "fov": 40 },
  "edits": [
    { "shape": "box", "half_extents": [0.25, 0.25, 0.25], "position": [0.6, 0, 0],
      "color": [0.2, 0.5, 0.9] },
    { "shape": "torus", "major_radius": 0.2, "minor_radius": 0.07 } ] }
)";
const char* kBoxOnly = R"({ "bricklayer": 1, "voxel_size": 0.02,
  "camera": { "eye": [0, 0.8, 3], "target": [0, 0, 0], "fov": 40 },
  "edits": [
    { "shape": "box", "half_extents": [0.25, 0.25, 0.25], "position": [0.6, 0, 0],
      "color": [0.2, 0.5, 0.9] } ] }
)";

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = kOut + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// `render` of `scene` at w x h into `out`; false (with the output in `log`) on failure.
bool renderScene(const std::string& scene, int w, int h, const std::string& out,
                 std::string& log) {
  CliRun r = run("render " + scene + " --backend vulkan --width " + std::to_string(w) +
                     " --height " + std::to_string(h) + " --out " + out,
                 "");
  log = r.output;
  return r.exitCode == 0;
}

}  // namespace

// Remove and add through --script (the functions the panel's buttons call), then save to
// --save-to: the window shows `render` of the expected scene, and the saved file renders the
// same (it is the scene the parser reads).
TEST(Viewer, AddAndRemoveMatchRenderAndSaveRoundTrips) {
  const std::string scene = writeFile("viewer_edit.json", kTwoEdits);
  const std::string expected = writeFile("viewer_edit_expected.json", kBoxAndTorus);
  const std::string script = writeFile("viewer_edit.txt",
                                       "# select the box after the removal, add after it\n"
                                       "2 remove 0\n2 add torus\n3 save\n");
  const std::string saved = kOut + "/viewer_edit_saved.json", shot = kOut + "/viewer_edit.png",
                    ref = kOut + "/viewer_edit_ref.png", savedRef = kOut + "/viewer_edit_saved.png";
  for (const std::string& f : {saved, shot, ref, savedRef}) std::remove(f.c_str());
  CliRun v = run("view " + scene + " --frames 4 --no-ui --width 200 --height 150 --validation " +
                     "--script " + script + " --save-to " + saved + " --screenshot " + shot,
                 "DISPLAY=" + XvfbEnvironment::display());
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_NE(v.output.find("bricklayer view: saved " + saved + " (2 edits)"), std::string::npos)
      << v.output;
  std::string log;
  ASSERT_TRUE(renderScene(expected, 200, 150, ref, log)) << log;
  Png a = readPng(shot), b = readPng(ref);
  ASSERT_EQ(a.w, 200);
  ASSERT_EQ(b.w, 200);
  EXPECT_GE(fractionClose(a, b, 2), 0.99) << "the edited scene is not the expected one";

  ASSERT_TRUE(renderScene(saved, 200, 150, savedRef, log)) << "the saved scene: " << log;
  Png c = readPng(savedRef);
  ASSERT_EQ(c.w, 200);
  EXPECT_GE(fractionClose(b, c, 0), 0.999) << "the saved scene renders differently";
  std::ifstream in(saved);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\"torus\""), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find("\"sphere\""), std::string::npos) << text.str();
}

// Undo and redo through --script: after "remove 0" and "undo" the window shows the scene as
// loaded, after "redo" the scene without edit 0; saving over the opened file (no --save-to)
// is not taken for a change on disk (no reload message) and the file reads back.
TEST(Viewer, UndoRedoAndSaveToTheOpenedFile) {
  const std::string scene = writeFile("viewer_undo.json", kTwoEdits);
  const std::string boxOnly = writeFile("viewer_undo_box.json", kBoxOnly);
  const std::string script =
      writeFile("viewer_undo.txt", "2 remove 0\n3 undo\n4 redo\n4 save\n");
  const std::string undone = kOut + "/viewer_undone.png", redone = kOut + "/viewer_redone.png",
                    refA = kOut + "/viewer_undo_ref_a.png", refB = kOut + "/viewer_undo_ref_b.png";
  for (const std::string& f : {undone, redone, refA, refB}) std::remove(f.c_str());
  std::string log;
  // Before the viewer overwrites it.
  ASSERT_TRUE(renderScene(scene, 160, 120, refA, log)) << log;
  ASSERT_TRUE(renderScene(boxOnly, 160, 120, refB, log)) << log;
  CliRun v = run("view " + scene + " --frames 6 --no-ui --width 160 --height 120 --validation " +
                     "--script " + script + " --screenshot-frame 3 --screenshot-at " + undone +
                     " --screenshot " + redone,
                 "DISPLAY=" + XvfbEnvironment::display());
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_NE(v.output.find("saved " + scene + " (1 edits)"), std::string::npos) << v.output;
  EXPECT_EQ(v.output.find("reload"), std::string::npos) << v.output;
  Png u = readPng(undone), r = readPng(redone), a = readPng(refA), b = readPng(refB);
  ASSERT_EQ(u.w, 160);
  ASSERT_EQ(r.w, 160);
  ASSERT_EQ(a.w, 160);
  ASSERT_EQ(b.w, 160);
  EXPECT_GE(fractionClose(u, a, 2), 0.99) << "undo did not restore the scene";
  EXPECT_GE(fractionClose(r, b, 2), 0.99) << "redo did not remove edit 0 again";
  const std::string savedRender = kOut + "/viewer_undo_saved.png";
  ASSERT_TRUE(renderScene(scene, 160, 120, savedRender, log)) << log;
  EXPECT_GE(fractionClose(readPng(savedRender), b, 0), 0.999) << "the saved file";
}

// --frames N prints its progress on stderr (about once a second, and at the last frame).
TEST(Viewer, FramesPrintProgress) {
  CliRun v = view("--frames 3 --width 96 --height 64 --no-ui");
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_NE(v.output.find("bricklayer view: frame 3/3 ("), std::string::npos) << v.output;
}

// A bad --script is one error line naming the file and line, before any window opens.
TEST(Viewer, BadScriptIsAClearError) {
  const std::string script = writeFile("viewer_bad.txt", "1 add\n");
  CliRun v = view("--frames 1 --script " + script);
  EXPECT_EQ(v.exitCode, 2) << v.output;
  EXPECT_NE(v.output.find(script + ":1: add needs a shape name"), std::string::npos) << v.output;
}

// The scene file changes while the viewer runs: a bad file is reported and the scene stays; a
// good one is built and shown (the brick count changes).
TEST(Viewer, ReloadsTheSceneWhenItsFileChanges) {
  const std::string scene = kOut + "/viewer_reload.json";
  {
    std::ifstream in(kScene);
    std::ofstream out(scene);
    out << in.rdbuf();
  }
  const std::string cmd =
      "DISPLAY=" + XvfbEnvironment::display() + " " + kCli + " view " + scene +
      " --frames 400 --width 96 --height 64 --no-ui --print-stats --validation 2>&1";
  std::FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char line[1024];
  long firstBricks = -1, lastBricks = -1;
  bool wroteBad = false, wroteGood = false, sawError = false;
  while (std::fgets(line, sizeof line, p)) {
    output += line;
    long bricks = -1;
    if (std::sscanf(line, "bricklayer view: frame %*d: %ld bricks", &bricks) == 1) {
      if (firstBricks < 0) firstBricks = bricks;
      lastBricks = bricks;
    }
    if (!wroteBad && firstBricks >= 0) {
      std::ofstream(scene) << "{ \"bricklayer\": 1, \"edits\": [ { \"shape\": \"sphere\" } ] }\n";
      wroteBad = true;
    }
    if (std::string(line).find("reload failed: " + scene) != std::string::npos) sawError = true;
    if (sawError && !wroteGood) {
      std::ofstream(scene)
          << "{ \"bricklayer\": 1, \"voxel_size\": 0.02, \"edits\": [ { \"shape\": "
             "\"sphere\", \"radius\": 0.3 } ] }\n";
      wroteGood = true;
    }
  }
  const int status = pclose(p);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  EXPECT_TRUE(sawError) << "a scene without the sphere's radius was not reported\n" << output;
  EXPECT_NE(output.find("radius"), std::string::npos) << output;  // the error names the key
  ASSERT_TRUE(wroteGood) << output;
  EXPECT_GT(firstBricks, 0) << output;
  EXPECT_NE(lastBricks, firstBricks) << "the reloaded scene was not built\n" << output;
  EXPECT_EQ(output.find("vulkan error"), std::string::npos) << output;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new XvfbEnvironment);
  return RUN_ALL_TESTS();
}

// LOD in the viewer (--lod on, the panel's checkbox; the compute path): the level view of the
// colonnade shows its far part coarse, as `render --lod on --view level` does.
TEST(Viewer, LodMatchesRenderWithLod) {
  const std::string colonnade = std::string(BL_SOURCE_DIR) + "/scenes/colonnade.json";
  const std::string script = writeFile("viewer_lod.txt", "1 view level\n");
  const std::string shot = kOut + "/viewer_lod.png", ref = kOut + "/viewer_lod_ref.png";
  std::remove(shot.c_str());
  std::remove(ref.c_str());
  CliRun v = run("view " + colonnade + " --lod on --frames 3 --screenshot " + shot +
                     " --width 320 --height 180 --no-ui --validation --script " + script,
                 "DISPLAY=" + XvfbEnvironment::display());
  ASSERT_EQ(v.exitCode, 0) << v.output;
  EXPECT_EQ(v.output.find("vulkan error"), std::string::npos) << v.output;
  CliRun r = run("render " + colonnade +
                     " --backend vulkan --lod on --view level --width 320 --height 180 --out " + ref,
                 "");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  Png a = readPng(shot), b = readPng(ref);
  ASSERT_EQ(a.w, 320);
  ASSERT_EQ(b.w, 320);
  EXPECT_GE(fractionClose(a, b, 2), 0.99);
  size_t orange = 0;  // levelColor: coarse hits are orange (red above blue)
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) orange += a.rgba[i] > a.rgba[i + 2] + 40;
  EXPECT_GT(orange, 20u) << "coarse bricks in the far part";
}

TEST(Viewer, LodNeedsTheComputePath) {
  CliRun v = view("--lod on --trace rayquery --frames 1 --no-ui");
  EXPECT_EQ(v.exitCode, 2) << v.output;
  EXPECT_NE(v.output.find("--lod on needs --trace compute"), std::string::npos) << v.output;
}
