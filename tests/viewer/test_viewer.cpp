// test_viewer.cpp — `bricklayer view` under Xvfb: 30 frames with validation on, the window's
// screenshot against `bricklayer render --backend vulkan` of the same camera, and --animate
// (frames differ, clean exit). Starts its own Xvfb on the first free display from :97.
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

// The panel is drawn over the render at the top left (ImGui at 8,8, 360 wide); the rest of the
// window is the render unchanged.
TEST(Viewer, PanelIsDrawnOverTheRender) {
  const std::string withUi = kOut + "/viewer_panel.png", without = kOut + "/viewer_nopanel.png";
  std::remove(withUi.c_str());
  std::remove(without.c_str());
  CliRun a = view("--frames 3 --screenshot " + withUi + " --width 640 --height 360 --validation");
  ASSERT_EQ(a.exitCode, 0) << a.output;
  CliRun b =
      view("--frames 3 --screenshot " + without + " --width 640 --height 360 --no-ui --validation");
  ASSERT_EQ(b.exitCode, 0) << b.output;
  Png p = readPng(withUi), q = readPng(without);
  ASSERT_EQ(p.w, 640);
  ASSERT_EQ(q.w, 640);
  EXPECT_LT(fractionCloseIn(p, q, 10, 10, 330, 60, 2), 0.5) << "no panel at the top left";
  EXPECT_GE(fractionCloseIn(p, q, 380, 0, 640, 360, 2), 0.99) << "the panel changed the render";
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
