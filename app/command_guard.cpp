#include "command_guard.h"

#include <cstdio>
#include <new>
#include <system_error>

#include "commands.h"

namespace bl::app {

int failCommand(const char* name, const Error& e) {
  std::fprintf(stderr, "bricklayer %s: %s\n", name, e.message.c_str());
  return exitCodeOf(e);
}

int failInput(const char* name, const std::string& message) {
  std::fprintf(stderr, "bricklayer %s: %s\n", name, message.c_str());
  return kExitInput;
}

int runGuarded(const char* name, const std::function<int()>& command) {
  // fprintf to stderr allocates nothing, so the out-of-memory line still gets out.
  try {
    return command();
  } catch (const std::bad_alloc& e) {
    std::fprintf(stderr,
                 "bricklayer %s: the machine cannot run this: out of memory (%s); a build can be "
                 "held to less with --max-memory, a larger voxel size or smaller budgets\n",
                 name, e.what());
    return kExitMachine;
  } catch (const std::system_error& e) {
    std::fprintf(stderr, "bricklayer %s: the machine cannot run this: %s\n", name, e.what());
    return kExitMachine;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bricklayer %s: %s\n", name, e.what());
    return kExitInput;
  } catch (...) {
    std::fprintf(stderr, "bricklayer %s: unknown error\n", name);
    return kExitInput;
  }
}

}  // namespace bl::app
