// cli_run.h — runs the built `bricklayer` binary (BL_CLI_PATH) for CLI tests: exit code and
// output. POSIX popen: CLI tests run on the Linux CI.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace bl::testing_cli {

struct CliRun {
  int code = -1;
  std::string output;
};

// `args` go to the shell after the binary's path; stderr is merged into the output unless
// `stdoutOnly` (for JSON). `shellPrefix` runs first in the same shell (e.g. "ulimit -v N; ").
inline CliRun runCli(const std::string& args, bool stdoutOnly = false,
                     const std::string& shellPrefix = "") {
  CliRun r;
  std::string cmd =
      shellPrefix + "'" + BL_CLI_PATH + "' " + args + (stdoutOnly ? " 2>/dev/null" : " 2>&1");
  std::FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Newlines in the output: a one-line error is 1.
inline size_t lineCount(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Exit 2 and exactly one line (stderr and stdout together) holding `expect`: the CLI's contract
// for a usage error or bad input.
inline void expectUsageError(const std::string& args, const std::string& expect) {
  const CliRun r = runCli(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(expect), std::string::npos) << args << "\n" << r.output;
}

}  // namespace bl::testing_cli
