// command_guard.h — the last resort at the command boundary (main): an exception that escapes a
// command becomes one line on stderr and an exit code, never std::terminate's abort (134).
#pragma once
#include <functional>

namespace bl::app {

// Runs `command` and returns its exit code. If it throws: std::bad_alloc (out of memory) and
// std::system_error (threads, files: what the system refused) print
// "bricklayer NAME: the machine cannot run this: <what>" and return kExitMachine (3); any other
// std::exception prints "bricklayer NAME: <what>" and returns kExitInput (2); anything else,
// "bricklayer NAME: unknown error", 2. `name` is the command's name ("build").
int runGuarded(const char* name, const std::function<int()>& command);

}  // namespace bl::app
