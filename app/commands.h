// commands.h — the CLI's commands; each lives in app/cmd_<name>.cpp and returns the exit code.
#pragma once
#include <string>
#include <vector>

#include "core/result.h"

namespace bl::app {

// Exit codes of every command (README, "Exit status").
constexpr int kExitOk = 0;
constexpr int kExitDifferent = 1;  // "different" / "failed check", where a command defines it
constexpr int kExitInput = 2;      // usage error or bad input (a file, a flag, a limit given)
constexpr int kExitMachine = 3;    // the machine cannot: out of memory, a system call refused

// The exit code of an error: kExitMachine for ErrorKind::Machine (a GPU that stopped, the
// machine's memory), else kExitInput.
inline int exitCodeOf(const Error& e) {
  return e.kind == ErrorKind::Machine ? kExitMachine : kExitInput;
}
// Prints "bricklayer NAME: <message>" (one line) and returns exitCodeOf(e) (command_guard.cpp).
int failCommand(const char* name, const Error& e);
// Prints "bricklayer NAME: <message>" (one line) and returns kExitInput: bad input or usage.
int failInput(const char* name, const std::string& message);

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

}  // namespace bl::app
