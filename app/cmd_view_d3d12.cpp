// cmd_view_d3d12.cpp — `bricklayer view SCENE --backend d3d12`: the D3D12 viewer (Windows
// builds). A plain Win32 window (the Windows builds have no GLFW, see docs/WINDOWS.md) whose
// DXGI flip-model swapchain shows the render step over the scene built on D3D12, traced with
// DXR 1.1 inline ray queries and copied to the back buffer on the GPU
// (backends/d3d12/swapchain.h). Orbit camera; no panel (the Vulkan viewer's Dear ImGui panel
// is not ported). main.cpp routes `view ... --backend d3d12` here; compiled only with D3D12
// in the build (without it, app/without/view_d3d12_none.cpp says so in one line).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "app/backend_choice.h"
#include "app/cli_args.h"
#include "app/commands.h"
#include "app/orbit_camera.h"

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
// <windows.h> before <windowsx.h>.
// clang-format off
#include <windows.h>
#include <windowsx.h>
// clang-format on

#include <chrono>

#include "backends/d3d12/d3d12_backend.h"
#include "core/image_png.h"
#include "core/render/camera.h"
#include "core/render/render_image.h"
#include "core/scene_json.h"

namespace bl::app {

namespace {
const char* kHelp =
    "usage: bricklayer view SCENE.json --backend d3d12 [options]   (Windows builds)\n"
    "\n"
    "Opens a window showing the scene built on the D3D12 device and ray-traced there with DXR 1.1\n"
    "inline ray queries, presented through a DXGI flip-model swapchain. No panel (the Vulkan\n"
    "viewer's is not ported).\n"
    "\n"
    "mouse and keys: left-drag orbit, right/middle-drag pan, wheel zoom, R reset the camera,\n"
    "Esc/Q quit\n"
    "\n"
    "options:\n"
    "  --width W, --height H   window size (default 960 x 540; resizable)\n"
    "  --vsync on|off          present with vsync (default) or without (tearing where allowed)\n"
    "  --frames N              run N frames, then exit\n"
    "  --screenshot F.png      with --frames: write the last frame\n"
    "  --eye x,y,z --target x,y,z --fov deg   initial camera (default: the scene's)\n"
    "  --voxel-size V          build at this voxel size\n"
    "  --print-stats           one line per frame (AS build and trace GPU times) on stdout\n"
    "  --device N|warp         DXGI adapter index, or the WARP software adapter\n"
    "  --validation            D3D12 debug layer with GPU-based validation\n"
    "  --gpu-memory N          the most device memory (bytes) a build may take\n"
    "\n"
    "exit status: 0 success, 2 error\n";

int fail(const std::string& message) {
  std::fprintf(stderr, "bricklayer view: %s\n", message.c_str());
  return 2;
}

// A backend's error keeps its kind: a GPU that stopped is exit 3 (core/gpu_fault.h).
int fail(const Error& e) { return failCommand("view", e); }

struct WindowState {
  OrbitCamera orbit;
  Camera initial;
  bool quit = false, dragging = false, panning = false;
  int lastX = 0, lastY = 0;
};

LRESULT CALLBACK windowProc(HWND hwnd, UINT msg, WPARAM wp, LPARAM lp) {
  auto* s = reinterpret_cast<WindowState*>(GetWindowLongPtrW(hwnd, GWLP_USERDATA));
  if (s) switch (msg) {
      case WM_CLOSE:
        s->quit = true;
        return 0;
      case WM_KEYDOWN:
        if (wp == VK_ESCAPE || wp == 'Q') s->quit = true;
        if (wp == 'R') s->orbit.set(s->initial);
        return 0;
      case WM_LBUTTONDOWN:
      case WM_RBUTTONDOWN:
      case WM_MBUTTONDOWN:
        (msg == WM_LBUTTONDOWN ? s->dragging : s->panning) = true;
        s->lastX = GET_X_LPARAM(lp);
        s->lastY = GET_Y_LPARAM(lp);
        SetCapture(hwnd);
        return 0;
      case WM_LBUTTONUP:
      case WM_RBUTTONUP:
      case WM_MBUTTONUP:
        (msg == WM_LBUTTONUP ? s->dragging : s->panning) = false;
        if (!s->dragging && !s->panning) ReleaseCapture();
        return 0;
      case WM_MOUSEMOVE:
        if (s->dragging || s->panning) {
          const int x = GET_X_LPARAM(lp), y = GET_Y_LPARAM(lp);
          RECT client{};
          GetClientRect(hwnd, &client);
          if (s->dragging)
            s->orbit.orbit(x - s->lastX, y - s->lastY);
          else
            s->orbit.pan(x - s->lastX, y - s->lastY, double(client.bottom - client.top));
          s->lastX = x;
          s->lastY = y;
        }
        return 0;
      case WM_MOUSEWHEEL:
        s->orbit.zoom(double(GET_WHEEL_DELTA_WPARAM(wp)) / WHEEL_DELTA);
        return 0;
      default:
        break;
    }
  return DefWindowProcW(hwnd, msg, wp, lp);
}
}  // namespace

int cmdViewD3d12(const Args& args) {
  ArgReader r("view", args);
  if (r.flag("--help") || r.flag("-h")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto width = r.count("--width");
  const auto height = r.count("--height");
  const auto vsync = r.value("--vsync");
  const auto frames = r.count("--frames");
  const auto screenshot = r.value("--screenshot");
  const auto eye = r.vec3("--eye");
  const auto target = r.vec3("--target");
  const auto fov = r.number("--fov");
  const auto voxelSize = readVoxelSize(r);
  const bool printStats = r.flag("--print-stats");
  const BackendChoice choice = readBackendChoice(r, /*allowD3d12=*/true);
  const auto inputs = r.positionals();
  if (r.failed()) return r.fail();
  if (choice.name != "d3d12") r.setError("internal: cmdViewD3d12 without --backend d3d12");
  if (inputs.size() != 1)
    r.setError("expected one SCENE.json, got " + std::to_string(inputs.size()));
  if (width && (*width < 1 || *width > 16384)) r.setError("--width must be 1..16384");
  if (height && (*height < 1 || *height > 16384)) r.setError("--height must be 1..16384");
  if (vsync && *vsync != "on" && *vsync != "off") r.setError("--vsync must be on or off");
  if (screenshot && !frames) r.setError("--screenshot needs --frames N");
  if (frames && (*frames < 1 || *frames > 1000000)) r.setError("--frames must be 1..1000000");
  if (fov && !(*fov > 0 && *fov < 180)) r.setError("--fov must be between 0 and 180 degrees");
  if (r.failed()) return r.fail();
  auto scene = loadScene(inputs[0]);
  if (!scene) return fail(scene.failure());
  auto backendResult = makeBackend(choice);
  if (!backendResult) return fail(backendResult.failure());
  ConstructionBackend* backend = backendResult->get();
  BuildOptions options;
  if (voxelSize) options.voxelSize = *voxelSize;
  applyBudgets(options, *backend, std::nullopt, std::nullopt);
  auto built = backend->buildWithReadback(*scene, options, {}, AtlasReadback::Bricks);
  if (!built) return fail(built.failure(inputs[0] + ": "));
  const BrickAtlas& atlas = built->atlas;

  render::RenderOptions ro;
  ro.width = width ? int(*width) : 960;
  ro.height = height ? int(*height) : 540;
  ro.camera = scene->camera ? *scene->camera
                            : render::defaultCamera(atlas, ro.width, ro.height,
                                                    fov ? *fov : render::kDefaultFovDegrees);
  if (eye) ro.camera.eye = *eye;
  if (target) ro.camera.target = *target;
  if (fov) ro.camera.fovDegrees = *fov;
  if (ro.camera.eye == ro.camera.target) return fail("--eye and --target must differ");

  // The window: client area ro.width x ro.height.
  HINSTANCE instance = GetModuleHandleW(nullptr);
  WNDCLASSEXW wc{};
  wc.cbSize = sizeof wc;
  wc.style = CS_HREDRAW | CS_VREDRAW;
  wc.lpfnWndProc = windowProc;
  wc.hInstance = instance;
  wc.hCursor = LoadCursor(nullptr, IDC_ARROW);
  wc.lpszClassName = L"bricklayer_view_d3d12";
  if (!RegisterClassExW(&wc))
    return fail("RegisterClassEx failed (error " + std::to_string(GetLastError()) + ")");
  RECT rect{0, 0, ro.width, ro.height};
  AdjustWindowRect(&rect, WS_OVERLAPPEDWINDOW, FALSE);
  WindowState state;
  state.initial = ro.camera;
  state.orbit.set(ro.camera);
  HWND hwnd = CreateWindowExW(0, wc.lpszClassName, L"bricklayer (D3D12)", WS_OVERLAPPEDWINDOW,
                              CW_USEDEFAULT, CW_USEDEFAULT, rect.right - rect.left,
                              rect.bottom - rect.top, nullptr, nullptr, instance, nullptr);
  if (!hwnd) return fail("CreateWindowEx failed (error " + std::to_string(GetLastError()) + ")");
  SetWindowLongPtrW(hwnd, GWLP_USERDATA, reinterpret_cast<LONG_PTR>(&state));
  ShowWindow(hwnd, SW_SHOW);

  int code = 0;
  {
    auto presenter =
        d3d12::makeWindowPresenter(*backend, hwnd, ro.width, ro.height, !vsync || *vsync == "on");
    if (!presenter) {
      DestroyWindow(hwnd);
      return fail(presenter.failure());
    }
    const auto t0 = std::chrono::steady_clock::now();
    uint64_t frame = 0;
    while (!state.quit) {
      MSG msg;
      while (PeekMessageW(&msg, nullptr, 0, 0, PM_REMOVE)) {
        TranslateMessage(&msg);
        DispatchMessageW(&msg);
      }
      if (state.quit) break;
      RECT client{};
      GetClientRect(hwnd, &client);
      if (client.right - client.left < 1 || client.bottom - client.top < 1) {
        Sleep(10);  // minimized
        continue;
      }
      ro.width = client.right - client.left;
      ro.height = client.bottom - client.top;
      ro.camera = state.orbit.camera();
      const bool last = frames && frame + 1 == *frames;
      auto out = (*presenter)->renderAndPresent(atlas, ro, last && screenshot.has_value());
      if (!out) {
        code = fail(out.failure());
        break;
      }
      ++frame;
      if (printStats)
        std::printf("frame %llu: %dx%d, %zu bricks, AS build %.3f ms, trace %.3f ms\n",
                    (unsigned long long)frame, out->width, out->height, atlas.brickCount(),
                    out->asBuildMs, out->traceMs);
      if (last) {
        if (screenshot)
          if (Status s = writePng(*screenshot, out->width, out->height, out->rgba); !s)
            code = fail(s.failure());
        break;
      }
      if (frame % 30 == 0) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::wstring title =
            L"bricklayer (D3D12) - " + std::to_wstring(int(double(frame) / s + 0.5)) + L" fps";
        SetWindowTextW(hwnd, title.c_str());
      }
    }
  }
  DestroyWindow(hwnd);
  UnregisterClassW(wc.lpszClassName, instance);
  return code;
}

}  // namespace bl::app
