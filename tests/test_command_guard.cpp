// The last resort at the command boundary (app/command_guard.h, issue 13 defect 1): an exception
// that escapes a command is one line and an exit code, never an abort.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

#include "app/command_guard.h"

using bl::app::runGuarded;

namespace {
struct Guarded {
  int code;
  std::string err;
};
Guarded guarded(const std::function<int()>& f) {
  testing::internal::CaptureStderr();
  int code = runGuarded("build", f);
  return {code, testing::internal::GetCapturedStderr()};
}
}  // namespace

TEST(CommandGuard, OutOfMemoryAndSystemErrorsAreExit3InOneLine) {
  auto oom = guarded([]() -> int { throw std::bad_alloc(); });
  EXPECT_EQ(oom.code, 3);
  EXPECT_EQ(oom.err.rfind("bricklayer build: the machine cannot run this: out of memory (", 0), 0u)
      << oom.err;
  EXPECT_EQ(oom.err.find('\n'), oom.err.size() - 1) << oom.err;
  auto sys = guarded([]() -> int {
    throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again),
                            "thread");
  });
  EXPECT_EQ(sys.code, 3);
  EXPECT_EQ(sys.err.rfind("bricklayer build: the machine cannot run this: thread: ", 0), 0u)
      << sys.err;
}

TEST(CommandGuard, OtherExceptionsAreExit2AndResultsPassThrough) {
  auto other = guarded([]() -> int { throw std::out_of_range("stoul"); });
  EXPECT_EQ(other.code, 2);
  EXPECT_EQ(other.err, "bricklayer build: stoul\n");
  auto unknown = guarded([]() -> int { throw 7; });
  EXPECT_EQ(unknown.code, 2);
  EXPECT_EQ(unknown.err, "bricklayer build: unknown error\n");
  auto fine = guarded([] { return 1; });
  EXPECT_EQ(fine.code, 1);
  EXPECT_EQ(fine.err, "");
}
