// cli.h — the CLI11 glue every command shares. A command declares its options on a CommandLine
// (each with its help line, which CLI11's generated --help prints), parses, then reads them:
//
//   CommandLine cl("build", "SCENE.json [options]", "Constructs ...");
//   const bool& json = cl.flag("--json", "print one JSON object");
//   const auto& out = cl.text("--out", "F.brk", "write the atlas");
//   if (auto exit = cl.parse(args)) return *exit;
//
// `--opt value` and `--opt=value` both work. Every usage error is one line on stderr,
// "bricklayer CMD: <reason>", exit 2 (never CLI11's own multi-line text); an unknown option
// names the nearest known one "(did you mean --voxel-size?)". Values are converted here, with
// the messages the commands have always given ("--threads: '4x' is not a non-negative
// integer"), so CLI11 sees every value as a string. CLI11 stays inside cli.cpp: a command's
// translation unit does not pay for its headers.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/grid.h"

namespace bl::app {

class CommandLine {
 public:
  // `synopsis`: what follows "usage: bricklayer COMMAND" in the help; `about`: the paragraph
  // under it. Options are listed in the order they are declared.
  CommandLine(std::string command, std::string synopsis, std::string about);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  // Declarations. The references stay valid for the CommandLine's life and hold the values
  // once parse() has run (a value given twice: the last one counts).
  const bool& flag(const std::string& name, const std::string& help);
  const std::optional<std::string>& text(const std::string& name, const std::string& valueName,
                                         const std::string& help);
  // A finite number; with `check`, the value's one-line error ("" when it is fine).
  const std::optional<double>& number(const std::string& name, const std::string& valueName,
                                      const std::string& help,
                                      std::function<std::string(double)> check = {});
  // A non-negative decimal integer (no sign, no spaces), at most 2^64 - 1.
  const std::optional<uint64_t>& count(const std::string& name, const std::string& valueName,
                                       const std::string& help);
  // As count, in [lo, hi]: else "NAME: must be in LO..HI (got N)".
  const std::optional<uint64_t>& count(const std::string& name, const std::string& valueName,
                                       const std::string& help, uint64_t lo, uint64_t hi);
  const std::optional<std::array<double, 3>>& vec3(const std::string& name,
                                                   const std::string& help);  // "x,y,z"
  // `on` (true) or `off` (false); anything else is the error "NAME must be on or off".
  const std::optional<bool>& onOff(const std::string& name, const std::string& help);
  // The positional arguments (any number; the command checks how many it takes). `-` is one.
  const std::vector<std::string>& positionals(const std::string& name, const std::string& help);
  // Runs after every value is read, in the order added: checks between options.
  void afterParse(std::function<void()> check);
  // Text printed at the end of --help (e.g. the exit status).
  void footer(const std::string& text);

  // nullopt: go on. Else the exit code: 0 after printing --help (stdout), 2 after printing a
  // usage error.
  std::optional<int> parse(const Args& args);
  // The help text --help prints.
  std::string help() const;

  bool failed() const { return !m_error.empty(); }
  // The first error wins, as the user fixes them in order.
  void setError(const std::string& e) {
    if (m_error.empty()) m_error = e;
  }
  // Prints "bricklayer CMD: <error>" to stderr and returns kExitInput.
  int fail() const;
  const std::string& command() const { return m_command; }

 private:
  struct Impl;
  std::string m_command;
  std::string m_error;
  std::unique_ptr<Impl> m_impl;
};

// Most --threads a command takes: far above any core count this runs on, and low enough that
// a typo (100000) is an error rather than a build 25 times slower.
constexpr uint64_t kMaxThreads = 1024;

// `--threads N`, N in 1..kMaxThreads. `help` defaults to "CPU threads, 1..1024 (default: all
// cores)".
const std::optional<uint64_t>& threadsOption(CommandLine& cl, const std::string& help = "");
// `--voxel-size V`: a finite number in [1e-6, 1e7], the range of the scene key voxel_size
// (core/scene.h).
const std::optional<double>& voxelSizeOption(CommandLine& cl, const std::string& help);
// The same range for a voxel size given some other way (bench --voxel-sizes): true and the
// one-line error "NAME: must be in [1e-6, 1e7] ... (got V)" when v is outside it.
bool voxelSizeError(const std::string& name, double v, std::string& error);
// `--eval-kernel K` (column, column-shared, half-shared, sample-shared) into `out`; an unknown
// name is an error naming the choices. `out` is left alone when the flag is absent.
void evalKernelOption(CommandLine& cl, EvalKernel& out, const std::string& help);

// `--json` and `--pretty` (every command that prints JSON): one line, or indented with --pretty
// (which without --json is a usage error). dump() prints an object (or its text) that way.
struct JsonFlags {
  const bool& json;
  const bool& pretty;
  explicit operator bool() const { return json; }
  std::string dump(const std::string& text) const;  // text: one JSON value
  template <class Json>
  std::string dump(const Json& j) const {
    return pretty ? j.dump(2) : j.dump();
  }
};
JsonFlags jsonOptions(CommandLine& cl,
                      const std::string& help = "print one JSON object on stdout instead of text");

}  // namespace bl::app
