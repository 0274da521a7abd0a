// commands.h — the CLI's commands; each lives in app/cmd_<name>.cpp and returns the exit code
// (0 success, 1 "different"/"failed check" where a command defines it, 2 usage or input error).
#pragma once
#include <string>
#include <vector>

namespace bl::app {

using Args = std::vector<std::string>;  // the arguments after the command name

int cmdBuild(const Args& args);
int cmdRender(const Args& args);
int cmdDiff(const Args& args);
int cmdCompare(const Args& args);
int cmdInfo(const Args& args);
int cmdGen(const Args& args);
int cmdDevices(const Args& args);
int cmdBench(const Args& args);
int cmdMesh(const Args& args);
int cmdVdb(const Args& args);
int cmdView(const Args& args);
int cmdViewD3d12(const Args& args);  // view --backend d3d12 (app/cmd_view_d3d12.cpp)

}  // namespace bl::app
