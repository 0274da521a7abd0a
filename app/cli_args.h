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

// Most --threads a command takes: far above any core count this runs on, and low enough that
// a typo (100000) is an error rather than a build 25 times slower.
constexpr uint64_t kMaxThreads = 1024;

// `--threads N`: N in 1..kMaxThreads, else an error naming the range. nullopt when absent.
std::optional<unsigned> readThreads(ArgReader& r);

// `--voxel-size V`: a finite number in [1e-6, 1e7], the range of the scene key voxel_size
// (core/scene.h). nullopt when absent or bad (then r has the error).
std::optional<double> readVoxelSize(ArgReader& r);
// The same range for a voxel size given some other way (bench --voxel-sizes): true and the
// one-line error "NAME: must be in [1e-6, 1e7] ... (got V)" when v is outside it.
bool voxelSizeError(const std::string& name, double v, std::string& error);

// `--eval-kernel NAME` (column, column-shared, half-shared, sample-shared) into `out`; an
// unknown name is an error naming the choices. Leaves `out` alone when the flag is absent.
void readEvalKernel(ArgReader& r, EvalKernel& out);

}  // namespace bl::app
