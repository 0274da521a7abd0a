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

TEST(Viewer, ScreenshotMatchesRender) {
  const std::string shot = kOut + "/viewer_shot.png", ref = kOut + "/viewer_ref.png";
  std::remove(shot.c_str());
  std::remove(ref.c_str());
  CliRun v = view("--frames 30 --screenshot " + shot + " --width 320 --height 240 --no-ui --validation");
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

// The swapchain is recreated when the window changes size; the image then matches a render at
// the new size.
TEST(Viewer, ResizeRecreatesTheSwapchain) {
  const std::string shot = kOut + "/viewer_resized.png", ref = kOut + "/viewer_resized_ref.png";
  std::remove(shot.c_str());
  std::remove(ref.c_str());
  CliRun v = view("--frames 4 --screenshot " + shot +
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

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new XvfbEnvironment);
  return RUN_ALL_TESTS();
}
