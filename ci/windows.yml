# ci/windows.yml — Windows CI for bricklayer (GitHub Actions syntax; copy it to
# .github/workflows/ to use it).
#
# NOBODY HAS RUN THIS WORKFLOW. The project's development and CI machines are Linux without a
# GPU or Windows: there the D3D12 backend is only cross-compiled and linked with MinGW-w64
# (ci/build-windows.sh, part of ci/test.sh) and its translation logic unit-tested. This file is
# what a Windows runner should do; expect to fix details (tool versions, paths) the first time
# it runs. Nothing in the repository claims it passed.
#
# What it does: an MSVC build of bricklayer.exe with the D3D12 backend and the GLFW viewer over
# its D3D12 window presenter (GLFW and imgui from vcpkg; no Vulkan),
# then the D3D12 compute conformance tests on WARP (tests/d3d12: `bricklayer compare --backends
# d3d12,cpu --device warp --validation` on the bundled, drops and random scenes — byte-identical
# atlases, no debug-layer error), a D3D12 render on WARP and a 3-frame D3D12 viewer screenshot
# (allowed to fail: a runner's desktop may not present), kept as artifacts.
name: windows

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  msvc-d3d12-warp:
    runs-on: windows-2022
    timeout-minutes: 60
    defaults:
      run:
        shell: pwsh
    env:
      VULKAN_SDK_VERSION: 1.3.296.0  # only for glslangValidator, spirv-opt and spirv-cross
    steps:
      - uses: actions/checkout@v4

      - name: "Shader tools (Vulkan SDK: glslangValidator, spirv-opt, spirv-cross)"
        run: |
          $url = "https://sdk.lunarg.com/sdk/download/$env:VULKAN_SDK_VERSION/windows/VulkanSDK-$env:VULKAN_SDK_VERSION-Installer.exe"
          Invoke-WebRequest -Uri $url -OutFile vulkan-sdk.exe
          Start-Process -Wait -FilePath .\vulkan-sdk.exe -ArgumentList "--root", "C:\VulkanSDK", "--accept-licenses", "--default-answer", "--confirm-command", "install"
          "C:\VulkanSDK\Bin" | Out-File -FilePath $env:GITHUB_PATH -Append
          "VULKAN_SDK=C:\VulkanSDK" | Out-File -FilePath $env:GITHUB_ENV -Append

      - name: "Libraries (vcpkg: nlohmann-json, cli11, stb, glm, tbb, directx-headers; glfw3 + imgui for the viewer)"
        run: |
          & "$env:VCPKG_INSTALLATION_ROOT\vcpkg.exe" install nlohmann-json cli11 stb glm tbb directx-headers glfw3 "imgui[glfw-binding,dx12-binding]" --triplet x64-windows

      - name: D3D12 debug layer (Graphics Tools optional feature, for --validation)
        run: |
          Add-WindowsCapability -Online -Name "Tools.Graphics.DirectX~~~~0.0.1.0"

      - name: Configure (MSVC, D3D12, DirectX-Headers from vcpkg like the MinGW build's Debian copy)
        run: |
          $vcpkg = "$env:VCPKG_INSTALLATION_ROOT"
          cmake -S . -B build -G "Visual Studio 17 2022" -A x64 `
            -DCMAKE_TOOLCHAIN_FILE="$vcpkg/scripts/buildsystems/vcpkg.cmake" `
            -DBL_WITH_D3D12=ON -DBL_WITH_VULKAN=OFF `
            -DBL_BUILD_TESTS=OFF -DBL_D3D12_CONFORMANCE=ON `
            -DBL_DIRECTX_HEADERS_DIR="$vcpkg/installed/x64-windows/include"

      - name: Build
        run: cmake --build build --config Release --parallel

      - name: dxcompiler.dll + dxil.dll beside bricklayer.exe (Windows SDK; see docs/WINDOWS.md)
        run: |
          $bin = Get-ChildItem "C:\Program Files (x86)\Windows Kits\10\bin\10.*\x64\dxcompiler.dll" |
                 Sort-Object FullName | Select-Object -Last 1
          if (-not $bin) { throw "no dxcompiler.dll in the Windows SDK" }
          Copy-Item $bin.FullName build\app\Release\
          Copy-Item (Join-Path $bin.DirectoryName "dxil.dll") build\app\Release\

      - name: D3D12 compute conformance on WARP (tests/d3d12)
        run: ctest --test-dir build -C Release -L d3d12 --output-on-failure

      - name: bricklayer compare --backends d3d12,cpu (WARP)
        run: |
          .\build\app\Release\bricklayer.exe compare scenes\default.json --backends d3d12,cpu --device warp --validation
          if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }
          .\build\app\Release\bricklayer.exe compare scenes\shapes.json --backends d3d12,cpu --device warp --validation --json
          if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }

      - name: Render on D3D12 (WARP, DXR 1.1 inline ray queries)
        run: |
          New-Item -ItemType Directory -Force out | Out-Null
          .\build\app\Release\bricklayer.exe render scenes\default.json --backend d3d12 --device warp --validation --width 480 --height 270 --out out\default_d3d12.png
          if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }
          .\build\app\Release\bricklayer.exe render scenes\default.json --backend cpu --width 480 --height 270 --out out\default_cpu.png
          if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }

      - name: "D3D12 viewer smoke test (WARP, 3 frames; runners may lack a usable desktop)"
        continue-on-error: true
        run: |
          .\build\app\Release\bricklayer.exe view scenes\default.json --backend d3d12 --device warp --width 320 --height 180 --frames 3 --screenshot out\view_d3d12.png
          if ($LASTEXITCODE -ne 0) { exit $LASTEXITCODE }

      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: windows-renders
          path: out/
