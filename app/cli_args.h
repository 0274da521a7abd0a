// cli_args.h — a small, strict argument reader shared by the commands: unknown flags and
// missing or malformed values are one-line errors (exit 2), never ignored.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/grid.h"

namespace bl::app {

class ArgReader {
 public:
  ArgReader(std::string command, const std::vector<std::string>& args)
      : m_command(std::move(command)), m_args(args) {}
  // True if the flag is present (consumes it).
  bool flag(const std::string& name);
  // Value of `--name V` (consumes both); nullopt if absent. Sets an error if V is missing.
  std::optional<std::string> value(const std::string& name);
  std::optional<double> number(const std::string& name);               // finite number
  std::optional<uint64_t> count(const std::string& name);              // non-negative integer
  std::optional<std::array<double, 3>> vec3(const std::string& name);  // "x,y,z", finite
  // Remaining positional arguments; sets an error if an unknown --flag remains.
  std::vector<std::string> positionals();
  bool failed() const { return !m_error.empty(); }
  // Prints "bricklayer CMD: error" to stderr and returns 2.
  int fail() const;
  void setError(const std::string& e) {
    if (m_error.empty()) m_error = e;
  }

 private:
  std::string m_command;
  std::vector<std::string> m_args;
  std::string m_error;
};

// `--eval-kernel NAME` (column, column-shared, half-shared, sample-shared) into `out`; an
// unknown name is an error naming the choices. Leaves `out` alone when the flag is absent.
void readEvalKernel(ArgReader& r, EvalKernel& out);

}  // namespace bl::app
