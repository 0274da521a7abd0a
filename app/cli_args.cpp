#include "cli_args.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/scene.h"

namespace bl::app {

bool ArgReader::flag(const std::string& name) {
  for (size_t i = 0; i < m_args.size(); ++i)
    if (m_args[i] == name) {
      m_args.erase(m_args.begin() + long(i));
      return true;
    }
  return false;
}

std::optional<std::string> ArgReader::value(const std::string& name) {
  for (size_t i = 0; i < m_args.size(); ++i) {
    if (m_args[i] != name) continue;
    if (i + 1 >= m_args.size()) {
      setError(name + " needs a value");
      m_args.erase(m_args.begin() + long(i));
      return std::nullopt;
    }
    std::string v = m_args[i + 1];
    m_args.erase(m_args.begin() + long(i), m_args.begin() + long(i) + 2);
    return v;
  }
  return std::nullopt;
}

std::optional<double> ArgReader::number(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(d)) {
    setError(name + ": '" + *v + "' is not a finite number");
    return std::nullopt;
  }
  return d;
}

std::optional<uint64_t> ArgReader::count(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  // Decimal digits only: strtoull alone would take " 5", "+5" and "-1" (as 2^64 - 1).
  const bool digits =
      !v->empty() && std::all_of(v->begin(), v->end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) {
    setError(name + ": '" + *v + "' is not a non-negative integer");
    return std::nullopt;
  }
  errno = 0;
  unsigned long long n = std::strtoull(v->c_str(), nullptr, 10);
  if (errno == ERANGE) {
    setError(name + ": '" + *v + "' is too large (at most 18446744073709551615)");
    return std::nullopt;
  }
  return uint64_t(n);
}

std::optional<std::array<double, 3>> ArgReader::vec3(const std::string& name) {
  auto v = value(name);
  if (!v) return std::nullopt;
  std::array<double, 3> out{};
  const char* p = v->c_str();
  for (size_t i = 0; i < 3; ++i) {
    char* end = nullptr;
    out[i] = std::strtod(p, &end);
    if (end == p || (i < 2 ? *end != ',' : *end != '\0') || !std::isfinite(out[i])) {
      setError(name + ": '" + *v + "' is not three numbers x,y,z");
      return std::nullopt;
    }
    p = end + 1;
  }
  return out;
}

std::vector<std::string> ArgReader::positionals() {
  std::vector<std::string> out;
  for (const auto& a : m_args) {
    if (a.size() > 1 && a[0] == '-' && a != "-") {
      setError("unknown option " + a + " (see bricklayer " + m_command + " --help)");
      continue;
    }
    out.push_back(a);
  }
  return out;
}

int ArgReader::fail() const {
  std::fprintf(stderr, "bricklayer %s: %s\n", m_command.c_str(), m_error.c_str());
  return 2;
}

void readEvalKernel(ArgReader& r, EvalKernel& out) {
  auto name = r.value("--eval-kernel");
  if (!name || r.failed()) return;
  if (!parseEvalKernel(*name, out))
    r.setError("--eval-kernel: '" + *name +
               "' is not one of column, column-shared, half-shared, sample-shared");
}

std::optional<unsigned> readThreads(ArgReader& r) {
  auto n = r.count("--threads");
  if (!n || r.failed()) return std::nullopt;
  if (*n < 1 || *n > kMaxThreads) {
    r.setError("--threads: must be in 1.." + std::to_string(kMaxThreads) + " (got " +
               std::to_string(*n) + ")");
    return std::nullopt;
  }
  return unsigned(*n);
}

bool voxelSizeError(const std::string& name, double v, std::string& error) {
  if (v >= kMinSceneLength && v <= kMaxSceneLength) return false;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  error = name + ": must be in [1e-6, 1e7], the range of a scene's voxel_size (got " + buf + ")";
  return true;
}

std::optional<double> readVoxelSize(ArgReader& r) {
  auto v = r.number("--voxel-size");
  if (!v || r.failed()) return std::nullopt;
  std::string error;
  if (voxelSizeError("--voxel-size", *v, error)) {
    r.setError(error);
    return std::nullopt;
  }
  return v;
}

}  // namespace bl::app
